#include "windpitch/control/actuator_model.hpp"

#include <algorithm>


namespace windpitch::control {

void advance_actuator(const MnaccPlantConstants& c, double u, double low, double high, double pitch_correction,
                      double rate_correction, double dt, ActuatorState& x) {
  const double wn = c.actuator_natural_frequency_rad_s, z = c.actuator_damping_ratio;
  const double h = dt / 10;
  double b = x.pitch_rad, v = x.rate_rad_s;
  for (int i = 0; i < 10; ++i) {
    v += h * (wn * wn * (u - b) - 2 * z * wn * v + rate_correction);
    if (c.max_pitch_rate_rad_s > 0) v = std::clamp(v, -c.max_pitch_rate_rad_s, c.max_pitch_rate_rad_s);
    b += h * (v + pitch_correction);
    if (b <= low || b >= high) {
      b = std::clamp(b, low, high);
      v = 0;
    }
  }
  x = {b, v};
}

}  // namespace windpitch::control
