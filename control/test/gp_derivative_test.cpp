#include "windpitch/control/gp_derivative.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "windpitch/random.hpp"

namespace {

using namespace windpitch::control;
constexpr double kDt = 0.01;

TEST(GpDerivative, IsExactOnARampAndZeroOnAConstant) {
  GpDerivative d(GpSettings{}, kDt, 1);
  d.reset(1.7);
  EXPECT_NEAR(d.update(1.7), 0.0, 1e-12);
  for (int i = 1; i <= 40; ++i) d.update(1.7 + 0.05 * i * kDt);  // 0.05 rad/s^2
  EXPECT_NEAR(d.estimate(), 0.05, 1e-9);  // no 15 % under-estimate: the linear mean is exact
}

TEST(GpDerivative, SecondDerivativeIsExactOnAParabola) {
  GpSettings s{20, 0.2, 0.02, 0.0035, 2};
  GpDerivative d(s, kDt, 2);
  d.reset(0.0);
  for (int i = 0; i < 40; ++i) d.update(0.3 * (i * kDt) * (i * kDt));  // beta'' = 0.6
  EXPECT_NEAR(d.estimate(), 0.6, 1e-7);
}

// Order 0, the smoothed value MNACC takes e1 from: exact on a ramp (no lag),
// and with the shipped settings (60 samples, l = 0.4 s) the noise of
// Set 1 (0.002 rad/s) falls to under 45 % (0.4 measured).
TEST(GpDerivative, SmoothedValueIsExactOnARampAndQuieterThanTheSamples) {
  const GpSettings shipped{60, 0.4, 0.01, 0.002, 1};
  GpDerivative v(shipped, kDt, 0);
  v.reset(1.7);
  EXPECT_DOUBLE_EQ(v.estimate(), 1.7);
  for (int i = 1; i <= 80; ++i) v.update(1.7 + 0.05 * i * kDt);
  EXPECT_NEAR(v.estimate(), 1.7 + 0.05 * 80 * kDt, 1e-9);
  const auto& w = v.weights();
  EXPECT_NEAR(std::accumulate(w.begin(), w.end(), 0.0), 1.0, 1e-9);  // a constant is kept
  EXPECT_LT(v.noise_gain(), 0.45 * 0.002);
}

// The error bound on a sine, for the default settings (30 samples, l = 0.2 s):
// the error on the derivative of A sin(w t) stays below 0.042 w A w, that of a
// delay of about 0.04 s (measured: 4.0 % at 1 rad/s, 19.8 % at 5 rad/s).
double worst_relative_error(double w) {
  GpDerivative d(GpSettings{}, kDt, 1);
  const double a = 0.01;
  d.reset(0.0);
  double worst = 0;
  for (int i = 1; i < 2000; ++i) {
    const double t = i * kDt;
    d.update(a * std::sin(w * t));
    if (t > 1.0) worst = std::max(worst, std::abs(d.estimate() - a * w * std::cos(w * t)) / (a * w));
  }
  return worst;
}

TEST(GpDerivative, FollowsSlowSinesAndSaysHowMuchItLagsFastOnes) {
  EXPECT_LT(worst_relative_error(1.0), 0.042 * 1.0);
  EXPECT_LT(worst_relative_error(5.0), 0.042 * 5.0);
}

TEST(GpDerivative, NoiseGainMatchesTheWeightsAndTheMeasuredSpread) {
  GpDerivative d(GpSettings{}, kDt, 1);
  windpitch::GaussianSource noise(3);
  d.reset(0.0);
  double sum2 = 0;
  const int n = 50000;
  for (int i = 0; i < n; ++i) {
    const double e = d.update(0.002 * noise.next());
    if (i >= 30) sum2 += e * e;
  }
  EXPECT_NEAR(std::sqrt(sum2 / (n - 30)), d.noise_gain(), 0.05 * d.noise_gain());
  const auto& w = d.weights();
  EXPECT_NEAR(std::accumulate(w.begin(), w.end(), 0.0), 0.0, 1e-9);  // a constant has no slope
}

TEST(GpDerivative, RefusesSettingsThatMakeNoSense) {
  EXPECT_THROW(GpDerivative(GpSettings{2, 0.2, 0.01, 0.002, 1}, kDt, 1), std::invalid_argument);
  EXPECT_THROW(GpDerivative(GpSettings{30, -1, 0.01, 0.002, 1}, kDt, 1), std::invalid_argument);
  EXPECT_THROW(GpDerivative(GpSettings{30, 0.2, 0.01, 0.002, 1}, kDt, 3), std::invalid_argument);
  EXPECT_THROW(GpDerivative(GpSettings{30, 0.2, 0.01, 0.002, 1}, kDt, -1), std::invalid_argument);
}

}  // namespace
