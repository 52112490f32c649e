#pragma once
// What the console takes from a browser, read without DDS: a request body is
// text from anyone, checked whole before anything is sent on the bus. Each
// parse_* fills `out` and returns "" or returns why the request is refused
// (the console answers 400 with it).

#include <cstdint>
#include <string>

#include "windpitch/msg/windpitch.hpp"

namespace windpitch::services {

// ?turbine=ID: a turbine id, 1 to 4294967295.
std::string parse_turbine_id(const std::string& text, std::uint32_t& out);
// POST /api/ack: {turbine_id, kind, alarm_id[, by]}. wall_time_ns is left.
std::string parse_ack(const std::string& body, msg::AlarmAck& out);
// POST /api/inject: {turbine_id, kind[, clear, duration_s, blade_mask, the
// fault's value, by]}, checked by the plant's own rule. command_id is left.
std::string parse_inject(const std::string& body, msg::FaultCommand& out);

}  // namespace windpitch::services
