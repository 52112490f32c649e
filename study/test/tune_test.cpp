// Algorithm 1's OP in its well-posed version (control/tune.hpp).

#include "windpitch/study/tune.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "windpitch/units.hpp"

namespace {

using namespace windpitch::control;
using namespace windpitch::study;

MnaccParameters constant_constraint_law() {
  MnaccParameters p;
  p.e1.start_margin = 0;  // with e1(0) = 0: a = 0, delta_1(t) = b for all t, alpha_bar = 0
  return p;
}

// With a constant constraint b, alpha_1 = -e (kappa_1 + sec^2(pi e^2 / 2 b^2) / 2)
// peaks at |e| = chi b, so kappa_1* = limit / (chi b) - sec^2(pi chi^2 / 2) / 2.
TEST(Tune, OpMatchesItsClosedFormOnAConstantConstraint) {
  const MnaccParameters p = constant_constraint_law();
  const double chi = 0.6, b = p.e1.b_upper, limit = 0.07;
  const double c = std::cos(windpitch::kPi / 2 * chi * chi);
  const double expected = limit / (chi * b) - 0.5 / (c * c);
  const OpSolution s = solve_op(p, 0.0, chi, limit);
  ASSERT_TRUE(s.feasible);
  EXPECT_NEAR(s.kappa1, expected, 1e-3 * expected);
  EXPECT_LT(s.alpha1_supremum, limit);
}

TEST(Tune, KappaStarIsTheLargestGainThatKeepsAlpha1BelowTheLimit) {
  MnaccParameters p;
  p.e1.start_margin = 0.04;
  const double e1_initial = 0.0302, chi = 0.7, limit = 0.07;
  const OpSolution s = solve_op(p, e1_initial, chi, limit);
  ASSERT_TRUE(s.feasible);
  EXPECT_LT(alpha1_supremum(p, s.kappa1, e1_initial, chi), limit);
  EXPECT_GE(alpha1_supremum(p, s.kappa1 * 1.001, e1_initial, chi), limit);
  EXPECT_LT(alpha1_supremum(p, 0.5 * s.kappa1, e1_initial, chi), alpha1_supremum(p, s.kappa1, e1_initial, chi));
}

// As printed (chi -> 1) OP has no solution: the barrier term alone exceeds
// any finite limit near the constraint.
TEST(Tune, OpIsInfeasibleWhenTheSupremumReachesTheConstraint) {
  const MnaccParameters p = constant_constraint_law();
  const OpSolution s = solve_op(p, 0.0, 0.99, 0.07);
  EXPECT_FALSE(s.feasible);
  EXPECT_GT(s.alpha1_at_zero_gain, 0.07);
}

}  // namespace
