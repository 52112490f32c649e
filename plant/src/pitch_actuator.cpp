#include "windpitch/plant/pitch_actuator.hpp"

#include <algorithm>

namespace windpitch::plant {

ActuatorDynamics actuator_dynamics(const PitchActuatorParameters& p, const ActuatorFaults& f) {
  const double wn = p.normal.natural_frequency_rad_s, zn = p.normal.damping_ratio;
  const double d_w2 = p.hydraulic_leak.natural_frequency_rad_s * p.hydraulic_leak.natural_frequency_rad_s - wn * wn;
  const double d_wz =
      p.high_air_content.natural_frequency_rad_s * p.high_air_content.damping_ratio - wn * zn;
  ActuatorDynamics d;
  d.stiffness_rad2_s2 = wn * wn + f.alpha_f1 * d_w2;
  d.damping_rad_s = 2.0 * (wn * zn + f.alpha_f2 * d_wz);
  d.max_rate_rad_s = p.max_rate_rad_s;
  if (p.fault_model == ActuatorFaultModel::paper) {
    d.input_gain_rad2_s2 = wn * wn;
    d.reference_gain_rad2_s2 = f.alpha_f1 * d_w2;
  } else {
    d.input_gain_rad2_s2 = d.stiffness_rad2_s2;
    d.reference_gain_rad2_s2 = 0;
  }
  return d;
}

std::array<double, 2> actuator_derivative(const ActuatorDynamics& d, const ActuatorFaults& f,
                                          const ActuatorState& x, double reference_rad) {
  const double actuated = f.effectiveness * reference_rad + f.bias_rad;  // eq. 5
  const double limit = d.max_rate_rad_s;
  const double rate = limit > 0 ? std::clamp(x.rate_rad_s, -limit, limit) : x.rate_rad_s;
  double acceleration = -d.stiffness_rad2_s2 * x.pitch_rad - d.damping_rad_s * rate +
                        d.input_gain_rad2_s2 * actuated + d.reference_gain_rad2_s2 * reference_rad;
  if (limit > 0 && ((rate >= limit && acceleration > 0) || (rate <= -limit && acceleration < 0))) acceleration = 0;
  return {rate, acceleration};
}

ActuatorState apply_limits(const PitchActuatorParameters& p, ActuatorState x) {
  if (p.max_rate_rad_s > 0) x.rate_rad_s = std::clamp(x.rate_rad_s, -p.max_rate_rad_s, p.max_rate_rad_s);
  if (x.pitch_rad <= p.min_pitch_rad) {
    x.pitch_rad = p.min_pitch_rad;
    x.rate_rad_s = std::max(x.rate_rad_s, 0.0);
  } else if (x.pitch_rad >= p.max_pitch_rad) {
    x.pitch_rad = p.max_pitch_rad;
    x.rate_rad_s = std::min(x.rate_rad_s, 0.0);
  }
  return x;
}

}  // namespace windpitch::plant
