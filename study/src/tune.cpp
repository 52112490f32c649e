#include "windpitch/study/tune.hpp"

#include <algorithm>
#include <cmath>

namespace windpitch::study {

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

}  // namespace windpitch::study
