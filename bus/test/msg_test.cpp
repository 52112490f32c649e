// The generated neutral types: fixed strings, enum names, equality.

#include <gtest/gtest.h>

#include <cstdint>
#include <type_traits>

#include "common/distinct_sample.hpp"
#include "windpitch/msg/windpitch.hpp"

namespace {

using namespace windpitch;

TEST(FixedString, KeepsAtMostItsBoundAndAlwaysEndsInNul) {
  msg::FixedString<4> s;
  s.assign("abcdefgh");
  EXPECT_EQ(s.view(), "abcd");
  EXPECT_EQ(s.data[4], '\0');
  s.assign("x");
  EXPECT_EQ(s.view(), "x");
  EXPECT_EQ(s.data[1], '\0');
  EXPECT_EQ(s.data[3], '\0');
}

TEST(EnumNames, RoundTripEveryValue) {
  for (std::size_t i = 0; i < msg::enum_count<msg::AlarmKind>(); ++i) {
    const auto kind = static_cast<msg::AlarmKind>(i);
    EXPECT_EQ(msg::enum_from_name<msg::AlarmKind>(msg::enum_name(kind)), kind);
  }
  EXPECT_STREQ(msg::enum_name(static_cast<msg::PlantMode>(99)), "?");
  EXPECT_FALSE(msg::enum_from_name<msg::PlantMode>("PLANT_NOPE").has_value());
}

TEST(Samples, ArePlainDataThatCopiesWithoutAllocating) {
  msg::for_each_topic([](auto tag) {
    using T = typename decltype(tag)::type;
    EXPECT_TRUE(std::is_trivially_copyable_v<T>) << msg::TopicTraits<T>::name;
    EXPECT_TRUE(std::is_standard_layout_v<T>) << msg::TopicTraits<T>::name;
  });
}

// The interop test's values would show a field narrowed on the way: no
// floating-point value survives a trip through a type half as wide, no integer
// one fits in half its bytes.
template <class V>
bool survives_narrowing(const V& value) {
  if constexpr (std::is_same_v<V, double>) {
    return static_cast<double>(static_cast<float>(value)) == value;
  } else if constexpr (std::is_integral_v<V> && !std::is_same_v<V, bool> && sizeof(V) >= 2) {
    using Half = std::conditional_t<sizeof(V) == 8, std::int32_t, std::conditional_t<sizeof(V) == 4, std::int16_t,
                                                                                      std::int8_t>>;
    using UHalf = std::make_unsigned_t<Half>;
    const auto wide = static_cast<std::int64_t>(value);
    return wide == static_cast<std::int64_t>(static_cast<Half>(value)) ||
           (wide >= 0 && static_cast<std::uint64_t>(wide) == static_cast<UHalf>(value));
  } else {
    return false;  // bools, enums, strings and arrays are checked elsewhere or field by field
  }
}

template <class V>
void expect_needs_full_width(const char* topic, const char* field, const V& value) {
  if constexpr (std::is_arithmetic_v<V>) {
    EXPECT_FALSE(survives_narrowing(value)) << topic << "." << field;
  }
}

template <class E, std::size_t N>
void expect_needs_full_width(const char* topic, const char* field, const std::array<E, N>& values) {
  for (const E& e : values) expect_needs_full_width(topic, field, e);
}

TEST(Samples, TheInteropValuesWouldShowANarrowedField) {
  msg::for_each_topic([](auto tag) {
    using T = typename decltype(tag)::type;
    msg::visit_fields(test::distinct_sample<T>(), [](const char* name, const auto& value) {
      expect_needs_full_width(msg::TopicTraits<T>::name, name, value);
    });
  });
}

// Gives a field another value than the one it has.
template <class V>
void perturb(V& value) {
  if constexpr (std::is_same_v<V, bool>) {
    value = !value;
  } else if constexpr (msg::IsIdlEnum<V>::value) {
    value = static_cast<V>((static_cast<std::size_t>(value) + 1) % msg::enum_count<V>());
  } else {
    test::detail::assign_distinct(value, 9999);
  }
}

TEST(Samples, EqualityComparesEveryField) {
  msg::for_each_topic([](auto tag) {
    using T = typename decltype(tag)::type;
    const T a = test::distinct_sample<T>();
    EXPECT_EQ(a, a);
    int field = 0;
    msg::visit_fields(a, [&](const char* name, const auto&) {
      T b = a;
      int index = 0;
      msg::visit_fields(b, [&](const char*, auto& value) {
        if (index++ == field) perturb(value);
      });
      EXPECT_NE(a, b) << msg::TopicTraits<T>::name << "." << name;
      ++field;
    });
  });
}

}  // namespace
