#pragma once
// MNACC, the paper's modified nonlinear adaptive constrained control (Sections
// 3 to 6), as a pipeline in the order of the equations:
//
//   1. e1 = omega_r,s - omega_r,d; the rotor acceleration by GP regression  (eq. 11)
//      (or both from the rotor-speed observer, for noisy speed sensors)
//   2. the constraint on e1 and alpha_1, with alpha_bar_1                  (eqs. 40, 41)
//   3. e2 = d omega_r/dt - alpha_1, its constraint                          (eqs. 11, 40)
//   4. alpha_1' (exact, by dual numbers), the core function phi_F            (eq. 10)
//   5. alpha_2                                                              (eq. 42)
//   6. the adaptive laws for zeta_1 and theta_F                             (eqs. 34, 21)
//   7. N(zeta_1) and the reference                                          (eqs. 33, 18)
//
// Four readings of the output, selectable (docs/mnacc.md says why; the
// default is model_incremental):
//   as_printed:  beta_ref = N(zeta_1) alpha_2                              (eq. 18)
//   incremental: beta_ref = beta_s + N(zeta_1) alpha_2, which takes eq. 8's
//                -G beta out of F (docs/mnacc.md, pitfall 5)
//   integrating: d beta_ref / dt = (w_n / 2 zeta) N(zeta_1) alpha_2: the same
//                at low frequency (the actuator's first-order approximation
//                moves the blade at (w_n / 2 zeta)(beta_ref - beta)), but the
//                reference no longer follows a biased blade, and a constant
//                bias or effectiveness loss is integrated away
//   model_incremental: beta_ref = beta_hat + N(zeta_1) alpha_2, with beta_hat
//                the pitch a healthy actuator would have after the references
//                sent so far (the nominal eq. 4 with its rate limit, held to
//                the reference's range):
//                the incremental reading without the measured pitch, so a
//                biased blade is not followed; with the actuator observer,
//                minus its estimate of the actuator's input offset, which
//                catches a bias in the pitch sensors before the rotor shows it
// and a guard, on by default (docs/mnacc.md): the normalised errors chi_i are
// held below 1 (sec^2 means nothing past the bound; docs/mnacc.md, pitfall 4),
// |alpha_1| below the rotor acceleration limit, theta_F frozen and zeta_1
// slowed past a bound. mnacc_as_printed (config/controller/mnacc_as_printed.yaml)
// is the law as printed: output as_printed, no guard.

#include <array>
#include <cstddef>

#include "windpitch/control/applied_reference.hpp"
#include "windpitch/control/constraints.hpp"
#include "windpitch/control/gp_derivative.hpp"
#include "windpitch/control/mnacc_plant.hpp"
#include "windpitch/control/offset_return_detector.hpp"
#include "windpitch/control/pitch_law.hpp"
#include "windpitch/units.hpp"

