#pragma once
// A study's runs spread over threads: each index is run once, by one of
// `jobs` threads; the calling thread waits, reporting progress, until all
// are done, stop() says so (no run starts after it) or a run throws (no run
// starts after it either; the first exception is rethrown once every thread
// has ended).

#include <chrono>
#include <cstddef>
#include <functional>

namespace windpitch::study {

struct ParallelRuns {
  std::size_t count = 0;   // runs 0 .. count-1
  unsigned jobs = 1;       // threads (at most count)
  std::function<void(std::size_t index)> run;                 // called on a worker thread
  std::function<bool()> stop = [] { return false; };          // asked between runs
  std::function<void(std::size_t done)> progress = [](std::size_t) {};  // on the calling thread
  std::chrono::milliseconds progress_period{200};
};

// How many runs finished.
std::size_t run_in_parallel(const ParallelRuns& p);

}  // namespace windpitch::study
