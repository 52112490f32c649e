#pragma once
// The paper's Algorithm 1, offline (Section 7): kappa_1* from the
// optimisation problem OP (eq. 47), and the constraints' parameters from an
// initial condition.
//
// OP as printed is ill-posed: A_1 = sup |alpha_1| over |e_1| < delta_1 is
// unbounded, since the barrier term e_1 sec^2(pi e_1^2 / 2 delta_1^2) / 2 grows
// without bound as e_1 nears its constraint. The closest well-posed version
// takes the supremum over the errors the design promises to keep,
// |e_1| <= chi delta_1(t) for t >= 0, with chi < 1 a design choice: how deep
// into its constraint e_1 may go before the rotor acceleration limit binds
// (docs/results.md).

#include <string>
#include <vector>

#include "windpitch/control/mnacc.hpp"
#include "windpitch/plant/setup.hpp"

namespace windpitch::study {

// sup |alpha_1(e_1, t)| over t >= 0 and chi lower_1(t) <= e_1 <= chi upper_1(t)
// [rad/s^2], for the law `p` with kappa_1 = `kappa1`, started at error
// e1_initial [rad/s]. Evaluated on a grid (t: 400 points over ten decay times,
// e_1: 400 points), exact at the grid.
double alpha1_supremum(control::MnaccParameters p, double kappa1, double e1_initial_rad_s, double chi);

struct OpSolution {
  bool feasible = false;         // some kappa_1 > 0 keeps A_1 below the limit
  double kappa1 = 0;             // kappa_1*: the largest such (to 1e-4 relative)
  double alpha1_supremum = 0;    // A_1(kappa_1*) [rad/s^2]
  double alpha1_at_zero_gain = 0;  // A_1(0): the barrier terms alone [rad/s^2]
};

// OP: maximise kappa_1 > 0 subject to A_1(kappa_1) < acceleration_limit.
OpSolution solve_op(const control::MnaccParameters& p, double e1_initial_rad_s, double chi, double acceleration_limit_rad_s2);

// Algorithm 1 whole, for the law `p` on `scenario`'s turbine from its x(0).
struct Algorithm1Limits {
  double chi = 0.7;                           // OP's supremum over |e_1| <= chi delta_1(t)
  double rotor_speed_limit_rad_s = 0;         // delta_omega_r; <= 0: the law file's
  double rotor_acceleration_limit_rad_s2 = 0; // delta_domega_r; <= 0: the law file's
};
struct Algorithm1 {
  Algorithm1Limits limits;      // with the law file's where not given
  OpSolution op;                // step 1.1 at limits.chi
  std::vector<std::pair<double, OpSolution>> op_against_chi;  // how kappa_1* depends on chi
  // Step 1.2, from x(0): e_1(0) [rad/s], omega_r'(0) and e_2(0) [rad/s^2].
  double e1_initial = 0, acceleration_initial = 0, e2_initial = 0;
  double e1_a_upper = 0, e1_a_lower = 0, e2_a_upper = 0, e2_a_lower = 0;  // eq. 40's a of each constraint
  // The first time [s] from which omega_r,d + upper_1(t) stays below
  // delta_omega_r (0 if it always does; infinity if never).
  double inside_limit_from_s = 0;
  control::MnaccParameters tuned;  // `p` with kappa_1* (when op.feasible)
};
Algorithm1 run_algorithm1(const control::MnaccParameters& p, const plant::Scenario& scenario, Algorithm1Limits limits);

// The parameter file `windpitch tune` writes: it inherits `law_file` and sets
// kappa_1*, with the derivation in its comments; `command` is the command
// line that made it.
std::string tuned_law_file(const Algorithm1& a, const std::string& law_file, const std::string& scenario_name,
                           const std::string& command);

}  // namespace windpitch::study
