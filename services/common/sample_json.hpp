#pragma once
// Any IDL sample as JSON, field by field from the generated visitor: enums by
// name, bounded strings as strings, arrays as arrays. For tools and the
// console, not for per-sample control paths (it allocates).

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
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

template <class T>
void assign_json(const nlohmann::json& j, const char* name, T& value) {
  if constexpr (msg::IsIdlEnum<T>::value) {
    const auto e = msg::enum_from_name<T>(j.get<std::string>());
    if (!e) throw std::invalid_argument(std::string(name) + ": unknown name " + j.get<std::string>());
    value = *e;
  } else if constexpr (IsFixedString<T>::value) {
    value.assign(j.get<std::string>());
  } else {
    value = j.get<T>();
  }
}
}  // namespace detail

template <class T>
nlohmann::json to_json(const T& sample) {
  nlohmann::json out = nlohmann::json::object();
  msg::visit_fields(sample, [&out](const char* name, const auto& value) { out[name] = detail::value_json(value); });
  return out;
}

// The reverse: every field `j` has is set (the others are left); throws
// (nlohmann::json::exception or std::invalid_argument) on a wrong type or an
// unknown enum name.
template <class T>
void from_json(const nlohmann::json& j, T& sample) {
  msg::visit_fields(sample, [&j](const char* name, auto& value) {
    const auto it = j.find(name);
    if (it != j.end()) detail::assign_json(*it, name, value);
  });
}

}  // namespace windpitch::services
