#include "periodic.hpp"

#include <cerrno>

namespace windpitch::services {
namespace {

constexpr long kNsPerS = 1000000000L;

bool before(const timespec& a, const timespec& b) {
  return a.tv_sec < b.tv_sec || (a.tv_sec == b.tv_sec && a.tv_nsec < b.tv_nsec);
}

}  // namespace

PeriodicSchedule::PeriodicSchedule(std::chrono::nanoseconds period) : period_(period) {
  clock_gettime(CLOCK_MONOTONIC, &next_);
}

bool PeriodicSchedule::wait_for_next_cycle() {
  if (!advance()) return false;
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next_, nullptr) == EINTR) {
  }
  return true;
}

std::chrono::steady_clock::time_point PeriodicSchedule::deadline() const {
  return std::chrono::steady_clock::time_point(std::chrono::seconds(next_.tv_sec) +
                                               std::chrono::nanoseconds(next_.tv_nsec));
}

bool PeriodicSchedule::advance() {
  const long long ns = next_.tv_nsec + period_.count();
  next_.tv_sec += static_cast<time_t>(ns / kNsPerS);
  next_.tv_nsec = static_cast<long>(ns % kNsPerS);
  ++cycles_;
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  if (before(next_, now)) {
    ++overruns_;
    return false;
  }
  return true;
}

}  // namespace windpitch::services
