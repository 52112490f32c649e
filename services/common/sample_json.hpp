#pragma once
// Any IDL sample as JSON, field by field from the generated visitor: enums by
// name, bounded strings as strings, arrays as arrays. For tools and the
// console, not for per-sample control paths (it allocates).

#include <nlohmann/json.hpp>
#include <type_traits>

#include "windpitch/msg/windpitch.hpp"

namespace windpitch::services {

namespace detail {
template <class T>
struct IsFixedString : std::false_type {};
template <std::size_t N>
struct IsFixedString<msg::FixedString<N>> : std::true_type {};

template <class T>
nlohmann::json value_json(const T& value) {
  if constexpr (msg::IsIdlEnum<T>::value) {
    return msg::enum_name(value);
  } else if constexpr (IsFixedString<T>::value) {
    return std::string(value.view());
  } else {
    return value;  // arithmetic, and std::array of arithmetic
  }
}
}  // namespace detail

template <class T>
nlohmann::json to_json(const T& sample) {
  nlohmann::json out = nlohmann::json::object();
  msg::visit_fields(sample, [&out](const char* name, const auto& value) { out[name] = detail::value_json(value); });
  return out;
}

}  // namespace windpitch::services
