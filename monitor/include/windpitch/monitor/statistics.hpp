#pragma once
// Running statistics of a signal (the paper's PM, eq. 48): over the whole run
// and over a sliding window of the latest samples. Allocation happens once,
// at construction; add() allocates nothing.

#include <cstddef>
#include <vector>

namespace windpitch::monitor {

struct Summary {
  std::size_t count = 0;
  double max = 0, min = 0, mean = 0, std_dev = 0;  // population standard deviation
};

// Welford's algorithm: one pass, no stored samples.
class RunningStatistics {
 public:
  void add(double x);
  Summary summary() const;

 private:
  std::size_t n_ = 0;
  double mean_ = 0, m2_ = 0, max_ = 0, min_ = 0;
};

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
