// windpitch bench: the command line of bench loop, jitter, farm and wakeup.

#include <memory>

#include "../common/shutdown.hpp"
#include "../common/subcommands.hpp"
#include "windpitch/bench/bench_runs.hpp"

namespace windpitch::services {
namespace {

void add_domain(CLI::App* cmd, int& domain, const char* what) {
  cmd->add_option("--domain", domain, std::string("The first DDS domain used (") + what + ")")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
}

void add_loop(CLI::App* bench, int& exit_code) {
  auto o = std::make_shared<windpitch::bench::LoopOptions>();
  CLI::App* cmd = bench->add_subcommand(
      "loop", "The closed loop's round trip, plant and controller in their own processes, against raw DDS");
  cmd->add_option("--out", o->out, "Where loop.json and each process's log go")->capture_default_str();
  cmd->add_option("--realtime-seconds", o->realtime_s, "Length of each real-time run [s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--lockstep-samples", o->lockstep_samples, "Samples of each lockstep run")
      ->check(CLI::Range(100L, 10000000L))
      ->capture_default_str();
  cmd->add_option("--raw-samples", o->raw_samples, "Round trips of each raw ping-pong run")
      ->check(CLI::Range(10L, 10000000L))
      ->capture_default_str();
  add_domain(cmd, o->domain, "one per run: 24 with both vendors and every mode, 30 with --secure");
  cmd->add_option("--vendors", o->vendors, "The vendors to pair")
      ->check(CLI::IsMember({"fastdds", "cyclonedds"}))
      ->capture_default_str();
  cmd->add_option("--modes", o->modes, "Real time at 100 Hz or 1 kHz, lockstep as fast as it goes")
      ->check(CLI::IsMember({"100Hz", "1kHz", "lockstep"}))
      ->capture_default_str();
  cmd->add_option("--secure", o->secure,
                  "Each single-vendor loop again with DDS Security: the directory scripts/make-security made "
                  "(its plant/ and controller/)")
      ->check(CLI::ExistingDirectory);
  cmd->callback([o, &exit_code] {
    const int runs = windpitch::bench::loop_bench_runs(*o);
    if (o->domain + runs - 1 > 232) {
      throw CLI::ValidationError("--domain", std::to_string(runs) + " runs need domains " +
                                                 std::to_string(o->domain) + " to " +
                                                 std::to_string(o->domain + runs - 1) + "; the last domain is 232");
    }
    install_stop_handlers();
    exit_code = windpitch::bench::run_loop_bench(*o);
  });
}

void add_jitter(CLI::App* bench, int& exit_code) {
  auto o = std::make_shared<windpitch::bench::JitterOptions>();
  CLI::App* cmd = bench->add_subcommand(
      "jitter", "Wake-up jitter and the loop at 100 Hz with and without SCHED_FIFO, locked memory and a CPU each, "
                "against a bare clock_nanosleep loop and cyclictest");
  cmd->add_option("--out", o->out, "Where jitter.json and each process's log go")->capture_default_str();
  cmd->add_option("--seconds", o->seconds, "Length of each run [s]")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--period-us", o->period_us, "Period of every loop [us] (the closed loop's at 100 Hz: 10000)")
      ->check(CLI::Range(100L, 1000000L))
      ->capture_default_str();
  cmd->add_option("--priority", o->priority, "SCHED_FIFO priority of the real-time runs")
      ->check(CLI::Range(1, 99))
      ->capture_default_str();
  add_domain(cmd, o->domain, "one per loop run: 2 a vendor");
  cmd->add_option("--vendors", o->vendors, "The vendors of the loop runs")
      ->check(CLI::IsMember({"fastdds", "cyclonedds"}))
      ->capture_default_str();
  cmd->callback([o, &exit_code] {
    install_stop_handlers();
    exit_code = windpitch::bench::run_jitter_bench(*o);
  });
}

void add_farm(CLI::App* bench, int& exit_code) {
  auto o = std::make_shared<windpitch::bench::FarmOptions>();
  CLI::App* cmd = bench->add_subcommand(
      "farm", "The loop at 100 Hz for 1 to 200 turbines in one plant and one controller process, and for one "
              "process pair per turbine");
  cmd->add_option("--out", o->out, "Where farm.json and each process's log go")->capture_default_str();
  cmd->add_option("--seconds", o->seconds, "Length of each run [s]")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--turbines", o->turbines, "Farm sizes as keyed instances of one plant and one controller")
      ->check(CLI::Range(1u, 1000u))
      ->capture_default_str();
  cmd->add_option("--processes", o->processes, "Farm sizes as one plant and one controller process per turbine")
      ->check(CLI::Range(1u, 100u))
      ->capture_default_str();
  cmd->add_option("--dds", o->vendor, "The vendor of every process")
      ->check(CLI::IsMember({"fastdds", "cyclonedds"}))
      ->capture_default_str();
  cmd->add_option("--realtime-priority", o->priority,
                  "Run plants and controllers on SCHED_FIFO at this priority, memory locked; 0: the default scheduler")
      ->check(CLI::Range(0, 99))
      ->capture_default_str();
  add_domain(cmd, o->domain, "a domain per process pair: as many as the largest --processes");
  cmd->callback([o, &exit_code] {
    std::uint32_t pairs = 1;
    for (std::uint32_t n : o->processes) pairs = std::max(pairs, n);
    if (o->domain + static_cast<int>(pairs) - 1 > 232) {
      throw CLI::ValidationError("--domain", std::to_string(pairs) + " process pairs need domains " +
                                                 std::to_string(o->domain) + " to " +
                                                 std::to_string(o->domain + static_cast<int>(pairs) - 1) +
                                                 "; the last domain is 232");
    }
    install_stop_handlers();
    exit_code = windpitch::bench::run_farm_bench(*o);
  });
}

void add_wakeup(CLI::App* bench, int& exit_code) {
  auto o = std::make_shared<windpitch::bench::WakeupOptions>();
  CLI::App* cmd = bench->add_subcommand(
      "wakeup", "A bare clock_nanosleep loop on absolute deadlines: how late it wakes after each");
  cmd->add_option("--seconds", o->seconds, "Length of the run [s]")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--period-us", o->period_us, "Period [us]")->check(CLI::Range(100L, 1000000L))->capture_default_str();
  o->realtime.add_to(*cmd);
  cmd->callback([o, &exit_code] {
    install_stop_handlers();
    exit_code = windpitch::bench::run_wakeup(*o);
  });
}

}  // namespace

void add_bench_command(CLI::App& app, int& exit_code) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks of the running system");
  bench->require_subcommand(1);
  add_loop(bench, exit_code);
  add_jitter(bench, exit_code);
  add_farm(bench, exit_code);
  add_wakeup(bench, exit_code);
}

}  // namespace windpitch::services
