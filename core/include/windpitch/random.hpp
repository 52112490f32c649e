#pragma once
// Seeded standard-normal draws, the same on every platform: the standard
// library's normal_distribution is implementation-defined, so a run would not
// be reproduced from its seed on another toolchain. Box-Muller on the
// mt19937_64 engine, whose output the standard fixes.

#include <cmath>
#include <cstdint>
#include <random>

#include "windpitch/units.hpp"

namespace windpitch {

class GaussianSource {
 public:
  explicit GaussianSource(std::uint64_t seed) : engine_(seed) {}

  // One draw of N(0, 1).
  double next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = uniform_open();
    const double u2 = uniform_open();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(kTwoPi * u2);
    has_spare_ = true;
    return r * std::cos(kTwoPi * u2);
  }

 private:
  // Uniform on (0, 1): 53 random bits, never 0.
  double uniform_open() { return (static_cast<double>(engine_() >> 11) + 0.5) * (1.0 / 9007199254740992.0); }

  std::mt19937_64 engine_;
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace windpitch
