#include "windpitch/plant/command_guard.hpp"

#include <algorithm>
#include <cmath>

namespace windpitch::plant {

CommandVerdict CommandGuard::accept(const std::array<double, 3>& command_rad) {
  for (double v : command_rad) {
    if (!std::isfinite(v)) {
      ++rejected_;
      return CommandVerdict::rejected;
    }
  }
  bool clamped = false;
  for (int i = 0; i < 3; ++i) {
    const double v = std::clamp(command_rad[i], limits_.min_rad, limits_.max_rad);
    clamped = clamped || v != command_rad[i];
    last_[i] = v;
  }
  ++(clamped ? clamped_ : applied_);
  return clamped ? CommandVerdict::clamped : CommandVerdict::applied;
}

}  // namespace windpitch::plant
