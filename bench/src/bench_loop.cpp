// windpitch bench loop: the closed loop's real round trip, process against
// process, for every (plant vendor, controller vendor) pair, at 100 Hz and
// 1 kHz in real time and in lockstep as fast as it goes; and in the same run
// the raw DDS ping-pong of the same samples on each vendor at 100 Hz, 1 kHz
// and back to back (bench/raw_pingpong.cpp: the vendor's API alone), and
// Cyclone's own ddsperf ping-pong of a sample of the same size, so that
// our round trip is read as a ratio to what DDS itself does on this machine
// today (the plant's vendor's raw run of the same rate; lockstep against
// back to back); with --secure, each single-vendor loop run again with DDS
// Security right after it. For each run:
// round-trip percentiles, late and unanswered samples, overruns, CPU (% of
// one core) and peak resident memory of each process, the controller's
// compute time. A table on stdout, everything as JSON in --out.

#include "windpitch/bench/bench_runs.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "common/progress.hpp"
#include "common/shutdown.hpp"
#include "windpitch/bench/bench_process.hpp"
#include "windpitch/config_path.hpp"

namespace windpitch::bench {
using services::Progress;
using services::stop_requested;
namespace {

namespace fs = std::filesystem;

// A mode of the loop and the raw runs it is read against.
struct Mode {
  const char* option;        // --modes
  const char* name;          // in the table
  double speed;              // the plant's --speed; 0: lockstep
  long raw_period_us;        // the raw ping-pong's period; 0: back to back
  const char* raw_name;      // the raw runs' mode in the table
  const char* ddsperf_rate;  // ddsperf's ping rate; "": back to back
};
constexpr Mode kModes[] = {{"100Hz", "100 Hz", 1.0, 10000, "100 Hz", "100Hz"},
                           {"1kHz", "1 kHz", 10.0, 1000, "1 kHz", "1kHz"},
                           {"lockstep", "lockstep", 0, 0, "back to back", ""}};

std::vector<const Mode*> modes_of(const LoopOptions& o) {
  std::vector<const Mode*> out;
  for (const Mode& m : kModes) {
    if (std::find(o.modes.begin(), o.modes.end(), m.option) != o.modes.end()) out.push_back(&m);
  }
  return out;
}

bool with_cyclone(const LoopOptions& o) {
  return std::find(o.vendors.begin(), o.vendors.end(), "cyclonedds") != o.vendors.end();
}

// The Measurement's CDR size [bytes]: ddsperf's KS topic carries as many
// (its key and sequence number included).
constexpr int kMeasurementBytes = 88;

// The round trips [us] of ddsperf ping's per-second lines (each that
// second's half round trips).
nlohmann::json ddsperf_round_trip_us(const std::string& output) {
  // "... size 88 mean 83.2us min 29.3us 50% 78.9us 90% 138.5us 99% 283.4us max 283.4us cnt 100"
  static const std::regex line(R"(size \d+ mean \S+ min \S+ 50% ([\d.]+)(ns|us|ms|s) 90% ([\d.]+)(ns|us|ms|s) )"
                               R"(99% ([\d.]+)(ns|us|ms|s) max ([\d.]+)(ns|us|ms|s) cnt (\d+))");
  const auto us = [](const std::ssub_match& value, const std::ssub_match& unit) {
    const double scale = unit == "ns" ? 1e-3 : unit == "us" ? 1 : unit == "ms" ? 1e3 : 1e6;
    return std::stod(value.str()) * scale;
  };
  std::vector<double> p50, p90, p99;
  double max = 0;
  long count = 0;
  for (auto it = std::sregex_iterator(output.begin(), output.end(), line); it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    p50.push_back(us(m[1], m[2]));
    p90.push_back(us(m[3], m[4]));
    p99.push_back(us(m[5], m[6]));
    max = std::max(max, us(m[7], m[8]));
    count += std::stol(m[9].str());
  }
  if (p50.empty()) return nullptr;
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  // ddsperf prints half round trips.
  return {{"p50", 2 * median(p50)}, {"p90", 2 * median(p90)}, {"p99", 2 * median(p99)},
          {"p999", nullptr},        {"max", 2 * max},          {"round_trips", count}};
}

class LoopBench {
 public:
  explicit LoopBench(const LoopOptions& o) : o_(o), modes_(modes_of(o)) {}

