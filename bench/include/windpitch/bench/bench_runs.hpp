#pragma once
// windpitch bench: loop (the round trip against raw DDS), jitter (real-time
// settings against a bare loop and cyclictest), farm (1 to 200 turbines),
// wakeup (the bare clock_nanosleep loop jitter measures).

#include <cstdint>
#include <string>
#include <vector>

#include "common/realtime.hpp"

namespace windpitch::bench {

struct LoopOptions {
  std::string out = "out/bench/loop";
  double realtime_s = 20;  // each real-time run [s]
  long lockstep_samples = 10000;
  long raw_samples = 2000;  // per raw run
  int domain = 71;          // the first of the domains used, one per run (to 100 with every run)
  std::vector<std::string> vendors{"fastdds", "cyclonedds"};
  std::vector<std::string> modes{"100Hz", "1kHz", "lockstep"};  // each with its raw run (lockstep: back to back)
  std::string secure;       // scripts/make-security's directory: single-vendor loops again with DDS Security
};
// How many runs, each on a domain of its own: a raw ping-pong per vendor and
// mode, two ddsperf ping-pongs (listener, waitset) per mode when Cyclone is
// among the vendors, a loop per vendor pair and mode, and with --secure a
// secure loop per vendor and mode.
int loop_bench_runs(const LoopOptions& o);
int run_loop_bench(const LoopOptions& o);

struct JitterOptions {
  std::string out = "out/bench/jitter";
  double seconds = 20;     // each run [s]
  long period_us = 10000;  // 100 Hz
  int priority = 80;       // SCHED_FIFO priority of the real-time runs
  int domain = 71;  // bench defaults lie on 71 to 100, whose ports are clear of Linux's ephemeral range
  std::vector<std::string> vendors{"cyclonedds", "fastdds"};
};
int run_jitter_bench(const JitterOptions& o);

struct FarmOptions {
  std::string out = "out/bench/farm";
  double seconds = 20;
  std::vector<std::uint32_t> turbines{1, 10, 50, 100, 200};  // keyed instances in one plant and one controller
  std::vector<std::uint32_t> processes{1, 2, 5, 10, 20};     // a plant and a controller process per turbine
  std::string vendor = "cyclonedds";
  int priority = 0;  // SCHED_FIFO priority of plant and controller; 0: the default scheduler
  int domain = 71;  // bench defaults lie on 71 to 100, whose ports are clear of Linux's ephemeral range
};
int run_farm_bench(const FarmOptions& o);

struct WakeupOptions {
  double seconds = 20;
  long period_us = 10000;
  services::RealtimeOptions realtime;
};
int run_wakeup(const WakeupOptions& o);

}  // namespace windpitch::bench
