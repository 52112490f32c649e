#pragma once
// Percentiles of a latency over a whole run in fixed memory: a histogram of
// logarithmic buckets from 1 us to 10 s, 50 per decade (each 4.7 % wide), so
// a percentile is known to within half a bucket (2.3 %) and the maximum
// exactly. add() allocates nothing and costs one log10, so the plant can
// record every round trip of every turbine.

#include <array>
#include <cstdint>

namespace windpitch {

struct LatencyPercentiles {
  double p50_s = 0, p90_s = 0, p99_s = 0, p999_s = 0, max_s = 0;  // [s]; all 0 before the first sample
  std::uint64_t count = 0;
};

class LatencyHistogram {
 public:
  static constexpr double kLowest_s = 1e-6;   // below: counted in the first bucket
  static constexpr int kDecades = 7;          // 1 us to 10 s; above: the last bucket
  static constexpr int kBucketsPerDecade = 50;
  static constexpr int kBuckets = kDecades * kBucketsPerDecade;

  void add(double latency_s);
  std::uint64_t count() const { return count_; }
  double max_s() const { return max_s_; }
  // The p-quantile (0 to 1): the geometric middle of the bucket that holds it
  // (the maximum when that is lower, or above 10 s), 0 when empty.
  double percentile(double p) const;
  LatencyPercentiles percentiles() const;  // one pass for all of them

 private:
  std::array<std::uint32_t, kBuckets> buckets_{};
  std::uint64_t count_ = 0;
  double max_s_ = 0;
};

}  // namespace windpitch
