#pragma once
// Checks one sample field by field and keeps the first reason it is not
// valid, for the count, the log and the alarm's message. Allocates nothing:
// the description is written into the caller's buffer.
//
//   SampleCheck c;
//   c.within("rotor_speed_rad_s", m.rotor_speed_rad_s, ranges.rotor_speed_rad_s)
//    .within("electrical_power_w", m.electrical_power_w, ranges.electrical_power_w);
//   if (!c.ok()) c.describe(text, sizeof text);   // "rotor_speed_rad_s = nan, not in [-0.17, 5.12]"

#include <chrono>
#include <cstddef>
#include <cstdint>

#include "windpitch/turbine/physical_ranges.hpp"

namespace windpitch {

class SampleCheck {
 public:
  // The value must be finite and inside the range.
  SampleCheck& within(const char* field, double value, turbine::ValueRange range);
  // Each of n values.
  SampleCheck& each_within(const char* field, const double* values, int n, turbine::ValueRange range);
  // A condition the caller decides, with its own reason (a static string).
  SampleCheck& require(bool holds, const char* reason);

  bool ok() const { return field_ == nullptr && reason_ == nullptr; }
  // "FIELD = VALUE, not in [LOW, HIGH]" or the reason; "" when ok. Returns text.
  const char* describe(char* text, std::size_t size) const;

 private:
  const char* field_ = nullptr;
  const char* reason_ = nullptr;
  int index_ = -1;  // the element of an array field, -1: a scalar
  double value_ = 0;
  turbine::ValueRange range_{};
};

// The signals every measurement of a turbine carries, checked alike wherever
// they arrive: a Measurement from the bus (messages/) and a law's input
// (control's GuardedLaw). Both name these fields alike; `time_field` names
// the time as the caller's type does.
template <class Measured>
SampleCheck& check_measured_signals(SampleCheck& c, const char* time_field, double time_s, const Measured& m,
                                    const turbine::PhysicalRanges& r) {
  return c.within(time_field, time_s, r.time_s)
      .within("rotor_speed_rad_s", m.rotor_speed_rad_s, r.rotor_speed_rad_s)
      .within("generator_speed_rad_s", m.generator_speed_rad_s, r.generator_speed_rad_s)
      .each_within("pitch_rad", m.pitch_rad.data(), 3, r.pitch_rad)
      .within("generator_torque_nm", m.generator_torque_nm, r.generator_torque_nm)
      .within("electrical_power_w", m.electrical_power_w, r.electrical_power_w);
}

// Which sequence numbers of one instance move forward. The first sample is
// accepted whatever its number; after it, a number above the last is
// accepted (a reader that fell behind a keep-last history skips samples),
// the last again is a repeat, and below it is rejected (a stale or replayed
// sample: a restarted writer is a new writer, which the caller follows
// afresh with reset()). A jump forward by more than max_jump is accepted
// only once the next sample continues from it: one corrupt number must not
// make every later sample look old.
enum class SequenceVerdict : std::uint8_t { next, repeat, backwards, unconfirmed_jump };

class SequenceTracker {
 public:
  explicit SequenceTracker(std::uint64_t max_jump = 100) : max_jump_(max_jump) {}
  SequenceVerdict observe(std::uint64_t sequence);
  void reset() { started_ = jump_pending_ = false; }
  bool started() const { return started_; }
  std::uint64_t last() const { return last_; }

 private:
  std::uint64_t max_jump_;
  bool started_ = false, jump_pending_ = false;
  std::uint64_t last_ = 0, jumped_to_ = 0;
};

// Which writer of an instance a reader follows: the first one heard, until
// it has been silent for longer than `silence`; then the next writer heard
// (a restarted plant is a new writer, and its numbers start again). Samples
// of any other writer are not followed: two plants, or a stranger, on one
// turbine's key must not take turns with the loop.
enum class FollowVerdict : std::uint8_t { followed, adopted, other };

// How long the plant followed for a turbine may be silent before another
// writer of its samples is followed instead (the controller's and the
// monitor's): fifty samples at 100 Hz, far past any jitter, and well inside
// the plant's own feather_after_s.
inline constexpr std::chrono::milliseconds kFollowedPlantSilence{500};

class WriterFollower {
 public:
  using Clock = std::chrono::steady_clock;
  explicit WriterFollower(std::chrono::nanoseconds silence) : silence_(silence) {}

  // Records a sample of `writer` at `now` and says whose it is; adopted: a
  // new writer is followed from this sample on.
  FollowVerdict observe(std::uint64_t writer, Clock::time_point now);
  // Whether a sample of `writer` at `now` would be followed (nothing recorded).
  bool follows(std::uint64_t writer, Clock::time_point now) const;
  std::uint64_t followed() const { return writer_; }

 private:
  std::chrono::nanoseconds silence_;
  std::uint64_t writer_ = 0;  // 0: none yet
  Clock::time_point last_heard_{};
};

}  // namespace windpitch