namespace windpitch::control {

enum class MnaccOutput { incremental, as_printed, integrating, model_incremental };

// MNACC's optional features, each named by its mode as ROSCO names its
// *_Mode flags; each mode's parameters are read whatever the mode and
// checked against it (law_config.cpp).
enum class ActuatorObserverMode { off, input_offset };
enum class RotorObserverMode { off, speed, speed_and_torque_rate };

struct MnaccParameters {
  double kappa1 = 0.1, kappa2 = 4.0;       // design gains (Section 8.1)
  double sigma_f1 = 10, sigma_f2 = 10;     // adaptation of theta_F (eq. 21)
  ConstraintParameters e1{0.02, 0.02, 0.02, 0.001};  // phi_1, b_1 up/low [rad/s], epsilon_1
  ConstraintParameters e2{0.02, 0.05, 0.05, 0.001};  // phi_2, b_2 up/low [rad/s^2], epsilon_2
  double rotor_speed_reference_rad_s = 162.0 / 95.0;  // omega_r,d = omega_r,N
  double zeta1_initial = 0.5;              // not given by the paper (docs/mnacc.md, pitfall 1)
  // Samples during which the law only holds the pitch while the acceleration
  // estimate fills its window; the constraints start after it, from the
  // errors then (Algorithm 1, step 1.2, with a measured e2(0)).
  int warm_up_samples = 30;
  double theta_initial = 0.0;              // not given by the paper
  // Leak of zeta_1 towards zeta1_initial [1/s]; 0 is eq. 34 as printed.
  double zeta1_leak_per_s = 0.0;
  // zeta_1 adapts only while |e2| is above this [rad/s^2] (0: always, eq. 34).
  // e2 sec^2 alpha_2 is positive for any e2, so the sensors' noise alone
  // walks zeta_1 up until N(zeta_1) turns negative (docs/mnacc.md).
  double zeta1_dead_zone_rad_s2 = 0.0;
  // With the guard, |d zeta_1 / dt| is held below this [1/s].
  double zeta1_rate_limit_per_s = 0.1;
  MnaccOutput output = MnaccOutput::model_incremental;
  double integrating_rate_per_s = 0;       // integrating reading's gain; 0: w_n / (2 zeta) of the actuator
  bool guard = true;                       // the guard of docs/mnacc.md (chi, alpha_1 and zeta_1 limits)
  double chi_max = 0.99;
  // With the guard, |alpha_1| is held below this [rad/s^2]: the rotor must
  // not be asked to accelerate faster than Section 7's limit delta_domega_r,
  // which the barrier term alone cannot promise near the bound (docs/mnacc.md).
  double alpha1_limit_rad_s2 = 0.07;
  // delta_omega_r [rad/s]: not used by the law itself; Algorithm 1 (tune) and
  // the monitor check the rotor against it.
  double rotor_speed_limit_rad_s = 1.736;
  // model_incremental: an observer that corrects the actuator model with the
  // measured pitch and estimates the actuator's input offset (eq. 5's bias,
  // and an effectiveness loss as the offset it makes), which the reference
  // then cancels; its triple pole [rad/s]. Off: the model runs open loop on
  // the references.
  ActuatorObserverMode actuator_observer = ActuatorObserverMode::off;
  double actuator_observer_pole_rad_s = 0;
  // |input offset| at most this [rad], and frozen while the reference is at
  // its range's limit: an actuator whose gain has reversed (eq. 49 under
  // Table 3) would otherwise drive the estimate, and the reference, away
  // without end. Not frozen under the rate bound, where the model still
  // follows what the actuator is given (docs/mnacc.md).
  double actuator_offset_limit_rad = deg_to_rad(40);
  // With the actuator observer: the test that the offset has gone back to 0
  // (a fault that ends), which then takes the observer there at once
  // (offset_return_detector.hpp; its mode is `offset_return.enabled`).
  OffsetReturnSettings offset_return;
  double min_reference_rad = deg_to_rad(-45);
  double max_reference_rad = deg_to_rad(90);
  // The published reference moves at most this fast [rad/s] (<= 0: no bound).
  // It is part of the law, not a clamp after it: the actuator model is driven
  // by the reference as published, and the adaptive laws are held while the
  // bound acts, as at the range's limits (docs/mnacc.md).
  double reference_rate_limit_rad_s = 0;
  GpSettings rotor_speed_gp{30, 0.2, 0.01, 0.002, 1};
  // e1 from the same regression's posterior mean of omega_r at the newest
  // sample instead of the raw measurement: near e1's bound the barrier term
  // amplifies the measurement noise (sec^2), and one noisy sample throws
  // alpha_1 to its limit and the reference across its range.
  bool regressed_rotor_speed = false;
  // An observer of omega_r and an unknown torque d on the drive train as one
  // mass (speed), and of d's rate too (speed_and_torque_rate, so that a ramp
  // of the wind's torque is followed without lag); its double (triple) pole
  // [rad/s]:
  // J omega_r' = d + K beta_hat - (N_g / eta) T_g,s,
  // with beta_hat the actuator observer's estimate of the blade's pitch (the
  // actuator model's, without the observer) and K a nominal dT_a/dbeta:
  // omega_r and its acceleration then come from it, not from the regression,
  // and the pitch's effect on the acceleration shows at once instead of after
  // the regression's lag.
  RotorObserverMode rotor_observer = RotorObserverMode::off;
  double rotor_observer_pole_rad_s = 0;
  double nominal_torque_pitch_slope_nm_per_rad = 0;  // K [N m/rad], negative in full load
  GpSettings pitch_gp{20, 0.2, 0.02, 0.0035, 2};
  MnaccPlantConstants plant;
};

class Mnacc final : public PitchLaw {
 public:
  Mnacc(const MnaccParameters& p, double sample_time_s);

