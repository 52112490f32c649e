#pragma once
// FaultCommand, the one way it is made and read: `windpitch inject` and the
// console build it alike, the plant turns it into a library fault.

#include <cstdint>

#include "windpitch/msg/windpitch.hpp"
#include "windpitch/plant/faults.hpp"

namespace windpitch::messages {

plant::FaultKind to_fault_kind(msg::FaultKind kind);
msg::FaultKind to_msg(plant::FaultKind kind);

// An order for `kind` on `turbine_id` with every value field at "no fault"
// (bias 0 rad, effectiveness 1, indicators 0, C_q scale 1, efficiency 1):
// the caller sets the value of its own kind, the duration and the blades.
msg::FaultCommand fault_command(std::uint32_t turbine_id, msg::FaultKind kind, bool clear);

// The library fault a FaultCommand asks for (its start is "now": 0).
plant::Fault to_fault(const msg::FaultCommand& command);

}  // namespace windpitch::messages
