#include "windpitch/running_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace windpitch {

void RunningStatistics::add(double x) {
  ++n_;
  const double delta = x - mean_;
  mean_ += delta / static_cast<double>(n_);
  m2_ += delta * (x - mean_);
  max_ = n_ == 1 ? x : std::max(max_, x);
  min_ = n_ == 1 ? x : std::min(min_, x);
}

Summary RunningStatistics::summary() const {
  if (n_ == 0) return {};
  return {n_, max_, min_, mean_, std::sqrt(m2_ / static_cast<double>(n_))};
}

}  // namespace windpitch