  void reset(const ControllerInput& first) override;
  ControllerOutput step(const ControllerInput& input, double dt_s) override;
  const char* name() const override { return "mnacc"; }
  bool state_finite() const override;
  std::optional<double> virtual_control_rad_s2(double e1_rad_s, double time_s) const override;

  // alpha_1 of eq. 41 at error e1 and time t (from the start of the run).
  template <class T>
  T alpha1(T e1, T t) const;
  // phi_F of eq. 10.
  double core_function(const ControllerInput& in, double pitch_rad, double pitch_acceleration_rad_s2) const;
  const TimeVaryingConstraint& e1_constraint() const { return e1_bound_; }
  const TimeVaryingConstraint& e2_constraint() const { return e2_bound_; }

 private:
  template <class T>
  T sec2_of_error(T e, T delta) const;
  void start_constraints(double time_s, double e1, double acceleration);
  ControllerOutput warm_up_step(double time_s, double pitch, double e1, double acceleration);
  // What the adaptive laws of one sample are driven by (eqs. 34, 21).
  struct AdaptationTerms {
    double e2, sec2_e2, alpha2, phi;
  };
  void adapt(const AdaptationTerms& a, bool outside, bool recovering, double dt);
  Dual applied_alpha1(double e1, double acceleration, double t) const;
  void advance_actuator_model(double reference, double measured_pitch, bool at_range_limit, double dt);
  void follow_applied_reference(double applied_rad);
  double unclamped_reference(double measured_pitch, double u, double dt) const;
  double bounded_reference(double unclamped, double dt) const;
  struct Estimates {
    double rotor_speed_rad_s, rotor_acceleration_rad_s2, pitch_rad, pitch_acceleration_rad_s2;
  };
  Estimates estimate(const ControllerInput& in, double measured_pitch_rad, double dt);
  void advance_rotor_observer(const ControllerInput& in, double dt);
  double observed_rotor_acceleration(const ControllerInput& in) const;
  double shaft_torque(const ControllerInput& in) const;

  MnaccParameters p_;
  GpDerivative rotor_speed_, rotor_acceleration_;
  GpDerivative pitch_acceleration_;
  double reference_ = 0;  // the reference last applied: the integrating reading's state, the rate bound's origin [rad]
  ActuatorState model_;  // model_incremental: the nominal actuator
  // The observer: the blade's pitch and rate as measured, and the actuator's
  // input offset [rad]; its gains on pitch [1/s], rate [1/s^2], offset [1/s].
  ActuatorState observed_;
  double input_offset_ = 0;
  double observer_gain_[3] = {0, 0, 0};
  OffsetReturnDetector offset_return_;
  // The reference the actuator model last ran on [rad]: the law's own, or the
  // one the plant reports it applied instead.
  double model_input_ = 0;
  // The model's and the observer's states before their last sample, and that
  // sample's inputs, to run it again on the reference the actuator followed.
  struct ModelSample {
    bool valid = false;
    ActuatorState model, observed;
    double input_offset = 0;
    double measured_pitch = 0, dt = 0;
    bool at_range_limit = false;
  } last_model_sample_;
  // The law's last references: an applied reference among them is the law's
  // own, applied late (a delayed or held command), which the model has run on
  // already.
  RecentReferences sent_;
  // The rotor-speed observer's states [rad/s, N m].
  double observed_rotor_speed_ = 0, unknown_torque_ = 0, unknown_torque_rate_ = 0;
  TimeVaryingConstraint e1_bound_, e2_bound_;
  double start_s_ = 0;
  double zeta1_ = 0, theta_ = 0;
  int warm_up_left_ = 0;
  bool running_ = false;  // the constraints started and the law stepped past its warm-up
};

}  // namespace windpitch::control
