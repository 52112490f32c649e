#pragma once
// A pitch law behind the checks every sample passes first. A law computes;
// GuardedLaw decides whether it may:
//
//   - the input must be finite and inside the turbine's physical ranges, and
//     its time must move forward; otherwise the law is not stepped and the
//     last output is held (status held_invalid_input);
//   - after a step, the law's state and output must be finite; otherwise the
//     law restarts from this sample and the last output is held
//     (held_law_failed);
//   - a gap in time longer than max_gap_s (a plant or a controller that was
//     paused) restarts the law from the present sample (restarted): the
//     paper's constraints hold from arbitrary initial conditions (Section 5).
//     The first sample after the gap is held until the next continues from
//     it: one corrupt time must not make every later sample look old;
//   - after max_held_samples held outputs in a row, or when the output held
//     is older than max_gap_s (this controller was paused), answer() is
//     false: the caller stops answering and the plant's own hold-then-feather
//     (or a standby controller) takes over (silent), rather than a blade held
//     on a stale reference.
//
// Like ros2_control's return_type and ROSCO's aviFAIL, the status says what
// happened to each sample. Allocates nothing per sample.

#include <cstdint>

#include "windpitch/control/pitch_law.hpp"
#include "windpitch/turbine/physical_ranges.hpp"

namespace windpitch::control {

enum class LawStatus : std::uint8_t { ok, held_invalid_input, held_law_failed, restarted, silent };
const char* to_string(LawStatus status);

struct GuardSettings {
  int max_held_samples = 10;  // 0.1 s at 100 Hz: well inside the plant's hold (docs/reliability.md)
  double max_gap_s = 0.5;     // a longer silence restarts the law
};

class GuardedLaw {
 public:
  // `law` must outlive this object.
  GuardedLaw(PitchLaw& law, const turbine::PhysicalRanges& ranges, double sample_time_s, GuardSettings settings = {});

  // One sample: the law's output, or the held one (see status()).
  const ControllerOutput& step(const ControllerInput& input);
  // A sample the caller's own checks refused (`why` is kept): the law is not
  // stepped and the last output is held, as for an invalid input.
  const ControllerOutput& reject(const char* why, double time_s);
  // The law starts afresh with the next sample (a new writer followed).
  void restart() { started_ = false; }

  LawStatus status() const { return status_; }
  // false: nothing valid to send for this sample (before the first valid
  // one, or held too long); the caller does not answer it.
  bool answer() const { return status_ != LawStatus::silent && has_output_; }
  const ControllerOutput& output() const { return output_; }
  // What was wrong with the last rejected input or failed step, "" if none.
  const char* last_rejection() const { return rejection_; }
  std::uint64_t rejected_inputs() const { return rejected_inputs_; }
  std::uint64_t law_failures() const { return law_failures_; }
  std::uint64_t restarts() const { return restarts_; }

 private:
  bool input_valid(const ControllerInput& input);
  void hold(LawStatus status, double time_s);

  PitchLaw* law_;
  turbine::PhysicalRanges ranges_;
  double sample_time_s_;
  GuardSettings settings_;
  ControllerOutput output_{};
  bool has_output_ = false;
  double output_time_s_ = 0;  // of the input the output answers
  bool started_ = false;
  double last_time_s_ = 0;
  bool jump_pending_ = false;  // a sample far ahead in time came, not yet confirmed
  double jumped_to_s_ = 0;
  int held_in_row_ = 0;
  LawStatus status_ = LawStatus::ok;
  char rejection_[112] = "";
  std::uint64_t rejected_inputs_ = 0, law_failures_ = 0, restarts_ = 0;
};

}  // namespace windpitch::control
