#pragma once
// Statistics of a signal (the paper's PM, eq. 48) over a sliding window of the
// latest samples; the whole run's are windpitch::RunningStatistics (core/).
// Allocation happens once, at construction; add() allocates nothing.

#include <cstddef>
#include <vector>

#include "windpitch/running_statistics.hpp"

namespace windpitch::monitor {

// The latest `capacity` samples in a ring. Mean and deviation are computed
// from the ring at summary() (exact, no drift of a running sum); max and min
// likewise.
class WindowStatistics {
 public:
  explicit WindowStatistics(std::size_t capacity);
  void add(double x);
  Summary summary() const;
  // The p-quantile (0 to 1) of the window; 0 when empty. Sorts into a buffer
  // of its own, allocated with the ring.
  double percentile(double p);
  std::size_t capacity() const { return ring_.size(); }

 private:
  std::vector<double> ring_, sorted_;
  std::size_t next_ = 0, count_ = 0;
};

}  // namespace windpitch::monitor
