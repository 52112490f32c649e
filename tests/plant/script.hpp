#pragma once
// The scripted controller of the lockstep test: a fixed, deterministic answer
// to each measurement (a proportional pitch law on rotor speed, a different
// offset per blade so that each blade's path is checked).

#include <array>

namespace windpitch::test {

inline std::array<double, 3> scripted_reference(double measured_rotor_speed_rad_s) {
  const double base = 0.19 + 3.0 * (measured_rotor_speed_rad_s - 162.0 / 95.0);
  return {base, base + 0.01, base - 0.01};
}

}  // namespace windpitch::test
