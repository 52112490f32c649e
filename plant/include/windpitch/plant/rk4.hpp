#pragma once
// Classical fixed-step fourth-order Runge-Kutta on a fixed-size state.
//
// Why RK4 with fixed sub-steps: the drive train's torsional mode is near
// 4.5 Hz (28 rad/s), the generator lag 50 rad/s, the pitch actuators
// 11 rad/s. With 5 ms sub-steps the largest |lambda h| is 0.25, well inside
// RK4's stability region (|lambda h| < 2.8 on the imaginary axis), and the
// steps taken depend only on the state, so a run is reproduced bit for bit.
// plant/test/step_convergence_test chooses the step against a fine one.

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
