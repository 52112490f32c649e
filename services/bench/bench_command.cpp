// windpitch bench loop: the closed loop's real round trip, process against
// process, for every (plant vendor, controller vendor) pair, at 100 Hz and
// 1 kHz in real time and in lockstep as fast as it goes; and in the same run
// the raw DDS ping-pong of the same samples on each vendor at 100 Hz, 1 kHz
// and back to back (bench/raw_pingpong.cpp: the vendor's API alone), so that
// our round trip is read as a ratio to what DDS itself does on this machine
// today (the plant's vendor's raw run of the same rate; lockstep against
// back to back). For each run:
// round-trip percentiles, late and unanswered samples, overruns, CPU (% of
// one core) and peak resident memory of each process, the controller's
// compute time. A table on stdout, everything as JSON in --out.

#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "../common/progress.hpp"
#include "../common/shutdown.hpp"
#include "../common/subcommands.hpp"
#include "windpitch/config_path.hpp"

extern char** environ;

namespace windpitch::services {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct BenchOptions {
  std::string out = "out/bench";
  double realtime_s = 20;      // each real-time run [s]
  long lockstep_samples = 10000;
  long raw_samples = 2000;     // per raw run
  int domain = 210;            // the first of the domains used, one per run
  std::vector<std::string> vendors{"fastdds", "cyclonedds"};
};

// A child with stdout and stderr in a file, its resources measured at exit.
struct Child {
  pid_t pid = -1;
  std::string log;
  Clock::time_point started;
};

Child spawn(const std::vector<std::string>& argv, const std::string& log) {
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, 1, 2);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  Child c;
  c.log = log;
  c.started = Clock::now();
  if (posix_spawn(&c.pid, args[0], &files, nullptr, args.data(), environ) != 0) c.pid = -1;
  posix_spawn_file_actions_destroy(&files);
  return c;
}

struct Ended {
  int status = -1;
  double cpu_percent = 0;  // of one core, over the process's life
  long max_rss_kib = 0;
  std::string output;
};

