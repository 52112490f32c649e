#pragma once
// The check every sample a service takes passes before anything uses it:
// finite, inside the turbine's physical ranges, enums that exist. Returns
// the check with the first reason it failed (SampleCheck::describe).
// Sequence numbers and writers are the caller's (SequenceTracker,
// WriterFollower in windpitch/sample_check.hpp): they need the instance's
// history. Nothing allocates.

#include "windpitch/msg/windpitch.hpp"
#include "windpitch/sample_check.hpp"
#include "windpitch/turbine/physical_ranges.hpp"

namespace windpitch::messages {

SampleCheck check_sample(const msg::Measurement& m, const turbine::PhysicalRanges& r);
SampleCheck check_sample(const msg::PitchCommand& c, const turbine::PhysicalRanges& r);
SampleCheck check_sample(const msg::PlantTruth& t, const turbine::PhysicalRanges& r);
SampleCheck check_sample(const msg::ControllerState& s, const turbine::PhysicalRanges& r);
SampleCheck check_sample(const msg::FaultCommand& f);
SampleCheck check_sample(const msg::AlarmAck& a);

}  // namespace windpitch::messages
