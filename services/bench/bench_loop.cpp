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

#include "bench_commands.hpp"


#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../common/progress.hpp"
#include "../common/shutdown.hpp"
#include "bench_process.hpp"

namespace windpitch::services::bench {
namespace {

namespace fs = std::filesystem;

class LoopBench {
 public:
  explicit LoopBench(const LoopOptions& o) : o_(o) {}

  int run() {
    fs::create_directories(o_.out);
    use_loopback_configuration();  // for the raw runs as for the services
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
    nlohmann::json report = machine();
    report["runs"] = runs;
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
    const Child pong = spawn({raw_pingpong(), vendor, "pong", domain, samples, period}, log(tag + "_pong") + ".log");
    const Child ping = spawn({raw_pingpong(), vendor, "ping", domain, samples, period}, log(tag + "_ping") + ".log");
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
    ClosedLoop spec;
    spec.plant_vendor = plant_vendor;
    spec.controller_vendor = controller_vendor;
    spec.domain = next_domain();
    spec.speed = speed;
    spec.seconds = o_.realtime_s;
    spec.lockstep_samples = o_.lockstep_samples;
    spec.log_prefix = log(std::string("loop_") + plant_vendor + "_" + controller_vendor + "_" +
                          (speed == 0 ? "lockstep" : speed == 1 ? "100Hz" : "1kHz"));
    nlohmann::json r = run_closed_loop(spec);
    r["kind"] = "loop";
    r["plant"] = plant_vendor;
    r["controller"] = controller_vendor;
    r["mode"] = mode;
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
      if (r["kind"] == "raw") {
        std::printf("%-10s %-10s %-12s %9.0f %9.0f %9.0f %9.0f %9.0f %7s %7s %7s %9s %5.0f/%-5.0f %5.1f/%-5.1f %9s\n",
                    ("raw " + r["vendor"].get<std::string>()).c_str(), "", r["mode"].get<std::string>().c_str(),
                    at(rt, "p50"), at(rt, "p90"), at(rt, "p99"), at(rt, "p999"), at(rt, "max"), "1", "-", "-", "-",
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
        std::snprintf(ratio, sizeof ratio, "%.2f", at(rt, "p50") / (*raw)["round_trip_us"]["p50"].get<double>());
      }
      char law[16] = "-";
      if (!r["compute_us"].is_null()) std::snprintf(law, sizeof law, "%.2f", r["compute_us"]["p50"].get<double>());
      std::printf("%-10s %-10s %-12s %9.0f %9.0f %9.0f %9.0f %9.0f %7s %7.0f %7.0f %9.0f %5.0f/%-5.0f %5.1f/%-5.1f %9s\n",
                  r["plant"].get<std::string>().c_str(), r["controller"].get<std::string>().c_str(), mode.c_str(),
                  at(rt, "p50"), at(rt, "p90"), at(rt, "p99"), at(rt, "p999"), at(rt, "max"), ratio, r["late"].get<double>(),
                  r["unanswered"].get<double>(), r["steps_per_s"].get<double>(),
                  r["cpu_percent"]["plant"].get<double>(), r["cpu_percent"]["controller"].get<double>(),
                  r["max_rss_kib"]["plant"].get<double>() / 1024, r["max_rss_kib"]["controller"].get<double>() / 1024,
                  law);
    }
  }

  std::string log(const std::string& tag) const { return o_.out + "/" + tag; }

  static std::string raw_pingpong() {
    const char* path = std::getenv("WINDPITCH_RAW_PINGPONG");
    return path != nullptr && *path != '\0' ? path : WINDPITCH_RAW_PINGPONG;
  }

  LoopOptions o_;
  int domains_used_ = 0;
};

}  // namespace

int run_loop_bench(const LoopOptions& o) { return LoopBench(o).run(); }

}  // namespace windpitch::services::bench
