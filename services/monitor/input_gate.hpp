#pragma once
// What the monitor checks of one turbine's inputs before a statistic or an
// alarm check sees them (docs/reliability.md): every PlantTruth and
// ControllerState is checked against the turbine's physical ranges; truths
// must come from the one plant followed and move forward; and what the
// controller and the plant say they refused (ControllerState.inputs_rejected,
// PlantTruth.commands_rejected) is noticed when it grows. Each check returns
// nullptr when all is well, or why not (text kept here until the next call).
// Nothing allocates.

#include <array>
#include <chrono>
#include <cstdint>

#include "windpitch/msg/windpitch.hpp"
#include "windpitch/sample_check.hpp"
#include "windpitch/turbine/physical_ranges.hpp"

namespace windpitch::services {

class InputGate {
 public:
  using Clock = std::chrono::steady_clock;
  explicit InputGate(const turbine::PhysicalRanges& ranges);

  // Whether the truth may be judged; nullptr: yes.
  const char* check_truth(const msg::PlantTruth& t, std::uint64_t writer, Clock::time_point now);
  // Whether the state may be joined to its truth; nullptr: yes.
  const char* check_state(const msg::ControllerState& s);
  // New refusals the plant reports in this truth, or nullptr.
  const char* plant_refusals(const msg::PlantTruth& t);
  // New refusals the controller reports in this state, or nullptr.
  const char* controller_refusals(const msg::ControllerState& s);

 private:
  struct ControllerCount {
    msg::FixedString<15> name;
    std::uint64_t rejected = 0;
  };
  static constexpr int kControllers = 8;  // controllers of one turbine remembered (hot standby: 2 or 3)

  const char* say(const char* what, const SampleCheck& check);

  turbine::PhysicalRanges ranges_;
  WriterFollower plant_;
  SequenceTracker truth_sequence_;
  std::uint64_t plant_rejected_ = 0;
  std::array<ControllerCount, kControllers> controllers_{};
  int controller_count_ = 0;
  char reason_[120] = "";
};

}  // namespace windpitch::services
