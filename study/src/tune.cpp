#include "windpitch/study/tune.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "windpitch/plant/plant_runtime.hpp"

namespace windpitch::study {
namespace {

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

double constraint_inside_limit_from(const control::TimeVaryingConstraint& c, double reference, double limit) {
  const double a = c.a_upper(), b = c.parameters().b_upper, phi = c.parameters().phi;
  if (reference + a + b <= limit) return 0;
  if (reference + b >= limit || a <= 0 || phi <= 0) return INFINITY;
  return std::log(a / (limit - reference - b)) / phi;
}

}  // namespace

double alpha1_supremum(control::MnaccParameters p, double kappa1, double e1_initial, double chi) {
  p.kappa1 = kappa1;
  p.warm_up_samples = 0;  // the constraints start at reset, from e1_initial
  control::Mnacc law(p, 0.01);
  control::ControllerInput first;
  first.rotor_speed_rad_s = p.rotor_speed_reference_rad_s + e1_initial;
  law.reset(first);
  const control::TimeVaryingConstraint& c = law.e1_constraint();
  const double horizon = 10 / std::max(p.e1.phi, 1e-6);
  constexpr int kTimes = 400, kErrors = 400;
  double sup = 0;
  for (int i = 0; i < kTimes; ++i) {
    // Dense where the constraint changes fastest, at the start.
    const double t = horizon * std::pow(static_cast<double>(i) / (kTimes - 1), 2);
    const double low = chi * c.lower(t), high = chi * c.upper(t);
    for (int j = 0; j <= kErrors; ++j) {
      const double e1 = low + (high - low) * j / kErrors;
      sup = std::max(sup, std::abs(law.alpha1(e1, t)));
    }
  }
  return sup;
}

OpSolution solve_op(const control::MnaccParameters& p, double e1_initial, double chi, double limit) {
  OpSolution s;
  s.alpha1_at_zero_gain = alpha1_supremum(p, 0.0, e1_initial, chi);
  if (!(s.alpha1_at_zero_gain < limit)) return s;
  // A_1 grows with kappa_1 (the linear term has the barrier term's sign): find
  // a kappa_1 that breaks the limit, then bisect.
  double ok = 0, broken = 1;
  while (alpha1_supremum(p, broken, e1_initial, chi) < limit) {
    ok = broken;
    broken *= 2;
    if (broken > 1e6) break;  // the limit is never reached: report the last kappa_1 tried
  }
  while (broken - ok > 1e-4 * broken) {
    const double mid = 0.5 * (ok + broken);
    (alpha1_supremum(p, mid, e1_initial, chi) < limit ? ok : broken) = mid;
  }
  s.feasible = ok > 0;
  s.kappa1 = ok;
  s.alpha1_supremum = alpha1_supremum(p, ok, e1_initial, chi);
  return s;
}

Algorithm1 run_algorithm1(const control::MnaccParameters& p, const plant::Scenario& scenario, Algorithm1Limits limits) {
  Algorithm1 a;
  if (limits.rotor_speed_limit_rad_s <= 0) limits.rotor_speed_limit_rad_s = p.rotor_speed_limit_rad_s;
  if (limits.rotor_acceleration_limit_rad_s2 <= 0) limits.rotor_acceleration_limit_rad_s2 = p.alpha1_limit_rad_s2;
  a.limits = limits;
  // Step 1.2 needs e1(0) and e2(0) = omega_r'(0) - alpha_1(e1(0), 0): the
  // plant's state at the scenario's x(0) and wind.
  const plant::PlantRuntime plant(scenario, plant::make_wind(scenario, scenario.turbine.turbine.sample_time_s),
                                  scenario.noise_seed);
  a.e1_initial = plant.truth().drivetrain.rotor_speed_rad_s - p.rotor_speed_reference_rad_s;
  a.acceleration_initial = plant.truth().rotor_acceleration_rad_s2;

  // Step 1.1: OP, and how kappa_1* depends on chi.
  a.op = solve_op(p, a.e1_initial, limits.chi, limits.rotor_acceleration_limit_rad_s2);
  for (double chi : {0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95}) {
    a.op_against_chi.emplace_back(chi, solve_op(p, a.e1_initial, chi, limits.rotor_acceleration_limit_rad_s2));
  }
  a.tuned = p;
  if (!a.op.feasible) return a;
  a.tuned.kappa1 = a.op.kappa1;
  a.tuned.warm_up_samples = 0;
  control::Mnacc law(a.tuned, scenario.turbine.turbine.sample_time_s);
  control::ControllerInput first;
  first.rotor_speed_rad_s = p.rotor_speed_reference_rad_s + a.e1_initial;
  law.reset(first);
  a.e2_initial = a.acceleration_initial - law.alpha1(a.e1_initial, 0.0);
  const control::TimeVaryingConstraint e2_bound(p.e2, a.e2_initial);
  a.e1_a_upper = law.e1_constraint().a_upper();
  a.e1_a_lower = law.e1_constraint().a_lower();
  a.e2_a_upper = e2_bound.a_upper();
  a.e2_a_lower = e2_bound.a_lower();
  a.inside_limit_from_s =
      constraint_inside_limit_from(law.e1_constraint(), p.rotor_speed_reference_rad_s, limits.rotor_speed_limit_rad_s);
  return a;
}

std::string tuned_law_file(const Algorithm1& a, const std::string& law_file, const std::string& scenario_name,
                           const std::string& command) {
  const control::MnaccParameters& p = a.tuned;
  std::ostringstream f;
  f << "# Written by `" << command << "`: the paper's Algorithm 1 (docs/results.md).\n"
    << "# 1.1 OP (eq. 47) with |e_1| <= chi delta_1(t), chi = " << a.limits.chi << ", delta_domega_r = "
    << a.limits.rotor_acceleration_limit_rad_s2 << " rad/s^2:\n"
    << "#     A_1(0) = " << number(a.op.alpha1_at_zero_gain) << " rad/s^2, kappa_1* = " << number(a.op.kappa1)
    << ", A_1(kappa_1*) = " << number(a.op.alpha1_supremum) << " rad/s^2\n"
    << "# 1.2 from x(0) of " << scenario_name << ": e_1(0) = " << number(a.e1_initial) << " rad/s, omega_r'(0) = "
    << number(a.acceleration_initial) << " rad/s^2, e_2(0) = " << number(a.e2_initial) << " rad/s^2\n"
    << "#     e_1 (eq. 40): a_up = " << number(a.e1_a_upper) << ", a_low = " << number(a.e1_a_lower)
    << ", b_up = " << number(p.e1.b_upper) << ", b_low = " << number(p.e1.b_lower) << ", phi = " << number(p.e1.phi)
    << " (start margin " << number(p.e1.start_margin) << ")\n"
    << "#     e_2 (eq. 40): a_up = " << number(a.e2_a_upper) << ", a_low = " << number(a.e2_a_lower)
    << ", b_up = " << number(p.e2.b_upper) << ", b_low = " << number(p.e2.b_lower) << ", phi = " << number(p.e2.phi)
    << " (start margin " << number(p.e2.start_margin) << ")\n"
    << "#     omega_r,d + upper_1(t) <= delta_omega_r = " << a.limits.rotor_speed_limit_rad_s << " rad/s from t = "
    << number(a.inside_limit_from_s) << " s\n"
    << "# The controller computes a_up and a_low itself from its first measurement.\n"
    << "inherits: " << law_file << "\n"
    << "kappa1: " << number(a.op.kappa1) << "\n";
  return f.str();
}

}  // namespace windpitch::study
