#include "windpitch/monitor/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace windpitch::monitor {

WindowStatistics::WindowStatistics(std::size_t capacity) : ring_(capacity), sorted_(capacity) {
  if (capacity == 0) throw std::invalid_argument("a sliding window needs at least one sample");
}

void WindowStatistics::add(double x) {
  ring_[next_] = x;
  next_ = (next_ + 1) % ring_.size();
  count_ = std::min(count_ + 1, ring_.size());
}

Summary WindowStatistics::summary() const {
  if (count_ == 0) return {};
  double sum = 0, max = ring_[0], min = ring_[0];
  for (std::size_t i = 0; i < count_; ++i) {
    sum += ring_[i];
    max = std::max(max, ring_[i]);
    min = std::min(min, ring_[i]);
  }
  const double mean = sum / static_cast<double>(count_);
  double m2 = 0;
  for (std::size_t i = 0; i < count_; ++i) m2 += (ring_[i] - mean) * (ring_[i] - mean);
  return {count_, max, min, mean, std::sqrt(m2 / static_cast<double>(count_))};
}

double WindowStatistics::percentile(double p) {
  if (count_ == 0) return 0;
  const auto n = static_cast<std::ptrdiff_t>(count_);
  std::copy(ring_.begin(), ring_.begin() + n, sorted_.begin());
  const auto k = static_cast<std::ptrdiff_t>(std::clamp(p, 0.0, 1.0) * static_cast<double>(count_ - 1));
  std::nth_element(sorted_.begin(), sorted_.begin() + k, sorted_.begin() + n);
  return sorted_[static_cast<std::size_t>(k)];
}

}  // namespace windpitch::monitor
