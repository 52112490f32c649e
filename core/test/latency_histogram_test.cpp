#include "windpitch/latency_histogram.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace windpitch {
namespace {

// Half a bucket: 10^(1 / 100) - 1.
constexpr double kRelativeResolution = 0.0233;

double exact_percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const auto rank = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size()))));
  return v[rank - 1];
}

TEST(LatencyHistogram, IsEmptyBeforeTheFirstSample) {
  const LatencyHistogram h;
  EXPECT_EQ(h.percentile(0.5), 0.0);
  EXPECT_EQ(h.percentiles().count, 0u);
  EXPECT_EQ(h.percentiles().max_s, 0.0);
}

TEST(LatencyHistogram, PercentilesAgreeWithTheSortedSamplesToHalfABucket) {
  // A round trip of a few hundred microseconds with a tail to tens of ms.
  std::mt19937_64 rng(7);
  std::lognormal_distribution<double> body(std::log(300e-6), 0.4);
  std::exponential_distribution<double> tail(1 / 8e-3);
  std::vector<double> samples;
  LatencyHistogram h;
  for (int i = 0; i < 200000; ++i) {
    const double x = i % 97 == 0 ? 1e-3 + tail(rng) : body(rng);
    samples.push_back(x);
    h.add(x);
  }
  const LatencyPercentiles p = h.percentiles();
  EXPECT_EQ(p.count, samples.size());
  EXPECT_EQ(p.max_s, *std::max_element(samples.begin(), samples.end()));
  const double wanted[4] = {0.5, 0.9, 0.99, 0.999};
  const double got[4] = {p.p50_s, p.p90_s, p.p99_s, p.p999_s};
  for (int i = 0; i < 4; ++i) {
    const double exact = exact_percentile(samples, wanted[i]);
    EXPECT_NEAR(got[i], exact, kRelativeResolution * exact) << "p" << wanted[i] * 100;
    EXPECT_EQ(got[i], h.percentile(wanted[i]));
  }
}

TEST(LatencyHistogram, ExtremesLandInTheEndBucketsAndNonsenseIsNotCounted) {
  LatencyHistogram h;
  h.add(1e-9);
  h.add(100.0);
  h.add(-1.0);
  h.add(std::nan(""));
  EXPECT_EQ(h.count(), 2u);
  EXPECT_EQ(h.max_s(), 100.0);
  EXPECT_NEAR(h.percentile(0.5), 1e-6, 0.03e-6);
  EXPECT_EQ(h.percentile(1.0), 100.0);  // above 10 s: the maximum itself
}

}  // namespace
}  // namespace windpitch
