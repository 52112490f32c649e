// The study's thread pool (run under ThreadSanitizer too, tests/sanitize):
// every run once, progress on the calling thread, a stop that starts no new
// run, the first exception rethrown after every thread has ended.

#include "windpitch/study/parallel_runs.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

namespace {

using windpitch::study::ParallelRuns;
using windpitch::study::run_in_parallel;

TEST(ParallelRuns, RunsEveryIndexOnceAndReportsProgress) {
  std::vector<int> ran(500, 0);
  std::vector<std::size_t> reported;
  ParallelRuns p;
  p.count = ran.size();
  p.jobs = 4;
  p.run = [&](std::size_t i) { ++ran[i]; };  // each index by one thread only
  p.progress = [&](std::size_t done) { reported.push_back(done); };
  p.progress_period = std::chrono::milliseconds(1);
  EXPECT_EQ(run_in_parallel(p), ran.size());
  for (int n : ran) EXPECT_EQ(n, 1);
  ASSERT_FALSE(reported.empty());
  EXPECT_EQ(reported.back(), ran.size());
}

TEST(ParallelRuns, AStopStartsNoNewRun) {
  std::atomic<int> started{0};
  ParallelRuns p;
  p.count = 1000;
  p.jobs = 3;
  p.run = [&](std::size_t) { ++started; };
  p.stop = [&] { return started.load() >= 10; };
  const std::size_t done = run_in_parallel(p);
  EXPECT_LT(done, 1000u);
  EXPECT_LE(started.load(), 10 + 3);  // at most one run per thread past the stop
}

TEST(ParallelRuns, TheFirstExceptionIsRethrownAfterEveryThreadEnds) {
  std::atomic<int> running{0}, started{0};
  ParallelRuns p;
  p.count = 200;
  p.jobs = 4;
  p.run = [&](std::size_t i) {
    ++started;
    ++running;
    if (i == 20) {
      --running;
      throw std::runtime_error("run 20 failed");
    }
    if (i > 20) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    --running;
  };
  EXPECT_THROW(run_in_parallel(p), std::runtime_error);
  EXPECT_EQ(running.load(), 0);
  EXPECT_LT(started.load(), 200);
}

}  // namespace
