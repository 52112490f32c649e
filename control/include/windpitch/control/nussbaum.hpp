#pragma once
// The Nussbaum-type gain of the paper's eq. 33: N(zeta) = zeta^2 cos(zeta).
// Definition 3: its integral from s0 to s has limsup +inf and liminf -inf as
// s grows, so an adaptive zeta can always find a gain of the right sign and
// size, whatever the sign of the unknown control gain.

#include <cmath>

namespace windpitch::control {

inline double nussbaum_gain(double zeta) { return zeta * zeta * std::cos(zeta); }

// Integral of N from 0 to s: (s^2 - 2) sin s + 2 s cos s.
inline double nussbaum_integral(double s) { return (s * s - 2) * std::sin(s) + 2 * s * std::cos(s); }

}  // namespace windpitch::control
