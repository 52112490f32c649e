#pragma once
// The plant library's signals as IDL samples (and back, for fault commands).
// Plain copies into preallocated samples: nothing allocates.

#include "windpitch/msg/windpitch.hpp"
#include "windpitch/plant/faults.hpp"
#include "windpitch/plant/plant_runtime.hpp"

namespace windpitch::services {

void fill_measurement(const plant::PlantRuntime& p, const plant::MeasuredSignals& m, std::uint32_t turbine_id,
                      msg::Measurement& out);

struct CommandCounters {
  std::uint64_t late = 0;         // commands that answered an older sample
  double last_latency_s = 0;      // measurement written to its command taken
};
void fill_truth(const plant::PlantRuntime& p, std::uint32_t turbine_id, const CommandCounters& counters,
                msg::PlantTruth& out);

// The library fault a FaultCommand asks for (its start is "now": 0).
plant::Fault to_fault(const msg::FaultCommand& command);
plant::FaultKind to_fault_kind(msg::FaultKind kind);

}  // namespace windpitch::services
