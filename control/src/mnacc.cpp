#include "windpitch/control/mnacc.hpp"

#include <algorithm>
#include <cmath>

#include "windpitch/control/actuator_model.hpp"
#include "windpitch/control/nussbaum.hpp"
#include "windpitch/units.hpp"

namespace windpitch::control {

MnaccPlantConstants mnacc_plant_constants(double jr, double jg, double bdt, double br, double bg, double n,
                                          double eta) {
  const double a1 = -(bdt + br) / jr, a2 = bdt / (n * jr), a3 = 1 / jr;
  const double b1 = eta * bdt / (n * jg), b2 = (-eta * bdt / (n * n) - bg) / jg, b3 = -1 / jg;
  MnaccPlantConstants c;
  c.c1 = a1 * a1 + a2 * b1;
  c.c2 = a1 * a2 + a2 * b2;
  c.c3 = a1 * a3;
  c.c4 = a2 * b3;
  c.a3 = a3;
  c.drivetrain_inertia_kg_m2 = jr + n * n * jg;
  c.gear_ratio = n;
  c.drivetrain_efficiency = eta;
  return c;
}

Mnacc::Mnacc(const MnaccParameters& p, double sample_time_s)
    : p_(p),
      rotor_speed_(p.rotor_speed_gp, sample_time_s, 0),
      rotor_acceleration_(p.rotor_speed_gp, sample_time_s, 1), pitch_acceleration_(p.pitch_gp, sample_time_s, 2),
      offset_return_(p.plant, p.offset_return) {
  // The observer of (beta, beta', input offset) with the measured pitch:
  // det(sI - A + LC) = s^3 + (2 z w + l1) s^2 + (w^2 + 2 z w l1 + l2) s +
  // w^2 l3, set to (s + p)^3.
  const double pole = p.actuator_observer_pole_rad_s;
  if (p.actuator_observer == ActuatorObserverMode::input_offset) {
    const double wn = p.plant.actuator_natural_frequency_rad_s, z = p.plant.actuator_damping_ratio;
    observer_gain_[0] = 3 * pole - 2 * z * wn;
    observer_gain_[1] = 3 * pole * pole - wn * wn - 2 * z * wn * observer_gain_[0];
    observer_gain_[2] = pole * pole * pole / (wn * wn);
  }
}

template <class T>
T Mnacc::sec2_of_error(T e, T delta) const {
  const T chi = e / delta;
  const T y = T(kPi / 2) * chi * chi;
  const T c = cos(y);
  return T(1.0) / (c * c);
}

template <class T>
T Mnacc::alpha1(T e1, T t) const {
  const T delta = e1_bound_.bound(value(e1), t);
  return T(-p_.kappa1) * e1 - T(0.5) * e1 * sec2_of_error(e1, delta) - e1_bound_.alpha_bar(e1, t);
}
template double Mnacc::alpha1<double>(double, double) const;
template Dual Mnacc::alpha1<Dual>(Dual, Dual) const;

double Mnacc::core_function(const ControllerInput& in, double pitch, double pitch_acceleration) const {
  const MnaccPlantConstants& c = p_.plant;
  const double wn = c.actuator_natural_frequency_rad_s, z = c.actuator_damping_ratio;
  const double f1 = c.a3 * wn * pitch / (2 * z) + c.a3 * pitch_acceleration / (2 * wn * z);
  return std::abs(c.c1 * in.rotor_speed_rad_s) + std::abs(c.c2 * in.generator_speed_rad_s) +
         std::abs(c.c3 * c.gear_ratio * c.max_generator_torque_nm / c.drivetrain_efficiency) +
         std::abs(c.c4 * in.generator_torque_nm) + c.torque_pitch_bound_nm_per_rad * std::abs(f1) + 1.0;
}

bool Mnacc::state_finite() const {
  const double states[] = {reference_,           model_.pitch_rad, model_.rate_rad_s,     observed_.pitch_rad,
                           observed_.rate_rad_s, input_offset_,  observed_rotor_speed_, unknown_torque_,
                           unknown_torque_rate_, start_s_,  zeta1_,                theta_,
                           model_input_};
  for (double v : states) {
    if (!std::isfinite(v)) return false;
  }
  return rotor_speed_.finite() && rotor_acceleration_.finite() && pitch_acceleration_.finite();
}

void Mnacc::reset(const ControllerInput& first) {
  rotor_speed_.reset(first.rotor_speed_rad_s);
  rotor_acceleration_.reset(first.rotor_speed_rad_s);
  pitch_acceleration_.reset(collective_pitch(first.pitch_rad));
  zeta1_ = p_.zeta1_initial;
  theta_ = p_.theta_initial;
  reference_ = collective_pitch(first.pitch_rad);  // bumpless: start from the blades' pitch
  model_ = {reference_, 0};
  observed_ = model_;
  offset_return_.clear();
  input_offset_ = 0;
  model_input_ = reference_;
  last_model_sample_.valid = false;
  sent_.clear();
  observed_rotor_speed_ = first.rotor_speed_rad_s;
  unknown_torque_ = shaft_torque(first) - p_.nominal_torque_pitch_slope_nm_per_rad * model_.pitch_rad;  // at rest
  unknown_torque_rate_ = 0;
  warm_up_left_ = p_.warm_up_samples;
  running_ = false;
  if (warm_up_left_ <= 0) start_constraints(first.time_s, first.rotor_speed_rad_s - p_.rotor_speed_reference_rad_s, 0.0);
}

// Algorithm 1, step 1.2: the constraints start wide enough for the errors at
// their start.
void Mnacc::start_constraints(double time_s, double e1, double acceleration) {
  start_s_ = time_s;
  e1_bound_ = TimeVaryingConstraint(p_.e1, e1);
  e2_bound_ = TimeVaryingConstraint(p_.e2, acceleration - alpha1(e1, 0.0));
}

// alpha_1 as the law applies it at error e1, acceleration e1' and time t from
// the start: with the guard, e1 held inside chi_max of its bounds, and
// |alpha_1| at most alpha1_limit (its derivative then 0).
Dual Mnacc::applied_alpha1(double e1, double acceleration, double t) const {
  if (p_.guard) e1 = std::clamp(e1, p_.chi_max * e1_bound_.lower(t), p_.chi_max * e1_bound_.upper(t));
  const Dual a1 = alpha1(Dual(e1, acceleration), Dual(t, 1.0));
  if (p_.guard && std::abs(a1.v) > p_.alpha1_limit_rad_s2) return Dual(std::copysign(p_.alpha1_limit_rad_s2, a1.v), 0.0);
  return a1;
}

std::optional<double> Mnacc::virtual_control_rad_s2(double e1_rad_s, double time_s) const {
  if (!running_) return std::nullopt;  // before the start, or holding the pitch
  return applied_alpha1(e1_rad_s, 0.0, time_s - start_s_).v;
}

// The nominal actuator (eq. 4, healthy), driven by the pitch the law asks of
// the blade. It is held to the reference's range, not the blade's: without
// the observer, compensating a bias needs a reference, hence a modelled
// pitch, below the blade's -2 deg. With it, the observer (the same model
// driven by the same input, corrected by the measured pitch's innovation,
// held over the sample) estimates the actuator's input offset, which the
// reference subtracts.
void Mnacc::advance_actuator_model(double reference, double measured_pitch, bool at_range_limit, double dt) {
  const MnaccPlantConstants& c = p_.plant;
  last_model_sample_ = {true, model_, observed_, input_offset_, measured_pitch, dt, at_range_limit};
  model_input_ = reference;
  const double asked = reference + input_offset_;
  const bool observed = p_.actuator_observer == ActuatorObserverMode::input_offset;
  advance_actuator(c, asked, observed ? c.min_pitch_rad : p_.min_reference_rad,
                   observed ? c.max_pitch_rad : p_.max_reference_rad, 0, 0, dt, model_);
  if (!observed) return;
  const ActuatorState predicted = observed_;
  const double innovation = measured_pitch - predicted.pitch_rad;
  advance_actuator(c, asked, c.min_pitch_rad, c.max_pitch_rad, observer_gain_[0] * innovation,
                   observer_gain_[1] * innovation, dt, observed_);
  if (const auto healthy = offset_return_.step(measured_pitch, predicted, input_offset_, reference, dt)) {
    observed_ = *healthy;  // the fault has ended: the blade as a healthy actuator moves it
    input_offset_ = 0;
    return;
  }
  if (at_range_limit) return;  // the offset is not observable at the blade's stop
  input_offset_ = std::clamp(input_offset_ + dt * observer_gain_[2] * innovation, -p_.actuator_offset_limit_rad,
                             p_.actuator_offset_limit_rad);
}

// The plant reports that the actuator followed a reference the law did not
// send (a standby's is not applied; the plant feathers): the law's states
// that integrate its output are driven by the one applied instead. The model
// and the observer run their last sample again on it: otherwise the offset
// estimate absorbs the difference, and a standby takes over with a jump of
// that size. One of its own, applied late, it leaves: the model runs ahead of
// the delay, which holds the constraints better (docs/mnacc.md, "Hot standby").
void Mnacc::follow_applied_reference(double applied) {
  reference_ = applied;  // the integrating reading's state and the rate bound start from it
  if (p_.output != MnaccOutput::model_incremental || !last_model_sample_.valid) return;
  const ModelSample s = last_model_sample_;
  model_ = s.model;
  observed_ = s.observed;
  offset_return_.undo();
  input_offset_ = s.input_offset;
  advance_actuator_model(applied, s.measured_pitch, s.at_range_limit, s.dt);
}

// The generator's torque on the rotor's side of the gearbox [N m].
double Mnacc::shaft_torque(const ControllerInput& in) const {
  return p_.plant.gear_ratio / p_.plant.drivetrain_efficiency * in.generator_torque_nm;
}

// The rotor-speed observer (rotor_observer): predict with the
// model, correct by the measured speed's innovation; its error obeys
// s^2 + l1 s + l2 / J = (s + p)^2, or, with d's rate r as a third state
// (d' = r, r' = 0), s^3 + l1 s^2 + l2 s / J + l3 / J = (s + p)^3.
void Mnacc::advance_rotor_observer(const ControllerInput& in, double dt) {
  const double pole = p_.rotor_observer_pole_rad_s, inertia = p_.plant.drivetrain_inertia_kg_m2;
  observed_rotor_speed_ += dt * observed_rotor_acceleration(in);
  const double innovation = in.rotor_speed_rad_s - observed_rotor_speed_;
  if (p_.rotor_observer == RotorObserverMode::speed_and_torque_rate) {
    unknown_torque_ += dt * unknown_torque_rate_;
    observed_rotor_speed_ += dt * 3 * pole * innovation;
    unknown_torque_ += dt * 3 * pole * pole * inertia * innovation;
    unknown_torque_rate_ += dt * pole * pole * pole * inertia * innovation;
    return;
  }
  observed_rotor_speed_ += dt * 2 * pole * innovation;
  unknown_torque_ += dt * pole * pole * inertia * innovation;
}

// The blade's pitch in it is the actuator observer's estimate, which follows
// the blade when it moves against the law's model (a bias that ends), not
// the model's, which waits for the offset estimate (docs/mnacc.md).
double Mnacc::observed_rotor_acceleration(const ControllerInput& in) const {
  const double pitch =
      p_.actuator_observer == ActuatorObserverMode::input_offset ? observed_.pitch_rad : model_.pitch_rad;
  return (unknown_torque_ + p_.nominal_torque_pitch_slope_nm_per_rad * pitch - shaft_torque(in)) /
         p_.plant.drivetrain_inertia_kg_m2;
}

// omega_r and its acceleration, and the pitch and its acceleration for f_1:
// regressions of the measured signals, or, with the rotor-speed observer,
// the observer's and the actuator model's, which carry no sensor noise.
Mnacc::Estimates Mnacc::estimate(const ControllerInput& in, double measured_pitch, double dt) {
  if (p_.rotor_observer != RotorObserverMode::off) {
    advance_rotor_observer(in, dt);
    const MnaccPlantConstants& c = p_.plant;
    const double wn = c.actuator_natural_frequency_rad_s, z = c.actuator_damping_ratio;
    const double model_acceleration =
        wn * wn * (model_input_ + input_offset_ - model_.pitch_rad) - 2 * z * wn * model_.rate_rad_s;
    return {observed_rotor_speed_, observed_rotor_acceleration(in), model_.pitch_rad, model_acceleration};
  }
  const double acceleration = rotor_acceleration_.update(in.rotor_speed_rad_s);
  const double regressed_speed = rotor_speed_.update(in.rotor_speed_rad_s);
  return {p_.regressed_rotor_speed ? regressed_speed : in.rotor_speed_rad_s, acceleration, measured_pitch,
          pitch_acceleration_.update(measured_pitch)};
}

// The reference for the law's output u = N(zeta_1) alpha_2, by the selected
// reading of eq. 18 (mnacc.hpp).
double Mnacc::unclamped_reference(double measured_pitch, double u, double dt) const {
  const MnaccPlantConstants& c = p_.plant;
  switch (p_.output) {
    case MnaccOutput::as_printed:
      return u;
    case MnaccOutput::incremental:
      return measured_pitch + u;
    case MnaccOutput::integrating: {
      const double rate = p_.integrating_rate_per_s > 0
                              ? p_.integrating_rate_per_s
                              : c.actuator_natural_frequency_rad_s / (2 * c.actuator_damping_ratio);
      return reference_ + dt * rate * u;
    }
    case MnaccOutput::model_incremental:
      return model_.pitch_rad + u - input_offset_;
  }
  return u;
}

// The reference within its range and, from the last one published, its rate
// bound. A reference outside the range (a start outside it) comes back at the
// rate bound rather than in one jump.
double Mnacc::bounded_reference(double unclamped, double dt) const {
  const double ranged = std::clamp(unclamped, p_.min_reference_rad, p_.max_reference_rad);
  if (p_.reference_rate_limit_rad_s <= 0) return ranged;
  const double step = p_.reference_rate_limit_rad_s * dt;
  return std::clamp(ranged, reference_ - step, reference_ + step);
}

// While the acceleration estimate fills its window: hold the pitch (the
// printed law's output holds 0), then start the constraints from the errors.
ControllerOutput Mnacc::warm_up_step(double time_s, double pitch, double e1, double acceleration) {
  ControllerOutput out;
  out.signals.rotor_acceleration_estimate_rad_s2 = acceleration;
  out.signals.e1_rad_s = e1;
  const double hold = p_.output == MnaccOutput::as_printed ? 0.0 : pitch;
  out.pitch_reference_rad = {hold, hold, hold};
  reference_ = hold;
  model_input_ = hold;
  sent_.remember(hold);
  if (--warm_up_left_ == 0) start_constraints(time_s, e1, acceleration);
  return out;
}

// zeta_1 and theta_F over one sample; `outside`: saturated or past a bound
// with the guard on; `recovering`: the rotor speed error shrinks.
void Mnacc::adapt(const AdaptationTerms& a, bool outside, bool recovering, double dt) {
  const double adapted = std::abs(a.e2) > p_.zeta1_dead_zone_rad_s2 ? a.e2 * a.sec2_e2 * a.alpha2 : 0.0;
  double zeta_rate = adapted - p_.zeta1_leak_per_s * (zeta1_ - p_.zeta1_initial);
  if (p_.guard) {
    zeta_rate = std::clamp(zeta_rate, -p_.zeta1_rate_limit_per_s, p_.zeta1_rate_limit_per_s);
    // Past a bound or saturated, search for the gain's sign only while the
    // rotor speed error grows: if it shrinks, the sign is right already.
    if (outside && recovering) zeta_rate = 0;
  }
  zeta1_ += dt * zeta_rate;
  const double decay = std::exp(-p_.sigma_f2 * dt);
  const double drive = !outside ? p_.sigma_f1 * a.phi * a.phi * a.e2 * a.e2 * a.sec2_e2 * a.sec2_e2 : 0.0;
  theta_ = theta_ * decay + drive / p_.sigma_f2 * (1 - decay);
}

ControllerOutput Mnacc::step(const ControllerInput& in, double dt) {
  ControllerOutput out;
  ControllerSignals& s = out.signals;
  const double pitch = collective_pitch(in.pitch_rad);
  if (const auto applied = foreign_applied_reference(in, sent_)) follow_applied_reference(*applied);

  // 1. Tracking error and the rotor acceleration (eq. 11).
  const Estimates x = estimate(in, pitch, dt);
  const double rotor_speed = x.rotor_speed_rad_s, acceleration = x.rotor_acceleration_rad_s2;
  const double e1 = rotor_speed - p_.rotor_speed_reference_rad_s;
  if (warm_up_left_ > 0) return warm_up_step(in.time_s, pitch, e1, acceleration);
  const double t = in.time_s - start_s_;
  const double e1_upper = e1_bound_.upper(t), e1_lower = e1_bound_.lower(t);
  s.constraint_breached = e1 >= e1_upper || e1 <= e1_lower;
  running_ = true;

  // 2. alpha_1 and, exactly, its time derivative along e1' = omega_r' (eq. 41).
  const Dual a1 = applied_alpha1(e1, acceleration, t);

  // 3. e2 and its constraint (eqs. 11, 40).
  double e2 = acceleration - a1.v;
  const double e2_upper = e2_bound_.upper(t), e2_lower = e2_bound_.lower(t);
  s.constraint_breached = s.constraint_breached || e2 >= e2_upper || e2 <= e2_lower;
  if (p_.guard) e2 = std::clamp(e2, p_.chi_max * e2_lower, p_.chi_max * e2_upper);
  const double sec2_e2 = sec2_of_error(e2, e2_bound_.bound(e2, t));

  // 4.-5. The core function (eq. 10) and alpha_2 (eq. 42).
  const double phi = core_function(in, x.pitch_rad, x.pitch_acceleration_rad_s2);
  const double alpha2 = theta_ * e2 * sec2_e2 * phi * phi + p_.kappa2 * e2 - a1.d + e2_bound_.alpha_bar(e2, t);

  // 7. The Nussbaum gain and the reference (eqs. 33, 18).
  const double unclamped = unclamped_reference(pitch, nussbaum_gain(zeta1_) * alpha2, dt);
  const double reference = bounded_reference(unclamped, dt);
  reference_ = reference;  // the integrator stops at the limits (anti-windup)
  model_input_ = reference;
  sent_.remember(reference);
  s.output_saturated = reference != unclamped;
  const bool at_range_limit = reference <= p_.min_reference_rad || reference >= p_.max_reference_rad;
  if (p_.output == MnaccOutput::model_incremental) advance_actuator_model(reference, pitch, at_range_limit, dt);
  out.pitch_reference_rad = {reference, reference, reference};

  // 6. The adaptive laws (eqs. 34, 21), integrated over the sample; theta_F's
  // leak exactly, so a large sigma_F2 dt cannot make it overshoot. With the
  // guard: zeta_1 moves at most zeta1_rate_limit per second, so that one
  // sample near a bound (sec^2 ~ 1e3) cannot throw the Nussbaum gain to the
  // wrong sign, yet the sign search of a wrong start goes on; theta_F does not
  // grow while the output is saturated or an error is past its bound, where
  // sec^2 means nothing (docs/mnacc.md, pitfall 4).
  const bool outside = p_.guard && (s.output_saturated || s.constraint_breached);
  adapt({e2, sec2_e2, alpha2, phi}, outside, (rotor_speed - p_.rotor_speed_reference_rad_s) * acceleration < 0, dt);

  s.e1_rad_s = rotor_speed - p_.rotor_speed_reference_rad_s;
  s.has_constraints = true;
  s.e1_upper_rad_s = e1_upper;
  s.e1_lower_rad_s = e1_lower;
  s.e2_rad_s2 = acceleration - a1.v;
  s.e2_upper_rad_s2 = e2_upper;
  s.e2_lower_rad_s2 = e2_lower;
  s.alpha1_rad_s2 = a1.v;
  s.alpha2_rad_s3 = alpha2;
  s.nussbaum_argument = zeta1_;
  s.nussbaum_gain = nussbaum_gain(zeta1_);
  s.theta_f_estimate = theta_;
  s.actuator_offset_estimate_rad = input_offset_;
  s.rotor_acceleration_estimate_rad_s2 = acceleration;
  return out;
}

}  // namespace windpitch::control
