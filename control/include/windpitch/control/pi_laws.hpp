#pragma once
// The baselines MNACC must beat.
//
// BenchmarkPi: the benchmark's own full-load controller (benchmark.md): on the
// generator speed error e = omega_g,s - omega_g,N [rad/s],
//   beta_ref = sat[-2, 90](K_p e + K_i integral(e)) in degrees, K_p = 4, K_i = 1,
// with the integrator held in [-2, 90] deg (anti-windup).
//
// GainScheduledPi: a PI on generator speed whose gains are scheduled on the
// measured pitch, in the style of NREL's ROSCO: at above-rated operating points
// of this turbine's C_q table, the linearisation omega_r' = A d omega_r + B d beta
// (A = (dT_a/domega_r)/J, B = (dT_a/dbeta)/J, J the rotor-side inertia) gives
// the gains that place the closed-loop poles at s^2 + 2 zeta w s + w^2:
//   K_p = -(2 zeta w + A) / B,   K_i = -w^2 / B   (per rad/s of rotor speed).
// Saturation and integrator clamping as the benchmark's.
//
// Bumpless transfer (both): when the pitch drives' echo is not one of the
// law's own references (a hot standby; the plant feathering), the integrator
// is set back to what it would hold had the law sent the applied reference,
// integral = beta_applied - K_p e, with the error and the gain of that
// sample (back-calculation). Two PIs of the same parameters then agree
// exactly from the next sample on (docs/reliability.md).

#include <cmath>
#include <optional>
#include <vector>

#include "windpitch/control/applied_reference.hpp"
#include "windpitch/control/pitch_law.hpp"
#include "windpitch/turbine/aero_table.hpp"
#include "windpitch/turbine/parameters.hpp"
#include "windpitch/units.hpp"

namespace windpitch::control {

struct BenchmarkPiParameters {
  double kp_deg_per_rad_s = 4.0;
  double ki_deg_per_rad = 1.0;
  double nominal_generator_speed_rad_s = 162.0;
  double gear_ratio = 95.0;  // for e1 of the signals
  double min_pitch_deg = -2.0, max_pitch_deg = 90.0;
};

class BenchmarkPi final : public PitchLaw {
 public:
  explicit BenchmarkPi(const BenchmarkPiParameters& p) : p_(p) {}
  void reset(const ControllerInput& first) override;
  ControllerOutput step(const ControllerInput& input, double dt_s) override;
  const char* name() const override { return "pi"; }
  bool state_finite() const override { return std::isfinite(integral_deg_); }

 private:
  BenchmarkPiParameters p_;
  double integral_deg_ = 0;
  double last_error_rad_s_ = 0;  // of the sample the last output answered
  RecentReferences sent_;
};

struct GainPoint {
  double wind_m_s;
  double pitch_rad;       // operating pitch at nominal speed and torque
  double kp_rad_per_rad_s;  // per rad/s of generator speed
  double ki_rad_per_rad;
};

struct TurbineForSchedule {
  double rotor_radius_m, air_density_kg_m3, gear_ratio, rotor_inertia_kg_m2, generator_inertia_kg_m2;
  double nominal_rotor_speed_rad_s;
  double nominal_aerodynamic_torque_nm;  // what holds nominal speed with T_g,N
};

// What the laws are told of a turbine for its linearisation.
TurbineForSchedule turbine_for_schedule(const turbine::TurbineConstants& turbine);

// The full-load operating point at steady wind [m/s]: the pitch that holds
// nominal rotor speed at nominal generator torque, and the aerodynamic
// torque's slopes there, from the C_q table. None below rated wind.
struct FullLoadPoint {
  double pitch_rad = 0;
  double torque_speed_slope_nm_s_per_rad = 0;  // dT_a/domega_r
  double torque_pitch_slope_nm_per_rad = 0;    // dT_a/dbeta, negative
};
std::optional<FullLoadPoint> full_load_point(const turbine::AeroTable& table, const TurbineForSchedule& turbine,
                                             double wind_m_s);

// The schedule at wind speeds from `from` to `to` m/s (steps of 1 m/s).
std::vector<GainPoint> gain_schedule(const turbine::AeroTable& table, const TurbineForSchedule& turbine,
                                     double natural_frequency_rad_s, double damping_ratio, double from_m_s = 13,
                                     double to_m_s = 25);

struct GainScheduledPiParameters {
  std::vector<GainPoint> schedule;  // ordered by pitch
  double nominal_generator_speed_rad_s = 162.0;
  double gear_ratio = 95.0;  // for e1 of the signals
  double min_pitch_rad = deg_to_rad(-2), max_pitch_rad = deg_to_rad(90);
};

class GainScheduledPi final : public PitchLaw {
 public:
  explicit GainScheduledPi(GainScheduledPiParameters p);
  void reset(const ControllerInput& first) override;
  ControllerOutput step(const ControllerInput& input, double dt_s) override;
  const char* name() const override { return "gspi"; }
  bool state_finite() const override { return std::isfinite(integral_rad_); }
  // The gains at a pitch (interpolated, held beyond the schedule's ends).
  GainPoint gains_at(double pitch_rad) const;

 private:
  GainScheduledPiParameters p_;
  double integral_rad_ = 0;
  double last_error_rad_s_ = 0, last_kp_rad_per_rad_s_ = 0;  // of the sample the last output answered
  RecentReferences sent_;
};

}  // namespace windpitch::control
