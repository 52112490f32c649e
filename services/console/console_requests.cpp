#include "console_requests.hpp"

#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "windpitch/messages/fault_messages.hpp"

namespace windpitch::services {
using messages::fault_command;
using messages::to_fault;

using nlohmann::json;

namespace {

// A whole number from `least` to T's largest: json's get<unsigned>() would
// take -3 as 4294967293, and 2.5 as 2.
template <class T>
T whole_number(const json& j, const char* key, T least = 0) {
  const json& v = j.at(key);
  if (!v.is_number_unsigned() || v.get<std::uint64_t>() < least ||
      v.get<std::uint64_t>() > std::numeric_limits<T>::max()) {
    throw std::invalid_argument(std::string(key) + " must be a whole number from " + std::to_string(least) + " to " +
                                std::to_string(std::numeric_limits<T>::max()) + ", got " + v.dump());
  }
  return v.get<T>();
}

// The request's "kind", by its IDL name.
template <class E>
E enum_field(const json& j, const char* unknown) {
  const auto e = msg::enum_from_name<E>(j.at("kind").get<std::string>());
  if (!e) throw std::invalid_argument(unknown);
  return *e;
}

// "" once `parse` has filled its request whole, else why not: a body that is
// no JSON or lacks a field ("expected SHAPE: ..."), or a value refused.
template <class Parse>
std::string refusal(const char* shape, Parse&& parse) {
  try {
    parse();
    return "";
  } catch (const json::exception& e) {
    return std::string("expected ") + shape + ": " + e.what();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
}

}  // namespace

std::string parse_turbine_id(const std::string& text, std::uint32_t& out) {
  const bool digits = !text.empty() && text.size() <= 10 && text.find_first_not_of("0123456789") == std::string::npos;
  const unsigned long long id = digits ? std::stoull(text) : 0;
  if (id == 0 || id > UINT32_MAX) return "turbine must be a turbine id (1 to 4294967295), got '" + text + "'";
  out = static_cast<std::uint32_t>(id);
  return "";
}

std::string parse_ack(const std::string& body, msg::AlarmAck& out) {
  return refusal("{turbine_id, kind, alarm_id}", [&] {
    const json j = json::parse(body);
    msg::AlarmAck a{};
    a.turbine_id = whole_number<std::uint32_t>(j, "turbine_id", 1);
    a.kind = enum_field<msg::AlarmKind>(j, "unknown alarm kind");
    a.alarm_id = whole_number<std::uint64_t>(j, "alarm_id");
    a.acknowledged_by.assign(j.value("by", std::string("console")));
    out = a;
  });
}

std::string parse_inject(const std::string& body, msg::FaultCommand& out) {
  return refusal("{turbine_id, kind, ...}", [&] {
    const json j = json::parse(body);
    const auto kind = enum_field<msg::FaultKind>(j, "unknown fault kind");
    msg::FaultCommand c = fault_command(whole_number<std::uint32_t>(j, "turbine_id", 1), kind, j.value("clear", false));
    c.duration_s = j.value("duration_s", 0.0);
    c.blade_mask = j.contains("blade_mask") ? whole_number<std::uint32_t>(j, "blade_mask") : 0u;
    c.pitch_bias_rad = j.value("pitch_bias_rad", c.pitch_bias_rad);
    c.pitch_effectiveness = j.value("pitch_effectiveness", c.pitch_effectiveness);
    c.alpha_f1 = j.value("alpha_f1", c.alpha_f1);
    c.alpha_f2 = j.value("alpha_f2", c.alpha_f2);
    c.aero_torque_scale = j.value("aero_torque_scale", c.aero_torque_scale);
    c.drivetrain_efficiency = j.value("drivetrain_efficiency", c.drivetrain_efficiency);
    if (!(c.duration_s >= 0)) throw std::invalid_argument("duration_s must not be negative");
    if (!c.clear) plant::check_fault(to_fault(c));  // the plant's own rule, checked before sending
    c.issued_by.assign(j.value("by", std::string("console")));
    out = c;
  });
}

}  // namespace windpitch::services