  int run() {
    fs::create_directories(o_.out);
    use_loopback_configuration();  // for the raw runs as for the services
    Progress progress("bench loop", static_cast<std::size_t>(loop_bench_runs(o_)), "runs");
    std::size_t done = 0;
    nlohmann::json runs = nlohmann::json::array();
    for (const std::string& v : o_.vendors) {
      for (const Mode* m : modes_) {
        if (stop_requested()) break;
        runs.push_back(raw(v, *m));
        progress.update(++done);
      }
    }
    for (const Mode* m : modes_) {
      for (const char* trigger : {"listener", "waitset"}) {
        if (stop_requested() || !with_cyclone(o_)) break;
        runs.push_back(ddsperf_run(*m, trigger));  // Debian's cyclonedds-tools (scripts/setup)
        progress.update(++done);
      }
    }
    for (const std::string& pv : o_.vendors) {
      for (const std::string& cv : o_.vendors) {
        for (const Mode* m : modes_) {
          if (stop_requested()) break;
          runs.push_back(loop(pv, cv, *m, false));
          progress.update(++done);
          // DDS Security right after the same run without it (one vendor only: docs/security.md).
          if (o_.secure.empty() || pv != cv || stop_requested()) continue;
          runs.push_back(loop(pv, cv, *m, true));
          progress.update(++done);
        }
      }
    }
    progress.finish();
    print(runs);
    nlohmann::json report = machine();
    report["runs"] = runs;
    std::ofstream(o_.out + "/loop.json") << report.dump(2) << "\n";
    std::printf("\nwritten: %s/loop.json (each process's log beside it)\n", o_.out.c_str());
    return stop_requested() ? 130 : 0;
  }

 private:
  int next_domain() { return o_.domain + domains_used_++; }

  // CPU and peak memory of a ping-pong's two processes.
  static nlohmann::json usage(const Ended& pinged, const Ended& ponged) {
    return {{"cpu_percent", {{"ping", pinged.cpu_percent}, {"pong", ponged.cpu_percent}}},
            {"max_rss_kib", {{"ping", pinged.max_rss_kib}, {"pong", ponged.max_rss_kib}}}};
  }

  nlohmann::json raw(const std::string& vendor, const Mode& m) {
    const std::string domain = std::to_string(next_domain());
    const std::string tag = "raw_" + vendor + "_" + m.option;
    const std::string samples = std::to_string(o_.raw_samples), period = std::to_string(m.raw_period_us);
    const Child pong = spawn({raw_pingpong(), vendor, "pong", domain, samples, period}, log(tag + "_pong") + ".log");
    const Child ping = spawn({raw_pingpong(), vendor, "ping", domain, samples, period}, log(tag + "_ping") + ".log");
    const Ended pinged = finish(ping), ponged = finish(pong);
    nlohmann::json r = usage(pinged, ponged);
    r.update({{"kind", "raw"},
            {"vendor", vendor},
            {"mode", m.raw_name},
            {"status", std::max(pinged.status, ponged.status)},
            {"round_trip_us", percentiles_us(numbers(pinged.output, "round trips \\[us\\]: " + kPercentiles))}});
    return r;
  }

  // Cyclone's own ddsperf ping-pong (its KS topic, keep-last 1, reliable) as
  // long as the raw run of the same mode, answering in Cyclone's receive
  // thread (listener: a wake-up less each way than any application thread
  // can do) or on a waitset (as the raw ping-pong and the loop do). It
  // prints, once a second, the percentiles of that second's half round
  // trips: the run's p50, p90 and p99 are twice the median of its seconds',
  // its max twice the largest; a p99.9 over the run it does not give.
  nlohmann::json ddsperf_run(const Mode& m, const std::string& trigger) {
    const std::string domain = std::to_string(next_domain());
    const long rate_hz = m.raw_period_us > 0 ? 1000000 / m.raw_period_us : 0;
    const long seconds = std::max(2L, rate_hz > 0 ? o_.raw_samples / rate_hz : 0L);
    const std::string tag = "ddsperf_" + trigger + "_" + m.option;
    const Child pong = spawn({"ddsperf", "-i", domain, "-D", std::to_string(seconds + 15), "pong", trigger},
                             log(tag + "_pong") + ".log");
    std::vector<std::string> ping{"ddsperf", "-i", domain, "-D", std::to_string(seconds), "-Q", "minmatch:1", "-Q",
                                  "initwait:10", "ping"};
    if (*m.ddsperf_rate != '\0') ping.emplace_back(m.ddsperf_rate);
    ping.insert(ping.end(), {"size", std::to_string(kMeasurementBytes), trigger});
    const Ended pinged = finish(spawn(ping, log(tag + "_ping") + ".log"));
    const Ended ponged = finish(pong, true);
    nlohmann::json r = usage(pinged, ponged);
    r.update({{"kind", "ddsperf"},
            {"trigger", trigger},
            {"vendor", "cyclonedds"},
            {"mode", m.raw_name},
            {"status", pinged.status},
            {"round_trip_us", ddsperf_round_trip_us(pinged.output)}});
    return r;
  }

  nlohmann::json loop(const std::string& plant_vendor, const std::string& controller_vendor, const Mode& m,
                      bool secure) {
    ClosedLoop spec;
    if (secure) {
      spec.plant_args = {"--secure", o_.secure + "/plant"};
      spec.controller_args = {"--secure", o_.secure + "/controller"};
    }
    spec.plant_vendor = plant_vendor;
    spec.controller_vendor = controller_vendor;
    spec.domain = next_domain();
    spec.speed = m.speed;
    spec.seconds = o_.realtime_s;
    spec.lockstep_samples = o_.lockstep_samples;
    spec.log_prefix =
        log("loop_" + plant_vendor + "_" + controller_vendor + "_" + m.option + (secure ? "_secure" : ""));
    nlohmann::json r = run_closed_loop(spec);
    r["kind"] = "loop";
    r["secure"] = secure;
    r["plant"] = plant_vendor;
    r["controller"] = controller_vendor;
    r["mode"] = m.name;
    return r;
  }

