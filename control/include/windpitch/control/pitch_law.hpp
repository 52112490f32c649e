#pragma once
// What every pitch law takes and gives, in SI units (angles in rad). A law is
// a value object: reset() with the first measurement, then step() once per
// sample with the measured signals and the sample time. step() allocates
// nothing and never blocks. A law trusts its input: GuardedLaw
// (guarded_law.hpp) checks it first.

#include <array>
#include <cstdint>
#include <optional>

namespace windpitch::control {

struct ControllerInput {
  double time_s = 0;                 // simulation time of the measurement [s]
  double rotor_speed_rad_s = 0;      // omega_r,s
  double generator_speed_rad_s = 0;  // omega_g,s
  std::array<double, 3> pitch_rad{}; // beta_s per blade
  double generator_torque_nm = 0;    // T_g,s
  double electrical_power_w = 0;     // P_g,s
  // The reference the actuator followed over the last sample (the pitch
  // drives' echo), when the plant reports it: a standby's, or a late or
  // delayed command's, is not the law's own last output.
  bool has_applied_reference = false;
  std::array<double, 3> pitch_reference_applied_rad{};
  double hub_wind_speed_m_s = 0;     // the anemometer; no law here uses it (a DISCON controller may)
};

// The law's internal signals; fields a law does not have stay 0.
struct ControllerSignals {
  bool has_constraints = false;  // the law bounds e1 and e2 (MNACC): the bounds below are its
  double e1_rad_s = 0, e1_upper_rad_s = 0, e1_lower_rad_s = 0;
  double e2_rad_s2 = 0, e2_upper_rad_s2 = 0, e2_lower_rad_s2 = 0;
  double alpha1_rad_s2 = 0, alpha2_rad_s3 = 0;
  double nussbaum_argument = 0, nussbaum_gain = 0, theta_f_estimate = 0;
  double rotor_acceleration_estimate_rad_s2 = 0;
  double actuator_offset_estimate_rad = 0;  // MNACC's observer of the actuator's input offset
  double integrator_state = 0;
  bool output_saturated = false;
  bool constraint_breached = false;  // e1 or e2 reached its bound this step
};

struct ControllerOutput {
  std::array<double, 3> pitch_reference_rad{};
  ControllerSignals signals;
};

// The mean of the three blades' pitch [rad]: the laws are collective.
inline double collective_pitch(const std::array<double, 3>& pitch_rad) {
  return (pitch_rad[0] + pitch_rad[1] + pitch_rad[2]) / 3.0;
}

class PitchLaw {
 public:
  virtual ~PitchLaw() = default;
  virtual void reset(const ControllerInput& first) = 0;
  virtual ControllerOutput step(const ControllerInput& input, double dt_s) = 0;
  virtual const char* name() const = 0;
  // Every state variable is finite (GuardedLaw restarts a law that is not).
  virtual bool state_finite() const = 0;
  // A law with bounds on e1 and e2 (MNACC): its virtual control alpha_1
  // [rad/s^2] at rotor-speed error e1 [rad/s] and time [s], as its last
  // step applied it. A study evaluates it at the true e1 to measure the
  // theorem's e2 = omega_r' - alpha_1(e1, t) on the true state. The law's
  // own alpha_1 is taken at its estimated e1.
  virtual std::optional<double> virtual_control_rad_s2(double /*e1_rad_s*/, double /*time_s*/) const {
    return std::nullopt;
  }
};

}  // namespace windpitch::control
