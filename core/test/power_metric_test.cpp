// Eq. 48 and the one-pass statistics every summary of it is made with.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "windpitch/power_metric.hpp"
#include "windpitch/running_statistics.hpp"

namespace {

using windpitch::power_metric_percent;
using windpitch::RunningStatistics;

constexpr double kRatedW = 4.8e6;  // P_g,N of the benchmark

TEST(PowerMetric, IsThePercentDistanceFromRatedPowerOnEitherSide) {
  EXPECT_EQ(power_metric_percent(kRatedW, kRatedW), 0.0);
  EXPECT_DOUBLE_EQ(power_metric_percent(1.1 * kRatedW, kRatedW), 10.0);
  EXPECT_DOUBLE_EQ(power_metric_percent(0.9 * kRatedW, kRatedW), 10.0);
  // The same distance above and below gives the same bits: the study and the
  // monitor compare their PM extremes exactly.
  for (double d = 1.0; d < 1e6; d *= 3.7) {
    EXPECT_EQ(power_metric_percent(kRatedW + d, kRatedW), power_metric_percent(kRatedW - d, kRatedW)) << d;
  }
  EXPECT_TRUE(std::isnan(power_metric_percent(std::numeric_limits<double>::quiet_NaN(), kRatedW)));
}

TEST(RunningStatistics, IsZeroBeforeTheFirstSampleAndExactOnAFewValues) {
  RunningStatistics s;
  EXPECT_EQ(s.summary().count, 0u);
  EXPECT_EQ(s.summary().max, 0.0);
  s.add(2.0);
  EXPECT_EQ(s.summary().std_dev, 0.0);
  s.add(4.0);
  s.add(9.0);
  const windpitch::Summary r = s.summary();
  EXPECT_EQ(r.count, 3u);
  EXPECT_EQ(r.max, 9.0);
  EXPECT_EQ(r.min, 2.0);
  EXPECT_DOUBLE_EQ(r.mean, 5.0);
  EXPECT_DOUBLE_EQ(r.std_dev, std::sqrt(26.0 / 3.0));  // population: ((-3)^2 + (-1)^2 + 4^2) / 3
}

}  // namespace
