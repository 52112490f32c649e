#pragma once
// The nominal pitch actuator as the law models it: eq. 4 (healthy), with the
// rate limit and a range, one sample at a time. MNACC's actuator model and
// observer and the offset-return detector all run on it.

#include "windpitch/control/mnacc_plant.hpp"

namespace windpitch::control {

struct ActuatorState {
  double pitch_rad = 0;
  double rate_rad_s = 0;
};

// One sample of dt [s] towards input u [rad], in ten semi-implicit Euler
// sub-steps, held to [low, high] [rad]; the corrections [rad/s, rad/s^2] are
// added to the derivatives (the observer's innovation terms).
void advance_actuator(const MnaccPlantConstants& c, double u, double low, double high, double pitch_correction,
                      double rate_correction, double dt, ActuatorState& x);

}  // namespace windpitch::control
