#pragma once
// Bumpless transfer: what a law needs to tell the reference the pitch drives
// followed (ControllerInput's echo) from its own. A law whose last references
// do not include the echo was not flying the turbine over the last sample (a
// hot standby, or a plant feathering on its own), and drives the states that
// integrate its output from the applied reference instead, so that its next
// command is the one it would give had its own been applied
// (docs/reliability.md, "Bumpless transfer").

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>

#include "windpitch/control/pitch_law.hpp"

namespace windpitch::control {

// The law's last references [rad]: an applied reference among them is the
// law's own, applied late (a delayed or held command). More than the longest
// delay a plant applies (10 samples).
class RecentReferences {
 public:
  void clear() { count_ = next_ = 0; }
  void remember(double reference_rad) {
    sent_[next_] = reference_rad;
    next_ = (next_ + 1) % sent_.size();
    count_ = std::min(count_ + 1, sent_.size());
  }
  bool contains(double reference_rad) const {
    for (std::size_t i = 0; i < count_; ++i) {
      if (std::abs(sent_[i] - reference_rad) <= 1e-9) return true;  // the law's own, to the collective's rounding
    }
    return false;
  }
  bool empty() const { return count_ == 0; }

 private:
  std::array<double, 16> sent_{};
  std::size_t count_ = 0, next_ = 0;
};

// The collective reference the plant applied over the last sample, when it
// is not one of the law's own; nothing before the law's first output.
inline std::optional<double> foreign_applied_reference(const ControllerInput& in, const RecentReferences& own) {
  if (!in.has_applied_reference || own.empty()) return std::nullopt;
  const double applied = collective_pitch(in.pitch_reference_applied_rad);
  if (own.contains(applied)) return std::nullopt;
  return applied;
}

}  // namespace windpitch::control
