#pragma once
// Classical fixed-step fourth-order Runge-Kutta on a fixed-size state.
//
// Why RK4 with a fixed sub-step: the drive train's torsional mode is near
// 4.5 Hz (28 rad/s), the generator lag 50 rad/s, the pitch actuators
// 11 rad/s. With a 1 ms sub-step the largest |lambda h| is 0.05, deep inside
// RK4's stability region (|lambda h| < 2.8 on the imaginary axis) and with a
// local error of order (lambda h)^5 / 120, about 3e-9: accurate, and, unlike
// a variable-step solver, deterministic in its number of evaluations, so a
// run is reproduced bit for bit. plant/test/drivetrain_test checks the
// convergence against a finer step.

#include <array>
#include <cstddef>

namespace windpitch::plant {

template <std::size_t N>
using State = std::array<double, N>;

template <std::size_t N>
State<N> add_scaled(const State<N>& x, double h, const State<N>& k) {
  State<N> out;
  for (std::size_t i = 0; i < N; ++i) out[i] = x[i] + h * k[i];
  return out;
}

// One step of dx/dt = f(x) over h [s]; f is called four times.
template <std::size_t N, class Derivative>
State<N> rk4_step(const State<N>& x, double h, Derivative&& f) {
  const State<N> k1 = f(x);
  const State<N> k2 = f(add_scaled(x, h / 2, k1));
  const State<N> k3 = f(add_scaled(x, h / 2, k2));
  const State<N> k4 = f(add_scaled(x, h, k3));
  State<N> out;
  for (std::size_t i = 0; i < N; ++i) out[i] = x[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  return out;
}

}  // namespace windpitch::plant

namespace windpitch::plant {

// One step of dx/dt = f(t, x) from time t over h [s].
template <std::size_t N, class Derivative>
State<N> rk4_step(const State<N>& x, double t, double h, Derivative&& f) {
  const State<N> k1 = f(t, x);
  const State<N> k2 = f(t + h / 2, add_scaled(x, h / 2, k1));
  const State<N> k3 = f(t + h / 2, add_scaled(x, h / 2, k2));
  const State<N> k4 = f(t + h, add_scaled(x, h, k3));
  State<N> out;
  for (std::size_t i = 0; i < N; ++i) out[i] = x[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  return out;
}

}  // namespace windpitch::plant
