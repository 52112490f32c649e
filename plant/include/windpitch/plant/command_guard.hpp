#pragma once
// What the plant does with a pitch reference before its actuators see it: a
// value that is not finite is never applied (the last good reference is
// kept), one outside the allowed range is clamped to it. The allowed range of
// the reference is a setting of its own, apart from the blade's -2 to 90 deg:
// the paper's bias and effectiveness faults act on the reference (eq. 5), and
// compensating them can need a reference outside the blade's range
// (docs/plant.md).

#include <array>
#include <cstdint>

#include "windpitch/units.hpp"

namespace windpitch::plant {

enum class CommandVerdict : std::uint8_t { applied, clamped, rejected };

struct ReferenceLimits {
  double min_rad = deg_to_rad(-2.0);
  double max_rad = deg_to_rad(90.0);
};

class CommandGuard {
 public:
  CommandGuard(ReferenceLimits limits, std::array<double, 3> initial_reference_rad)
      : limits_(limits), last_(initial_reference_rad) {}

  // The reference to apply for this command. Allocates nothing.
  CommandVerdict accept(const std::array<double, 3>& command_rad);
  const std::array<double, 3>& reference() const { return last_; }

  std::uint64_t applied() const { return applied_; }
  std::uint64_t clamped() const { return clamped_; }
  std::uint64_t rejected() const { return rejected_; }

 private:
  ReferenceLimits limits_;
  std::array<double, 3> last_;
  std::uint64_t applied_ = 0, clamped_ = 0, rejected_ = 0;
};

}  // namespace windpitch::plant
