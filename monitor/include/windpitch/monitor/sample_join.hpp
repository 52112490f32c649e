#pragma once
// The join of one turbine's plant truths with the controller's states of the
// same samples, without DDS: a truth is judged with the state of its own
// sample once that has come, or without it when the wait for it is over.
// Fixed rings, nothing allocated after construction; the caller gives the
// time (steady clock), so that the rules can be tested without waiting.

#include "windpitch/latency_histogram.hpp"
#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>

#include "windpitch/monitor/turbine_monitor.hpp"

namespace windpitch::monitor {

// What the controller said of one sample (from ControllerState).
struct StateOfSample {
  std::uint64_t sequence = 0;  // the measurement it answers
  std::int32_t strength = 0;   // the controller's ownership strength: of two states of one sample, the stronger's
  bool has_constraints = false;
  double e1_upper_rad_s = 0, e1_lower_rad_s = 0;
  double e2_upper_rad_s2 = 0, e2_lower_rad_s2 = 0;
  double alpha1_rad_s2 = 0;
  std::array<double, 3> pitch_reference_rad{};
};

// What the plant measured of its loop with the controller, whole run.
struct LoopTiming {
  std::uint64_t commands_late = 0, samples_unanswered = 0;
  LatencyPercentiles round_trip;  // measurement written to its command taken (count unused)
};

// One sample of the plant's truth (from PlantTruth), and what the plant says
// of the commands it was sent.
struct TruthOfSample {
  std::uint64_t sequence = 0;
  PlantSample plant;
  bool command_answered = false;       // a command has been applied or clamped
  LoopTiming loop;
};

// A truth ready to be judged, and the controller's signals to judge it with.
struct JoinedSample {
  TruthOfSample truth;
  ControllerSample controller;  // state_of_this_sample says whether its own state came
};

class SampleJoin {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::size_t kCapacity = 512;  // samples waiting at most; more are judged without waiting
  // No controller, or one that lost the state: judged, and alarmed, on time.
  static constexpr std::chrono::milliseconds kStateWait{200};
  // Discovery is not symmetric: the monitor may match a controller a moment
  // after the plant, and the controller's transient-local history then
  // repairs the states its reader missed before it knew the writer. So until
  // a ControllerState writer has first been matched the wait is longer, and
  // never ends sooner than kHistoryRepair after that match.
  static constexpr std::chrono::milliseconds kStateWaitBeforeDiscovery{2000}, kHistoryRepair{1000};

  void add_state(const StateOfSample& s);
  // The latest command's pitch references, for samples without their state.
  void note_command(const std::array<double, 3>& pitch_reference_rad);
  // Once, at the first ControllerState writer ever matched; later calls are ignored.
  void state_writer_matched(Clock::time_point now);

  // False when full: take_oldest first.
  bool add_truth(const TruthOfSample& t, Clock::time_point came);
  // The oldest truth if it may be judged at `now`: its state has come or the
  // wait for it is over.
  bool take_ready(Clock::time_point now, JoinedSample& out);
  // The oldest truth, judged with what has come (when full, and at exit).
  bool take_oldest(JoinedSample& out);
  std::size_t waiting() const { return count_; }

 private:
  bool has_state(const TruthOfSample& t) const;
  Clock::time_point judge_without_state_at(Clock::time_point came) const;

  std::array<TruthOfSample, kCapacity> truths_{};
  std::array<Clock::time_point, kCapacity> came_{};
  std::size_t head_ = 0, count_ = 0;
  std::array<StateOfSample, kCapacity> states_{};  // by sequence % kCapacity
  std::array<bool, kCapacity> state_filled_{};
  ControllerSample latest_;  // the controller's latest signals
  bool command_seen_ = false;
  bool state_writer_matched_ = false;
  Clock::time_point state_writer_matched_at_{};
};

}  // namespace windpitch::monitor
