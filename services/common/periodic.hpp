#pragma once
// A periodic loop on absolute deadlines of CLOCK_MONOTONIC: deadline k is
// start + k period, whatever the loop did before, so lateness never
// accumulates into drift. A cycle whose work ends after its deadline is an
// overrun: counted, and the loop goes on with the next deadline.

#include <time.h>

#include <chrono>
#include <cstdint>

namespace windpitch::services {

class PeriodicSchedule {
 public:
  explicit PeriodicSchedule(std::chrono::nanoseconds period);

  // Sleeps until the end of the present cycle; false (and an overrun counted)
  // when that time has already passed.
  bool wait_for_next_cycle();

  // For a loop that waits on something else (a reader) until the deadline:
  // moves to the end of the present cycle, false (and an overrun counted)
  // when it has already passed; deadline() is then that end.
  bool advance();
  std::chrono::steady_clock::time_point deadline() const;  // steady_clock is CLOCK_MONOTONIC

  std::uint64_t overruns() const { return overruns_; }
  std::uint64_t cycles() const { return cycles_; }

 private:
  std::chrono::nanoseconds period_;
  timespec next_{};
  std::uint64_t overruns_ = 0;
  std::uint64_t cycles_ = 0;
};

}  // namespace windpitch::services
