#pragma once
// What the benchmarks share: children run with their output in a log and
// their CPU and peak memory measured at exit, the numbers read back from
// their run reports (the raw ping-pong's and ddsperf's from their result
// lines), and the machine's facts for the report.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/child.hpp"

namespace windpitch::bench {

// A child with stdout and stderr in a file. Its peak resident memory is
// sampled from /proc (VmHWM) every 100 ms while it runs: the rusage of
// wait4 cannot give it, since a spawned child's ru_maxrss starts from the
// spawning process's (Linux keeps the larger across execve).
struct Child {
  std::unique_ptr<services::ChildProcess> process;  // null: it could not be started
  std::string log;
  std::chrono::steady_clock::time_point started;
  std::shared_ptr<std::atomic<long>> peak_rss_kib = std::make_shared<std::atomic<long>>(0);
};

Child spawn(const std::vector<std::string>& argv, const std::string& log);

struct Ended {
  int status = -1;         // exit status; 128 + signal when killed
  double cpu_percent = 0;  // of one core, over the process's life
  long max_rss_kib = 0;    // VmHWM, sampled
  std::string output;      // its log
};

// Waits for the child (after SIGTERM when `stop`; killed 15 s after it).
Ended finish(const Child& c, bool stop = false);

// The numbers of `pattern`'s groups in `text`; empty when it is not there.
std::vector<double> numbers(const std::string& text, const std::string& pattern);

// The groups of the percentile lines the raw ping-pong and `windpitch bench
// wakeup` print.
extern const std::string kPercentiles;

// {p50, p90, p99, p999, max} of five numbers; null when there are not five.
nlohmann::json percentiles_us(const std::vector<double>& v);

// The same, in a table's cell ("-" when null).
double at(const nlohmann::json& percentiles, const char* key);

// The machine, for a report: date, cores, memory.
nlohmann::json machine();

// The loopback-only DDS configuration of config/dds for the children (and
// the raw runs), unless the environment sets one.
void use_loopback_configuration();

// The windpitch binary running now.
std::string self();

// One closed-loop run: a plant and a controller process (and a monitor).
struct ClosedLoop {
  std::string plant_vendor = "cyclonedds";
  std::string controller_vendor = "cyclonedds";
  int domain = 71;  // bench domains lie on 71 to 100, clear of Linux's ephemeral ports
  double speed = 1;        // real time this many times faster; 0: lockstep
  double seconds = 20;     // real time: wall seconds
  long lockstep_samples = 10000;
  std::uint32_t turbines = 1;
  std::uint32_t first_turbine_id = 1;
  bool monitor = false;    // a monitor watching every turbine (its report is read back)
  std::vector<std::string> plant_args, controller_args;  // more options (real-time settings)
  std::string log_prefix;  // each process's log is log_prefix + "_plant.log" and so on
};

// Starts the run's processes; finish_closed_loop waits for them and reads
// their run reports (the plant's, the controller's and the monitor's JSON).
struct RunningLoop {
  ClosedLoop spec;
  Child controller, monitor, plant;
};
RunningLoop start_closed_loop(const ClosedLoop& spec);
// status, round_trip_us (every turbine's), samples, steps_per_s, late,
// late_applied (turbine 1), unanswered, overruns, wakeup_us, cpu_percent and
// max_rss_kib of each process, compute_us (the law), monitored_turbines.
nlohmann::json finish_closed_loop(const RunningLoop& running);
nlohmann::json run_closed_loop(const ClosedLoop& spec);

}  // namespace windpitch::bench
