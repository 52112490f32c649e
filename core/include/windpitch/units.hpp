#pragma once
// Angles: SI (rad) inside windpitch; degrees only at the edges where the
// paper and the benchmark use them (configuration files, reports).

namespace windpitch {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2 * kPi;
inline constexpr double kRadPerDeg = kPi / 180.0;

constexpr double deg_to_rad(double deg) { return deg * kRadPerDeg; }
constexpr double rad_to_deg(double rad) { return rad / kRadPerDeg; }

}  // namespace windpitch
