#pragma once
// Names of the IDL enums' values, for logs, JSON and command lines.
// EnumNames<E> is specialised for every enum by the generated windpitch.hpp.

#include <cstddef>
#include <optional>
#include <string_view>
#include <type_traits>

namespace windpitch::msg {

template <class E>
struct EnumNames;

template <class E, class = void>
struct IsIdlEnum : std::false_type {};
template <class E>
struct IsIdlEnum<E, std::void_t<decltype(EnumNames<E>::names)>> : std::true_type {};

template <class E>
constexpr std::size_t enum_count() {
  return EnumNames<E>::names.size();
}

// The IDL name of a value ("PLANT_NORMAL"), or "?" for a value outside the enum.
template <class E>
constexpr const char* enum_name(E value) {
  const auto i = static_cast<std::size_t>(value);
  return i < EnumNames<E>::names.size() ? EnumNames<E>::names[i] : "?";
}

template <class E>
std::optional<E> enum_from_name(std::string_view name) {
  for (std::size_t i = 0; i < EnumNames<E>::names.size(); ++i) {
    if (name == EnumNames<E>::names[i]) return static_cast<E>(i);
  }
  return std::nullopt;
}

}  // namespace windpitch::msg
