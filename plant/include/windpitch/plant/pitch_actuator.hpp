#pragma once
// One blade's hydraulic pitch actuator, second order (the paper's eq. 4), with
// the paper's faults: bias and effectiveness act on the reference (eq. 5,
// beta_u = rho beta_ref + Phi), dynamic change by the indicator pair
// (alpha_f1, alpha_f2) of eq. 49, added as in eq. 6:
//   beta'' = -w_n^2 beta - 2 w_n zeta beta' + w_n^2 beta_u + f_beta
//   f_beta = -a1 D(w^2) beta - 2 a2 D(w zeta) beta' + a1 D(w^2) beta_ref
// with D(w^2) = w_HL^2 - w_N^2 and D(w zeta) = w_HAC zeta_HAC - w_N zeta_N.
// Angles in rad. The blade never leaves [min, max]; its rate never exceeds
// the rate limit.

#include <array>
#include <cstdint>

#include "windpitch/units.hpp"

namespace windpitch::plant {

struct ActuatorCondition {
  double natural_frequency_rad_s;
  double damping_ratio;
};

// How a dynamic change meets bias and effectiveness loss.
//   paper:     eqs. 6 and 49 as printed: f_beta's input term uses beta_ref, so the
//              steady pitch is (w^2 beta_u + a1 D beta_ref) / (w^2 + a1 D);
//   benchmark: the benchmark's blend: the faulty w_n^2 multiplies beta_u, so the
//              steady pitch is beta_u whatever the dynamics.
// They agree when only one kind of actuator fault acts (docs/plant.md).
enum class ActuatorFaultModel : std::uint8_t { paper, benchmark };

struct PitchActuatorParameters {
  ActuatorCondition normal{11.11, 0.6};
  ActuatorCondition hydraulic_leak{3.42, 0.9};       // sets D(w^2) of eq. 49
  ActuatorCondition high_air_content{5.73, 0.45};    // sets D(w zeta) of eq. 49
  double min_pitch_rad = deg_to_rad(-2.0);
  double max_pitch_rad = deg_to_rad(90.0);
  double max_rate_rad_s = deg_to_rad(8.0);  // NREL 5 MW's 8 deg/s; <= 0: no limit
  ActuatorFaultModel fault_model = ActuatorFaultModel::paper;
};

struct ActuatorFaults {
  double bias_rad = 0;       // Phi
  double effectiveness = 1;  // rho, in (0, 1]
  double alpha_f1 = 0;       // eq. 49 indicators, 0 healthy
  double alpha_f2 = 0;
};

struct ActuatorState {
  double pitch_rad = 0;
  double rate_rad_s = 0;
};

// The squared natural frequency and the damping term 2 w zeta of the faulty
// actuator: w_n^2 + a1 D(w^2) and 2 (w_n zeta + a2 D(w zeta)).
struct ActuatorDynamics {
  double stiffness_rad2_s2;  // effective w_n^2 [1/s^2]
  double damping_rad_s;      // effective 2 w_n zeta [1/s]
  double input_gain_rad2_s2; // the gain on beta_u: w_n^2 (eq. 6)
  double reference_gain_rad2_s2;  // the gain on beta_ref from f_beta: a1 D(w^2)
  double max_rate_rad_s;          // the rate limit; <= 0: none
};
ActuatorDynamics actuator_dynamics(const PitchActuatorParameters& p, const ActuatorFaults& f);

// d/dt of (pitch, rate) for reference beta_ref [rad]. The rate limit is part
// of the dynamics: the pitch moves at most at the limit, and the rate does
// not grow past it. (Clamping the rate only after each integration step
// would let the pitch overshoot the limit inside every step: an error of the
// order of the step, so the run would depend on the step size.)
std::array<double, 2> actuator_derivative(const ActuatorDynamics& d, const ActuatorFaults& f,
                                          const ActuatorState& x, double reference_rad);

// Holds the blade inside its position and rate limits (after each sub-step:
// what is left of them once the dynamics respect the rate limit).
ActuatorState apply_limits(const PitchActuatorParameters& p, ActuatorState x);

}  // namespace windpitch::plant
