#pragma once
// The plant library's signals as IDL samples and back (fault commands: fault_messages.hpp).
// Plain copies into preallocated samples: nothing allocates.

#include <optional>

#include "windpitch/latency_histogram.hpp"
#include "windpitch/msg/windpitch.hpp"
#include "windpitch/plant/plant_runtime.hpp"

namespace windpitch::messages {

void fill_measurement(const plant::PlantRuntime& p, const plant::MeasuredSignals& m, std::uint32_t turbine_id,
                      msg::Measurement& out);

// The round-trip percentiles into a PlantTruth or a MonitorReport (both name
// them alike) [s].
template <class Sample>
void fill_round_trip(const LatencyPercentiles& r, Sample& out) {
  out.round_trip_p50_s = r.p50_s;
  out.round_trip_p90_s = r.p90_s;
  out.round_trip_p99_s = r.p99_s;
  out.round_trip_p999_s = r.p999_s;
  out.round_trip_max_s = r.max_s;
}

struct CommandCounters {
  std::uint64_t late = 0;         // commands that answered an older sample
  std::uint64_t late_applied = 0; // of those, the owner's answer to the sample before, applied for want of one
  std::uint64_t stood_in = 0;     // samples given another controller's answer while the owner kept command
  std::uint64_t invalid = 0;      // refused before the guard: out of range, bad enum (sample_validation.hpp)
  double last_latency_s = 0;      // measurement written to its command taken
  LatencyPercentiles round_trip;  // of every command applied since start
  msg::FixedString<15> controller_in_command;  // whose command was applied last
  std::uint64_t controller_changes = 0;
  // The first sample given no answer of its own in time (none, or a late
  // answer to the one before): a real-time run equals the lockstep run up to it.
  std::optional<std::uint64_t> first_untimely_sample;
};
void fill_truth(const plant::PlantRuntime& p, std::uint32_t turbine_id, const CommandCounters& counters,
                msg::PlantTruth& out);

// A PlantTruth as the plant library's truth, and its mode (what `windpitch
// record` writes as `windpitch sim` does).
plant::TurbineTruth turbine_truth_of(const msg::PlantTruth& m);
plant::PlantMode plant_mode_of(msg::PlantMode m);

}  // namespace windpitch::messages
