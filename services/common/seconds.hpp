#pragma once
// Command-line durations are seconds as doubles; the bus and the clocks take
// std::chrono durations.

#include <chrono>

namespace windpitch::services {

inline std::chrono::nanoseconds from_seconds(double seconds) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(seconds));
}

}  // namespace windpitch::services
