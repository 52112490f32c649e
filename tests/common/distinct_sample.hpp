#pragma once
// A sample of any IDL topic with every field set to a value that is distinct
// from the other fields' and from the default, so that a lost, swapped or
// truncated field shows up when the sample is compared after a trip over DDS.
// Derived from the generated field visitor: no field list is written here.

#include <array>
#include <cstdint>
#include <string>
#include <type_traits>

#include "windpitch/msg/windpitch.hpp"

namespace windpitch::test {

namespace detail {

template <class E, std::size_t N>
void assign_distinct_compound(std::array<E, N>& values, int n);
template <std::size_t N>
void assign_distinct_compound(msg::FixedString<N>& text, int n);

// n plus a pattern that needs every byte of T: a field narrowed by one vendor
// (64 to 32 bits, 32 to 16, ...) loses its upper bytes and no longer compares.
template <class T>
T needs_every_byte(int n) {
  if constexpr (sizeof(T) >= 8) return static_cast<T>(0x0102030405060000ULL + static_cast<unsigned>(n));
  if constexpr (sizeof(T) == 4) return static_cast<T>(0x01020000U + static_cast<unsigned>(n));
  if constexpr (sizeof(T) == 2) return static_cast<T>(0x0100U + static_cast<unsigned>(n));
  return static_cast<T>(n + 100);
}

template <class T>
void assign_distinct(T& value, int n) {
  if constexpr (std::is_same_v<T, bool>) {
    value = true;
  } else if constexpr (msg::IsIdlEnum<T>::value) {
    value = static_cast<T>(1 + n % static_cast<int>(msg::enum_count<T>() - 1));
  } else if constexpr (std::is_floating_point_v<T>) {
    // n + 1/3 fills the whole mantissa: a double carried as a float (or a
    // float as a half) is rounded and no longer compares equal.
    value = static_cast<T>(n) + static_cast<T>(1) / static_cast<T>(3);
  } else if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) {
    value = static_cast<T>(-needs_every_byte<T>(n));
  } else if constexpr (std::is_integral_v<T>) {
    value = needs_every_byte<T>(n);
  } else {
    assign_distinct_compound(value, n);
  }
}

template <class E, std::size_t N>
void assign_distinct_compound(std::array<E, N>& values, int n) {
  for (std::size_t i = 0; i < N; ++i) assign_distinct(values[i], n * 10 + static_cast<int>(i));
}

template <std::size_t N>
void assign_distinct_compound(msg::FixedString<N>& text, int n) {
  // Fill to the full bound, to catch a string cut short by one vendor.
  std::string s = "f" + std::to_string(n) + "_";
  while (s.size() < N) s += static_cast<char>('a' + s.size() % 26);
  text.assign(s);
}

}  // namespace detail

template <class T>
T distinct_sample(int salt = 0) {
  T sample{};
  int n = salt * 100;
  msg::visit_fields(sample, [&n](const char*, auto& value) { detail::assign_distinct(value, ++n); });
  return sample;
}

}  // namespace windpitch::test
