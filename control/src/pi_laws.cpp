#include "windpitch/control/pi_laws.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "windpitch/units.hpp"

namespace windpitch::control {

void BenchmarkPi::reset(const ControllerInput& first) {
  // Bumpless start: the integrator holds the present pitch.
  integral_deg_ = std::clamp(collective_pitch(first.pitch_rad) / kRadPerDeg, p_.min_pitch_deg, p_.max_pitch_deg);
  sent_.clear();
}

ControllerOutput BenchmarkPi::step(const ControllerInput& in, double dt) {
  if (const auto applied = foreign_applied_reference(in, sent_)) {
    integral_deg_ = std::clamp(*applied / kRadPerDeg - p_.kp_deg_per_rad_s * last_error_rad_s_, p_.min_pitch_deg,
                               p_.max_pitch_deg);
  }
  const double e = in.generator_speed_rad_s - p_.nominal_generator_speed_rad_s;
  integral_deg_ = std::clamp(integral_deg_ + p_.ki_deg_per_rad * e * dt, p_.min_pitch_deg, p_.max_pitch_deg);
  const double unclamped = p_.kp_deg_per_rad_s * e + integral_deg_;
  const double deg = std::clamp(unclamped, p_.min_pitch_deg, p_.max_pitch_deg);
  last_error_rad_s_ = e;
  sent_.remember(deg * kRadPerDeg);
  ControllerOutput out;
  out.pitch_reference_rad = {deg * kRadPerDeg, deg * kRadPerDeg, deg * kRadPerDeg};
  out.signals.e1_rad_s = in.rotor_speed_rad_s - p_.nominal_generator_speed_rad_s / p_.gear_ratio;
  out.signals.integrator_state = integral_deg_ * kRadPerDeg;
  out.signals.output_saturated = deg != unclamped;
  return out;
}

TurbineForSchedule turbine_for_schedule(const turbine::TurbineConstants& c) {
  const double wr = turbine::nominal_rotor_speed_rad_s(c.drivetrain, c.generator);
  const auto eq = turbine::steady_drivetrain(c.drivetrain, c.drivetrain.efficiency, wr,
                                             turbine::nominal_generator_torque_nm(c.generator));
  return {c.rotor.radius_m, c.rotor.air_density_kg_m3, c.drivetrain.gear_ratio, c.drivetrain.rotor_inertia_kg_m2,
          c.drivetrain.generator_inertia_kg_m2, wr, eq.aerodynamic_torque_nm};
}

std::optional<FullLoadPoint> full_load_point(const turbine::AeroTable& table, const TurbineForSchedule& t, double v) {
  auto torque = [&](double speed, double pitch) {
    return 3 * turbine::blade_torque_nm(table, t.air_density_kg_m3, t.rotor_radius_m, 3, speed, v, pitch);
  };
  // The pitch that gives the nominal torque (T_a falls with pitch here).
  const double wr = t.nominal_rotor_speed_rad_s;
  double lo = -2 * kRadPerDeg, hi = 45 * kRadPerDeg;
  if (torque(wr, lo) < t.nominal_aerodynamic_torque_nm) return std::nullopt;  // below rated
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (torque(wr, mid) > t.nominal_aerodynamic_torque_nm ? lo : hi) = mid;
  }
  const double beta = 0.5 * (lo + hi);
  FullLoadPoint p;
  p.pitch_rad = beta;
  p.torque_speed_slope_nm_s_per_rad = (torque(wr + 1e-3, beta) - torque(wr - 1e-3, beta)) / 2e-3;
  p.torque_pitch_slope_nm_per_rad =
      (torque(wr, beta + 0.1 * kRadPerDeg) - torque(wr, beta - 0.1 * kRadPerDeg)) / (0.2 * kRadPerDeg);
  return p;
}

