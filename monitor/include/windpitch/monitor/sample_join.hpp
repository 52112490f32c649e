#pragma once
// The join of one turbine's plant truths with the controllers' states of the
// same samples, without DDS. With hot standby every controller sends a state
// for every sample: a truth is judged with the state of the controller whose
// command the plant applied for that sample, which the next truth names
// (PlantTruth.controller_in_command: whose command was applied last), so that
// e1 and e2 are judged across a change of controller on the bounds and the
// alpha_1 of the law that was flying the turbine.
//
// A truth is judged once that state has come, or without it when the wait
// for it is over: in real time a wall-clock wait (kStateWait); in lockstep
// (Pacing::plant) no wall-clock wait at all, only the plant's pace: a truth
// waits until kCapacity newer ones are queued behind it (the controller paces
// itself to its state readers well within that) or the run ends. Fixed
// rings, nothing allocated after construction; the caller gives the time
// (steady clock), so that the rules can be tested without waiting.

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>

#include "windpitch/latency_histogram.hpp"
#include "windpitch/monitor/turbine_monitor.hpp"

namespace windpitch::monitor {

using ControllerName = std::array<char, 16>;  // as PlantTruth and ControllerState carry it, 0-terminated

// What one controller said of one sample (from ControllerState).
struct StateOfSample {
  std::uint64_t sequence = 0;  // the measurement it answers
  ControllerName controller{};
  std::int32_t strength = 0;   // its ownership strength: with no applied controller named, the stronger's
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
  bool command_answered = false;  // a command has been applied or clamped
  ControllerName applied_last{};  // whose command was applied last, before this sample ("" : none yet)
  LoopTiming loop;
};

// A truth ready to be judged, and the controller's signals to judge it with.
struct JoinedSample {
  TruthOfSample truth;
  ControllerSample controller;  // state_of_this_sample says whether the applied controller's state came
};

enum class Pacing {
  real_time,  // a state lost for good must be alarmed on time: wait kStateWait
  plant,      // lockstep: the plant waits for its controllers, so the states come; no wall-clock wait
};

class SampleJoin {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::size_t kCapacity = 512;  // samples waiting at most; more are judged without waiting
  static constexpr std::size_t kStatesPerSample = 4;  // controllers answering one sample (hot standby)
  // No controller, or one that lost the state: judged, and alarmed, on time.
  static constexpr std::chrono::milliseconds kStateWait{200};
  // Discovery is not symmetric: the monitor may match a controller a moment
  // after the plant, and the controller's transient-local history then
  // repairs the states its reader missed before it knew the writer. So until
  // a ControllerState writer has first been matched the wait is longer, and
  // never ends sooner than kHistoryRepair after that match.
  static constexpr std::chrono::milliseconds kStateWaitBeforeDiscovery{2000}, kHistoryRepair{1000};

  explicit SampleJoin(Pacing pacing = Pacing::real_time) : pacing_(pacing) {}

  void add_state(const StateOfSample& s);
  // The latest command's pitch references, for samples without their state.
  void note_command(const std::array<double, 3>& pitch_reference_rad);
  // Once, at the first ControllerState writer ever matched; later calls are ignored.
  void state_writer_matched(Clock::time_point now);

  // False when full: take_oldest first.
  bool add_truth(const TruthOfSample& t, Clock::time_point came);
  // The oldest truth if it may be judged at `now`: the next truth has named
  // whose command was applied for it and that controller's state has come,
  // or the wait for them is over.
  bool take_ready(Clock::time_point now, JoinedSample& out);
  // The oldest truth, judged with what has come (when full, and at exit).
  bool take_oldest(JoinedSample& out);
  std::size_t waiting() const { return count_; }

 private:
  struct Waiting {
    TruthOfSample truth;
    Clock::time_point came{};
    bool applied_known = false;  // the next truth has come
    ControllerName applied{};    // whose command was applied for this sample
  };
  // The state to judge a waiting truth with, or nullptr.
  const StateOfSample* state_for(const Waiting& w) const;
  const StateOfSample* state_of(std::uint64_t sequence, const ControllerName& controller) const;
  const StateOfSample* strongest_state_of(std::uint64_t sequence) const;
  Clock::time_point judge_without_state_at(Clock::time_point came) const;

  Pacing pacing_;
  std::array<Waiting, kCapacity> waiting_{};
  std::size_t head_ = 0, count_ = 0;
  // By sequence % kCapacity, one entry per controller.
  std::array<std::array<StateOfSample, kStatesPerSample>, kCapacity> states_{};
  std::array<std::array<bool, kStatesPerSample>, kCapacity> state_filled_{};
  ControllerSample latest_;  // the controller's latest signals
  bool command_seen_ = false;
  bool state_writer_matched_ = false;
  Clock::time_point state_writer_matched_at_{};
};

}  // namespace windpitch::monitor
