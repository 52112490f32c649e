#pragma once
// The law's output as the ControllerState sample of its step: a plain copy
// into a preallocated sample, nothing allocates.

#include <cstdint>

#include "windpitch/control/guarded_law.hpp"
#include "windpitch/control/pitch_law.hpp"
#include "windpitch/msg/windpitch.hpp"

namespace windpitch::messages {

// Fills every per-step field of `out` (law, vendor and name are the
// service's, set once).
void fill_state(const msg::Measurement& answered, const control::ControllerOutput& output,
                std::int64_t compute_time_ns, msg::ControllerState& out);

msg::LawStatus to_msg(control::LawStatus status);

// The law's output as a ControllerState says; NaN everywhere without one.
control::ControllerOutput controller_output_of(const msg::ControllerState* s);

}  // namespace windpitch::messages