std::vector<GainPoint> gain_schedule(const turbine::AeroTable& table, const TurbineForSchedule& t, double w,
                                     double zeta, double from, double to) {
  const double j = t.rotor_inertia_kg_m2 + t.gear_ratio * t.gear_ratio * t.generator_inertia_kg_m2;
  std::vector<GainPoint> out;
  for (double v = from; v <= to + 1e-9; v += 1.0) {
    const std::optional<FullLoadPoint> point = full_load_point(table, t, v);
    if (!point) continue;
    const double a = point->torque_speed_slope_nm_s_per_rad / j, b = point->torque_pitch_slope_nm_per_rad / j;
    // Per rad/s of rotor speed, then per rad/s of generator speed.
    const double kp = -(2 * zeta * w + a) / b, ki = -w * w / b;
    out.push_back({v, point->pitch_rad, kp / t.gear_ratio, ki / t.gear_ratio});
  }
  if (out.size() < 2) throw std::invalid_argument("gain schedule: fewer than two above-rated operating points");
  return out;
}

GainScheduledPi::GainScheduledPi(GainScheduledPiParameters p) : p_(std::move(p)) {
  if (p_.schedule.size() < 2) throw std::invalid_argument("the gain-scheduled PI needs two points or more");
  std::sort(p_.schedule.begin(), p_.schedule.end(),
            [](const GainPoint& x, const GainPoint& y) { return x.pitch_rad < y.pitch_rad; });
}

GainPoint GainScheduledPi::gains_at(double pitch) const {
  const auto& s = p_.schedule;
  if (pitch <= s.front().pitch_rad) return s.front();
  if (pitch >= s.back().pitch_rad) return s.back();
  const auto hi = std::upper_bound(s.begin(), s.end(), pitch,
                                   [](double x, const GainPoint& g) { return x < g.pitch_rad; });
  const GainPoint& b = *hi;
  const GainPoint& a = *(hi - 1);
  const double u = (pitch - a.pitch_rad) / (b.pitch_rad - a.pitch_rad);
  return {a.wind_m_s + u * (b.wind_m_s - a.wind_m_s), pitch, a.kp_rad_per_rad_s + u * (b.kp_rad_per_rad_s - a.kp_rad_per_rad_s),
          a.ki_rad_per_rad + u * (b.ki_rad_per_rad - a.ki_rad_per_rad)};
}

void GainScheduledPi::reset(const ControllerInput& first) {
  integral_rad_ = std::clamp(collective_pitch(first.pitch_rad), p_.min_pitch_rad, p_.max_pitch_rad);
  sent_.clear();
}

ControllerOutput GainScheduledPi::step(const ControllerInput& in, double dt) {
  if (const auto applied = foreign_applied_reference(in, sent_)) {
    integral_rad_ = std::clamp(*applied - last_kp_rad_per_rad_s_ * last_error_rad_s_, p_.min_pitch_rad, p_.max_pitch_rad);
  }
  const double e = in.generator_speed_rad_s - p_.nominal_generator_speed_rad_s;
  // Scheduled on the previous output (ROSCO schedules on the pitch it commands,
  // which is free of the pitch sensors' noise).
  const GainPoint g = gains_at(integral_rad_);
  integral_rad_ = std::clamp(integral_rad_ + g.ki_rad_per_rad * e * dt, p_.min_pitch_rad, p_.max_pitch_rad);
  const double unclamped = g.kp_rad_per_rad_s * e + integral_rad_;
  const double reference = std::clamp(unclamped, p_.min_pitch_rad, p_.max_pitch_rad);
  last_error_rad_s_ = e;
  last_kp_rad_per_rad_s_ = g.kp_rad_per_rad_s;
  sent_.remember(reference);
  ControllerOutput out;
  out.pitch_reference_rad = {reference, reference, reference};
  out.signals.e1_rad_s = in.rotor_speed_rad_s - p_.nominal_generator_speed_rad_s / p_.gear_ratio;
  out.signals.integrator_state = integral_rad_;
  out.signals.output_saturated = reference != unclamped;
  return out;
}

}  // namespace windpitch::control
