#pragma once
// CLOCK_REALTIME as the topics carry it (the *_wall_time_ns fields).

#include <chrono>
#include <cstdint>

namespace windpitch::services {

inline std::int64_t wall_time_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace windpitch::services