Ended finish(const Child& c) {
  Ended e;
  if (c.pid < 0) return e;
  int status = 0;
  rusage usage{};
  if (wait4(c.pid, &status, 0, &usage) == c.pid) {
    e.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  const double wall = std::chrono::duration<double>(Clock::now() - c.started).count();
  const double cpu = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                     static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
  e.cpu_percent = 100 * cpu / std::max(wall, 1e-9);
  e.max_rss_kib = usage.ru_maxrss;
  std::ifstream in(c.log);
  std::stringstream text;
  text << in.rdbuf();
  e.output = text.str();
  return e;
}

// The numbers after `pattern`'s groups, or an empty list when it is not there.
std::vector<double> numbers(const std::string& text, const std::string& pattern) {
  std::smatch m;
  std::vector<double> out;
  if (!std::regex_search(text, m, std::regex(pattern))) return out;
  for (std::size_t i = 1; i < m.size(); ++i) out.push_back(std::stod(m[i].str()));
  return out;
}

const std::string kPercentiles = R"(p50 ([\d.]+), p90 ([\d.]+), p99 ([\d.]+), p99\.9 ([\d.]+), max ([\d.]+))";

nlohmann::json percentiles_us(const std::vector<double>& v) {
  if (v.size() < 5) return nullptr;
  return {{"p50", v[0]}, {"p90", v[1]}, {"p99", v[2]}, {"p999", v[3]}, {"max", v[4]}};
}

class LoopBench {
 public:
  LoopBench(const BenchOptions& o, std::string self) : o_(o), self_(std::move(self)) {}

  int run() {
    fs::create_directories(o_.out);
    // Loopback only, for the raw runs as for the services (config/dds).
    ::setenv("CYCLONEDDS_URI", ("file://" + fs::weakly_canonical(config_file("dds/cyclonedds.xml")).string()).c_str(), 0);
    ::setenv("FASTRTPS_DEFAULT_PROFILES_FILE", fs::weakly_canonical(config_file("dds/fastdds.xml")).c_str(), 0);
    struct Mode {
      const char* name;
      double speed;  // 0: lockstep
    };
    const Mode modes[] = {{"100 Hz", 1.0}, {"1 kHz", 10.0}, {"lockstep", 0}};
    const std::size_t total = o_.vendors.size() * 3 + o_.vendors.size() * o_.vendors.size() * 3;
    if (o_.domain + static_cast<int>(total) - 1 > 232) {
      std::fprintf(stderr, "windpitch bench loop: %zu runs need domains %d to %d; the last domain is 232\n", total,
                   o_.domain, o_.domain + static_cast<int>(total) - 1);
      return 2;
    }
    Progress progress("bench loop", total, "runs");
    std::size_t done = 0;
    nlohmann::json runs = nlohmann::json::array();
    for (const std::string& v : o_.vendors) {
      for (long period_us : {10000L, 1000L, 0L}) {
        if (stop_requested()) break;
        runs.push_back(raw(v, period_us));
        progress.update(++done);
      }
    }
    for (const std::string& pv : o_.vendors) {
      for (const std::string& cv : o_.vendors) {
        for (const Mode& m : modes) {
          if (stop_requested()) break;
          runs.push_back(loop(pv, cv, m.name, m.speed));
          progress.update(++done);
        }
      }
    }
    progress.finish();
    print(runs);
    const nlohmann::json report = {{"date", date()}, {"cores", std::thread::hardware_concurrency()},
                                   {"memory_kib", memory_kib()}, {"runs", runs}};
    std::ofstream(o_.out + "/loop.json") << report.dump(2) << "\n";
    std::printf("\nwritten: %s/loop.json (each process's log beside it)\n", o_.out.c_str());
    return stop_requested() ? 130 : 0;
  }

 private:
  int next_domain() { return o_.domain + domains_used_++; }

  nlohmann::json raw(const std::string& vendor, long period_us) {
    const std::string domain = std::to_string(next_domain());
    const char* mode = period_us == 10000 ? "100 Hz" : period_us == 1000 ? "1 kHz" : "back to back";
    const std::string tag =
        "raw_" + vendor + "_" + (period_us == 10000 ? "100Hz" : period_us == 1000 ? "1kHz" : "back_to_back");
    const std::string samples = std::to_string(o_.raw_samples), period = std::to_string(period_us);
    const Child pong = spawn({raw_pingpong(), vendor, "pong", domain, samples, period}, log(tag + "_pong"));
    const Child ping = spawn({raw_pingpong(), vendor, "ping", domain, samples, period}, log(tag + "_ping"));
    const Ended pinged = finish(ping), ponged = finish(pong);
    return {{"kind", "raw"},
            {"vendor", vendor},
            {"mode", mode},
            {"status", std::max(pinged.status, ponged.status)},
            {"round_trip_us", percentiles_us(numbers(pinged.output, "round trips \\[us\\]: " + kPercentiles))},
            {"cpu_percent", {{"ping", pinged.cpu_percent}, {"pong", ponged.cpu_percent}}},
            {"max_rss_kib", {{"ping", pinged.max_rss_kib}, {"pong", ponged.max_rss_kib}}}};
  }

  nlohmann::json loop(const std::string& plant_vendor, const std::string& controller_vendor, const char* mode,
                      double speed) {
    const std::string domain = std::to_string(next_domain());
    const std::string tag = std::string("loop_") + plant_vendor + "_" + controller_vendor + "_" +
                            (speed == 0 ? "lockstep" : speed == 1 ? "100Hz" : "1kHz");
    const Child controller = spawn({self_, "controller", "--dds", controller_vendor, "--domain", domain, "--name",
                                    "bench-controller"},
                                   log(tag + "_controller"));
    std::vector<std::string> plant{self_, "plant", "--dds", plant_vendor, "--domain", domain, "--name", "bench-plant"};
    if (speed == 0) {
      plant.insert(plant.end(), {"--lockstep", "--duration", std::to_string(o_.lockstep_samples / 100.0)});
    } else {
      plant.insert(plant.end(), {"--await-controllers", "--speed", std::to_string(speed), "--duration",
                                 std::to_string(o_.realtime_s * speed)});
    }
    const Ended p = finish(spawn(plant, log(tag + "_plant")));
    ::kill(controller.pid, SIGTERM);
    const Ended c = finish(controller);
    const auto counts = numbers(p.output, R"(late (\d+), late applied (\d+); samples without an answer (\d+))");
    const auto overruns = numbers(p.output, R"((\d+) deadline overrun)");
    const auto rate = numbers(p.output, R"((\d+) samples in ([\d.]+) s of loop)");
    const auto compute = numbers(c.output, R"(compute time of \d+ steps \[us\]: p50 ([\d.]+), p99 ([\d.]+), max ([\d.]+))");
    nlohmann::json r = {
        {"kind", "loop"},
        {"plant", plant_vendor},
        {"controller", controller_vendor},
        {"mode", mode},
        {"status", std::max(p.status, c.status)},
        {"round_trip_us", percentiles_us(numbers(p.output, "commands applied \\[us\\]: " + kPercentiles))},
        {"samples", rate.empty() ? 0.0 : rate[0]},
        {"steps_per_s", rate.size() < 2 ? 0.0 : rate[0] / std::max(rate[1], 1e-9)},
        {"late", counts.empty() ? -1.0 : counts[0]},
        {"late_applied", counts.empty() ? -1.0 : counts[1]},
        {"unanswered", counts.empty() ? -1.0 : counts[2]},
        {"overruns", overruns.empty() ? 0.0 : overruns[0]},
        {"cpu_percent", {{"plant", p.cpu_percent}, {"controller", c.cpu_percent}}},
        {"max_rss_kib", {{"plant", p.max_rss_kib}, {"controller", c.max_rss_kib}}},
        {"compute_us", compute.size() < 3 ? nlohmann::json(nullptr)
                                          : nlohmann::json{{"p50", compute[0]}, {"p99", compute[1]}, {"max", compute[2]}}}};
    return r;
  }

  // The raw run of the same vendor and mode, to read a loop run against.
  static const nlohmann::json* raw_of(const nlohmann::json& runs, const std::string& vendor, const std::string& mode) {
    for (const nlohmann::json& r : runs) {
      if (r["kind"] == "raw" && r["vendor"] == vendor && r["mode"] == mode) return &r;
    }
    return nullptr;
  }

  void print(const nlohmann::json& runs) const {
    std::printf("\n%-10s %-10s %-12s %9s %9s %9s %9s %9s %7s %7s %7s %9s %11s %11s %9s\n", "plant", "controller",
                "mode", "p50 [us]", "p90", "p99", "p99.9", "max", "x raw", "late", "unansw", "steps/s", "CPU % p/c",
                "RSS MiB p/c", "law [us]");
    for (const nlohmann::json& r : runs) {
      const nlohmann::json& rt = r["round_trip_us"];
      auto at = [&](const char* k) { return rt.is_null() ? -1.0 : rt[k].get<double>(); };
      if (r["kind"] == "raw") {
        std::printf("%-10s %-10s %-12s %9.0f %9.0f %9.0f %9.0f %9.0f %7s %7s %7s %9s %5.0f/%-5.0f %5.1f/%-5.1f %9s\n",
                    ("raw " + r["vendor"].get<std::string>()).c_str(), "", r["mode"].get<std::string>().c_str(),
                    at("p50"), at("p90"), at("p99"), at("p999"), at("max"), "1", "-", "-", "-",
                    r["cpu_percent"]["ping"].get<double>(), r["cpu_percent"]["pong"].get<double>(),
                    r["max_rss_kib"]["ping"].get<double>() / 1024, r["max_rss_kib"]["pong"].get<double>() / 1024,
                    "-");
        continue;
      }
      // Lockstep runs back to back: against the raw back-to-back round trip.
      const std::string mode = r["mode"];
      const nlohmann::json* raw = raw_of(runs, r["plant"], mode == "lockstep" ? "back to back" : mode);
      char ratio[16] = "-";
      if (raw != nullptr && !(*raw)["round_trip_us"].is_null() && !rt.is_null()) {
        std::snprintf(ratio, sizeof ratio, "%.2f", at("p50") / (*raw)["round_trip_us"]["p50"].get<double>());
      }
      char law[16] = "-";
      if (!r["compute_us"].is_null()) std::snprintf(law, sizeof law, "%.2f", r["compute_us"]["p50"].get<double>());
      std::printf("%-10s %-10s %-12s %9.0f %9.0f %9.0f %9.0f %9.0f %7s %7.0f %7.0f %9.0f %5.0f/%-5.0f %5.1f/%-5.1f %9s\n",
                  r["plant"].get<std::string>().c_str(), r["controller"].get<std::string>().c_str(), mode.c_str(),
                  at("p50"), at("p90"), at("p99"), at("p999"), at("max"), ratio, r["late"].get<double>(),
                  r["unanswered"].get<double>(), r["steps_per_s"].get<double>(),
                  r["cpu_percent"]["plant"].get<double>(), r["cpu_percent"]["controller"].get<double>(),
                  r["max_rss_kib"]["plant"].get<double>() / 1024, r["max_rss_kib"]["controller"].get<double>() / 1024,
                  law);
    }
  }

  std::string log(const std::string& tag) const { return o_.out + "/" + tag + ".log"; }

  static std::string raw_pingpong() {
    const char* path = std::getenv("WINDPITCH_RAW_PINGPONG");
    return path != nullptr && *path != '\0' ? path : WINDPITCH_RAW_PINGPONG;
  }

  static std::string date() {
    char text[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    return text;
  }

  static long memory_kib() {
    std::ifstream in("/proc/meminfo");
    std::string key;
    long kib = 0;
    in >> key >> kib;
    return kib;
  }

  BenchOptions o_;
  std::string self_;
  int domains_used_ = 0;
};

}  // namespace

void add_bench_command(CLI::App& app, int& exit_code) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks of the running system");
  bench->require_subcommand(1);
  auto o = std::make_shared<BenchOptions>();
  CLI::App* loop = bench->add_subcommand(
      "loop", "The closed loop's round trip, plant and controller in their own processes, against raw DDS");
  loop->add_option("--out", o->out, "Where loop.json and each process's log go")->capture_default_str();
  loop->add_option("--realtime-seconds", o->realtime_s, "Length of each real-time run [s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  loop->add_option("--lockstep-samples", o->lockstep_samples, "Samples of each lockstep run")
      ->check(CLI::Range(100L, 10000000L))
      ->capture_default_str();
  loop->add_option("--raw-samples", o->raw_samples, "Round trips of each raw ping-pong run")
      ->check(CLI::Range(10L, 10000000L))
      ->capture_default_str();
  loop->add_option("--domain", o->domain, "The first DDS domain used (one per run: 18 with both vendors)")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  loop->add_option("--vendors", o->vendors, "The vendors to pair")
      ->check(CLI::IsMember({"fastdds", "cyclonedds"}))
      ->capture_default_str();
  loop->callback([o, &exit_code] {
    install_stop_handlers();
    exit_code = LoopBench(*o, fs::read_symlink("/proc/self/exe").string()).run();
  });
}

}  // namespace windpitch::services