  // The raw run of the same vendor and mode, to read a run against.
  static const nlohmann::json* raw_of(const nlohmann::json& runs, const std::string& vendor, const std::string& mode) {
    for (const nlohmann::json& r : runs) {
      if (r["kind"] == "raw" && r["vendor"] == vendor && r["mode"] == mode) return &r;
    }
    return nullptr;
  }

  // A run's median as a ratio to the raw one's, "-" without both.
  static std::string ratio(const nlohmann::json& run, const nlohmann::json* raw) {
    if (raw == nullptr || (*raw)["round_trip_us"].is_null() || run["round_trip_us"].is_null()) return "-";
    char text[16];
    std::snprintf(text, sizeof text, "%.2f",
                  run["round_trip_us"]["p50"].get<double>() / (*raw)["round_trip_us"]["p50"].get<double>());
    return text;
  }

  static std::string cell(const nlohmann::json& percentiles, const char* key) {
    if (percentiles.is_null() || percentiles[key].is_null()) return "-";
    char text[24];
    std::snprintf(text, sizeof text, "%.0f", percentiles[key].get<double>());
    return text;
  }

  void print(const nlohmann::json& runs) const {
    std::printf("\n%-17s %-10s %-12s %9s %9s %9s %9s %9s %7s %7s %7s %9s %11s %11s %9s\n", "plant", "controller",
                "mode", "p50 [us]", "p90", "p99", "p99.9", "max", "x raw", "late", "unansw", "steps/s", "CPU % p/c",
                "RSS MiB p/c", "law [us]");
    for (const nlohmann::json& r : runs) {
      const nlohmann::json& rt = r["round_trip_us"];
      const std::string mode = r["mode"];
      const auto row = [&](const std::string& plant, const std::string& controller, const std::string& x_raw,
                           const std::string& counts, const char* process_a, const char* process_b,
                           const std::string& law) {
        std::printf("%-17s %-10s %-12s %9s %9s %9s %9s %9s %7s %s %5.0f/%-5.0f %5.1f/%-5.1f %9s\n", plant.c_str(),
                    controller.c_str(), mode.c_str(), cell(rt, "p50").c_str(), cell(rt, "p90").c_str(),
                    cell(rt, "p99").c_str(), cell(rt, "p999").c_str(), cell(rt, "max").c_str(), x_raw.c_str(),
                    counts.c_str(), r["cpu_percent"][process_a].get<double>(),
                    r["cpu_percent"][process_b].get<double>(), r["max_rss_kib"][process_a].get<double>() / 1024,
                    r["max_rss_kib"][process_b].get<double>() / 1024, law.c_str());
      };
      char counts[64];
      std::snprintf(counts, sizeof counts, "%7s %7s %9s", "-", "-", "-");
      if (r["kind"] == "raw") {
        row("raw " + r["vendor"].get<std::string>(), "", "1", counts, "ping", "pong", "-");
      } else if (r["kind"] == "ddsperf") {
        // Against the raw ping-pong of the same vendor: is ours as fast as the vendor's own tool?
        row("ddsperf", r["trigger"], ratio(r, raw_of(runs, "cyclonedds", mode)), counts, "ping", "pong", "-");
      } else {
        // Lockstep runs back to back: against the raw back-to-back round trip.
        const nlohmann::json* raw = raw_of(runs, r["plant"], mode == "lockstep" ? "back to back" : mode);
        std::snprintf(counts, sizeof counts, "%7.0f %7.0f %9.0f", r["late"].get<double>(),
                      r["unanswered"].get<double>(), r["steps_per_s"].get<double>());
        char law[16] = "-";
        if (!r["compute_us"].is_null()) std::snprintf(law, sizeof law, "%.2f", r["compute_us"]["p50"].get<double>());
        const std::string plant = r["plant"].get<std::string>() + (r["secure"].get<bool>() ? " secure" : "");
        row(plant, r["controller"], ratio(r, raw), counts, "plant", "controller", law);
      }
    }
  }

  std::string log(const std::string& tag) const { return o_.out + "/" + tag; }

  static std::string raw_pingpong() {
    const char* path = std::getenv("WINDPITCH_RAW_PINGPONG");
    return path != nullptr && *path != '\0' ? path : installed_program("windpitch_raw_pingpong", WINDPITCH_RAW_PINGPONG);
  }

  LoopOptions o_;
  std::vector<const Mode*> modes_;
  int domains_used_ = 0;
};

}  // namespace

int loop_bench_runs(const LoopOptions& o) {
  const auto modes = static_cast<int>(modes_of(o).size()), vendors = static_cast<int>(o.vendors.size());
  const int secured = o.secure.empty() ? 0 : vendors * modes;
  return vendors * modes + (with_cyclone(o) ? 2 * modes : 0) + vendors * vendors * modes + secured;
}

int run_loop_bench(const LoopOptions& o) { return LoopBench(o).run(); }

}  // namespace windpitch::bench
