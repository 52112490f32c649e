#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "windpitch/control/constraints.hpp"
#include "windpitch/control/mnacc.hpp"
#include "windpitch/control/nussbaum.hpp"

namespace {

using namespace windpitch::control;

TEST(Nussbaum, ItsIntegralSwingsToPlusAndMinusInfinity) {
  // Definition 3: limsup of the integral is +inf and liminf is -inf.
  double high = 0, low = 0;
  for (int i = 0; i < 20000; ++i) {
    const double integral = nussbaum_integral(i * 0.01);
    high = std::max(high, integral);
    low = std::min(low, integral);
  }
  EXPECT_GT(high, 3e4);  // ~ s^2 near s = 200: unbounded above and below
  EXPECT_LT(low, -3e4);
  // The closed form is the integral of N.
  double sum = 0;
  for (int i = 0; i < 100000; ++i) sum += nussbaum_gain((i + 0.5) * 1e-4) * 1e-4;  // midpoint rule
  EXPECT_NEAR(sum, nussbaum_integral(10.0), 1e-5);
}

TEST(Constraints, StartWideEnoughForTheInitialErrorAndConvergeToB) {
  const ConstraintParameters p{0.02, 0.02, 0.03, 0.001};
  const TimeVaryingConstraint positive(p, 0.05);
  EXPECT_DOUBLE_EQ(positive.upper(0.0), 0.07);
  EXPECT_DOUBLE_EQ(positive.lower(0.0), -0.03);
  EXPECT_NEAR(positive.upper(1e4), 0.02, 1e-12);
  const TimeVaryingConstraint negative(p, -0.05);
  EXPECT_DOUBLE_EQ(negative.lower(0.0), -0.08);
  EXPECT_DOUBLE_EQ(negative.upper(0.0), 0.02);
}

TEST(Constraints, DualNumbersGiveTheExactTimeDerivative) {
  const TimeVaryingConstraint c({0.02, 0.02, 0.02, 0.001}, 0.04);
  const Dual d = c.upper(Dual(3.0, 1.0));
  const double h = 1e-6;
  EXPECT_NEAR(d.d, (c.upper(3.0 + h) - c.upper(3.0 - h)) / (2 * h), 1e-9);
  EXPECT_NEAR(d.d, -0.04 * 0.02 * std::exp(-0.02 * 3.0), 1e-15);
}

TEST(Constraints, AlphaBarHasNoSingularityAtZeroError) {
  const TimeVaryingConstraint c({0.02, 0.02, 0.02, 0.001}, 0.04);
  for (double e : {0.0, 1e-300, -1e-300, 1e-12, -1e-12, 0.0009999, -0.0009999, 0.001, -0.001}) {
    const double a = c.alpha_bar(e, 1.0);
    EXPECT_TRUE(std::isfinite(a)) << e;
    EXPECT_LT(std::abs(a), 1e-4) << e;
  }
  // Remark 2 is the first term of the series: the two forms agree near epsilon.
  const double just_inside = c.alpha_bar(0.00099999, 1.0), just_outside = c.alpha_bar(0.00100001, 1.0);
  EXPECT_NEAR(just_inside, just_outside, 1e-7);
}

MnaccParameters parameters() {
  MnaccParameters p;
  p.warm_up_samples = 0;
  p.plant = mnacc_plant_constants(55e6, 390, 775.49, 7.11, 45.6, 95, 0.97);
  p.plant.torque_pitch_bound_nm_per_rad = 5e7;
  p.plant.max_generator_torque_nm = 3.3e4;
  return p;
}

TEST(Mnacc, PlantConstantsAreThePapersDefinitions) {
  const auto c = mnacc_plant_constants(55e6, 390, 775.49, 7.11, 45.6, 95, 0.97);
  const double a1 = -(775.49 + 7.11) / 55e6, a2 = 775.49 / (95 * 55e6);
  const double b1 = 0.97 * 775.49 / (95 * 390), b2 = (-0.97 * 775.49 / (95.0 * 95) - 45.6) / 390;
  EXPECT_DOUBLE_EQ(c.c1, a1 * a1 + a2 * b1);
  EXPECT_DOUBLE_EQ(c.c2, a1 * a2 + a2 * b2);
  EXPECT_DOUBLE_EQ(c.c3, a1 / 55e6);
  EXPECT_DOUBLE_EQ(c.c4, a2 * (-1 / 390.0));
  EXPECT_DOUBLE_EQ(c.a3, 1 / 55e6);
}

TEST(Mnacc, Alpha1DerivativeIsExact) {
  Mnacc law(parameters(), 0.01);
  law.reset({0.0, 1.73, 164.3, {0.05, 0.05, 0.05}, 30e3, 4.8e6});
  const double e = 0.01, edot = 0.03, t = 2.0, h = 1e-7;
  const Dual d = law.alpha1(Dual(e, edot), Dual(t, 1.0));
  const double fd = (law.alpha1(e + edot * h, t + h) - law.alpha1(e - edot * h, t - h)) / (2 * h);
  EXPECT_NEAR(d.d, fd, 1e-7);
}

// The virtual control a study evaluates at the true e1 (the theorem's e2):
// none before the law runs; then eq. 41's alpha_1 at the time since the
// start, and, with the guard, e1 held to chi_max of its bound and |alpha_1|
// to its limit, as the law's own step applies it.
TEST(Mnacc, VirtualControlIsAlpha1AsTheStepAppliesIt) {
  MnaccParameters p = parameters();
  Mnacc law(p, 0.01);
  law.reset({5.0, 162.0 / 95, 162.0, {0.2, 0.2, 0.2}, 30234, 4.8e6});
  EXPECT_FALSE(law.virtual_control_rad_s2(0.01, 5.0).has_value());
  law.step({5.0, 162.0 / 95, 162.0, {0.2, 0.2, 0.2}, 30234, 4.8e6}, 0.01);
  const double t = 7.0, e1 = 0.005;
  ASSERT_TRUE(law.virtual_control_rad_s2(e1, 5.0 + t).has_value());
  EXPECT_DOUBLE_EQ(*law.virtual_control_rad_s2(e1, 5.0 + t), law.alpha1(e1, t));
  const double upper = law.e1_constraint().upper(t);
  const double held = *law.virtual_control_rad_s2(2 * upper, 5.0 + t);
  EXPECT_DOUBLE_EQ(std::abs(held), std::min(std::abs(law.alpha1(p.chi_max * upper, t)), p.alpha1_limit_rad_s2));
  EXPECT_LT(held, 0.0);  // past the upper bound: decelerate
}

TEST(Mnacc, NoNanOrInfinityForAnyFiniteInput) {
  for (bool guard : {true, false}) {
    MnaccParameters p = parameters();
    p.guard = guard;
    Mnacc law(p, 0.01);
    law.reset({0.0, 162.0 / 95, 162.0, {0.2, 0.2, 0.2}, 30234, 4.8e6});
    const double speeds[] = {162.0 / 95, 162.0 / 95 + 1e-15, 1.7053 + 0.0199999, 1.0, 3.0, 1e6, -1e6, 0.0};
    for (int k = 0; k < 400; ++k) {
      const double w = speeds[k % 8];
      const auto out = law.step({k * 0.01, w, w * 95, {0.2, 0.2, 0.2}, 30234, 4.8e6}, 0.01);
      for (double r : out.pitch_reference_rad) {
        ASSERT_TRUE(std::isfinite(r)) << "guard " << guard << " step " << k;
        ASSERT_GE(r, p.min_reference_rad);
        ASSERT_LE(r, p.max_reference_rad);
      }
    }
  }
}

}  // namespace
