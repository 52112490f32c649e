#include "windpitch/latency_histogram.hpp"

#include <algorithm>
#include <cmath>

namespace windpitch {
namespace {

// The last bucket holds everything above 10 s: its value is the maximum.
double bucket_value_s(int bucket, double max_s) {
  if (bucket == LatencyHistogram::kBuckets - 1) return max_s;
  return std::min(max_s, LatencyHistogram::kLowest_s * std::pow(10.0, (bucket + 0.5) / LatencyHistogram::kBucketsPerDecade));
}

}  // namespace

void LatencyHistogram::add(double latency_s) {
  if (!(latency_s >= 0)) return;  // NaN or negative: no latency (the caller's bug, never a sample)
  const double position = std::log10(std::max(latency_s, kLowest_s) / kLowest_s) * kBucketsPerDecade;
  const int bucket = std::min(kBuckets - 1, static_cast<int>(position));
  ++buckets_[static_cast<std::size_t>(bucket)];
  ++count_;
  max_s_ = std::max(max_s_, latency_s);
}

double LatencyHistogram::percentile(double p) const {
  if (count_ == 0) return 0;
  // The rank of the p-quantile, 1-based: the smallest value with at least
  // p of the samples at or below it.
  const auto rank = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(p * static_cast<double>(count_))));
  std::uint64_t below = 0;
  for (int b = 0; b < kBuckets; ++b) {
    below += buckets_[static_cast<std::size_t>(b)];
    if (below >= rank) return bucket_value_s(b, max_s_);
  }
  return max_s_;
}

LatencyPercentiles LatencyHistogram::percentiles() const {
  LatencyPercentiles out;
  out.count = count_;
  out.max_s = max_s_;
  if (count_ == 0) return out;
  constexpr double kP[4] = {0.5, 0.9, 0.99, 0.999};
  double* const into[4] = {&out.p50_s, &out.p90_s, &out.p99_s, &out.p999_s};
  std::uint64_t rank[4];
  for (int i = 0; i < 4; ++i) {
    rank[i] = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(kP[i] * static_cast<double>(count_))));
    *into[i] = max_s_;
  }
  std::uint64_t below = 0;
  int next = 0;
  for (int b = 0; b < kBuckets && next < 4; ++b) {
    below += buckets_[static_cast<std::size_t>(b)];
    while (next < 4 && below >= rank[next]) *into[next++] = bucket_value_s(b, max_s_);
  }
  return out;
}

}  // namespace windpitch
