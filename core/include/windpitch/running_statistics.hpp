#pragma once
// Statistics of a signal over a whole run in one pass (Welford's algorithm):
// no stored samples, add() allocates nothing. The study's summaries and the
// monitor's PM statistics both use it, so that they agree to the last bit.

#include <cstddef>

namespace windpitch {

struct Summary {
  std::size_t count = 0;
  double max = 0, min = 0, mean = 0, std_dev = 0;  // population standard deviation
};

class RunningStatistics {
 public:
  void add(double x);
  Summary summary() const;  // all zero before the first sample

 private:
  std::size_t n_ = 0;
  double mean_ = 0, m2_ = 0, max_ = 0, min_ = 0;
};

}  // namespace windpitch
