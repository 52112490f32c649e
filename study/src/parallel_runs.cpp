#include "windpitch/study/parallel_runs.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace windpitch::study {

std::size_t run_in_parallel(const ParallelRuns& p) {
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  const unsigned jobs = std::max(1u, std::min<unsigned>(p.jobs, static_cast<unsigned>(std::max<std::size_t>(1, p.count))));
  std::vector<std::thread> workers;
  for (unsigned j = 0; j < jobs; ++j) {
    workers.emplace_back([&] {
      for (std::size_t i = next++; i < p.count && !failed && !p.stop(); i = next++) {
        try {
          p.run(i);
          ++done;
        } catch (...) {
          const std::lock_guard<std::mutex> lock(error_mutex);
          if (!error) error = std::current_exception();
          failed = true;
        }
      }
    });
  }
  while (done < p.count && !failed && !p.stop()) {
    p.progress(done);
    std::this_thread::sleep_for(p.progress_period);
  }
  for (std::thread& w : workers) w.join();
  if (error) std::rethrow_exception(error);
  p.progress(done);
  return done;
}

}  // namespace windpitch::study
