// The PM statistics against a direct computation.

#include "windpitch/monitor/statistics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

namespace {

using namespace windpitch;
using namespace windpitch::monitor;

Summary direct(const std::vector<double>& x) {
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  double m2 = 0;
  for (double v : x) m2 += (v - mean) * (v - mean);
  return {x.size(), *std::max_element(x.begin(), x.end()), *std::min_element(x.begin(), x.end()), mean,
          std::sqrt(m2 / static_cast<double>(x.size()))};
}

void expect_equal(const Summary& a, const Summary& b) {
  EXPECT_EQ(a.count, b.count);
  EXPECT_DOUBLE_EQ(a.max, b.max);
  EXPECT_DOUBLE_EQ(a.min, b.min);
  EXPECT_NEAR(a.mean, b.mean, 1e-12);
  EXPECT_NEAR(a.std_dev, b.std_dev, 1e-12);
}

TEST(Statistics, WholeRunAndSlidingWindowMatchADirectComputation) {
  std::mt19937 g(3);
  std::gamma_distribution<double> pm(2.0, 0.1);  // positive and skewed, like PM
  RunningStatistics run;
  WindowStatistics window(100);
  std::vector<double> all;
  for (int i = 0; i < 5000; ++i) {
    const double x = pm(g);
    run.add(x);
    window.add(x);
    all.push_back(x);
    if (i == 42) expect_equal(window.summary(), direct(all));  // not yet full
  }
  expect_equal(run.summary(), direct(all));
  expect_equal(window.summary(), direct(std::vector<double>(all.end() - 100, all.end())));
}

TEST(Statistics, PercentilesOfTheWindowAreThoseOfItsSortedSamples) {
  WindowStatistics w(5);
  EXPECT_EQ(w.percentile(0.5), 0.0);
  for (double x : {9.0, 1.0, 7.0, 3.0, 5.0, 2.0}) w.add(x);  // the window: 1 7 3 5 2
  EXPECT_EQ(w.percentile(0.5), 3.0);
  EXPECT_EQ(w.percentile(0.0), 1.0);
  EXPECT_EQ(w.percentile(1.0), 7.0);
}

TEST(Statistics, EmptyIsZeroAndAWindowNeedsASample) {
  EXPECT_EQ(RunningStatistics().summary().count, 0u);
  EXPECT_THROW(WindowStatistics(0), std::invalid_argument);
}

}  // namespace
