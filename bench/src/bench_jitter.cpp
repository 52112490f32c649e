// windpitch bench jitter: what --realtime-priority, --lock-memory and --cpu
// buy. In one run, each on the default scheduler and then on SCHED_FIFO with
// memory locked and a CPU of its own: a bare clock_nanosleep loop on absolute
// deadlines (windpitch bench wakeup), Debian's cyclictest (rt-tests) at the
// same period, and the closed loop at 100 Hz (plant and controller in their
// own processes) for each vendor. Wake-up lateness after each deadline
// (the bare loop's, cyclictest's, the plant's), overruns, and the loop's
// round trip, late and unanswered samples.
//
// windpitch bench wakeup: the bare loop alone, its lateness percentiles.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/periodic.hpp"
#include "common/progress.hpp"
#include "common/shutdown.hpp"
#include "windpitch/bench/bench_runs.hpp"
#include "windpitch/bench/bench_process.hpp"
#include "windpitch/latency_histogram.hpp"

namespace windpitch::bench {
using services::Progress;
using services::stop_requested;
using services::PeriodicSchedule;
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// cyclictest's --json histogram (one bucket a microsecond; the cycles beyond
// its last bucket at its max) as our percentiles.
nlohmann::json cyclictest_percentiles(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    const nlohmann::json thread = nlohmann::json::parse(in).at("thread").at("0");
    LatencyHistogram h;
    std::uint64_t counted = 0;
    for (const auto& [us, count] : thread.at("histogram").items()) {
      for (std::uint64_t i = 0; i < count.get<std::uint64_t>(); ++i) h.add(std::stod(us) * 1e-6);
      counted += count.get<std::uint64_t>();
    }
    for (auto i = counted; i < thread.at("cycles").get<std::uint64_t>(); ++i) h.add(thread.at("max").get<double>() * 1e-6);
    const LatencyPercentiles p = h.percentiles();
    return {{"p50", p.p50_s * 1e6}, {"p90", p.p90_s * 1e6}, {"p99", p.p99_s * 1e6}, {"p999", p.p999_s * 1e6},
            {"max", thread.at("max").get<double>()}, {"cycles", thread.at("cycles")}};
  } catch (const std::exception&) {
    return nullptr;
  }
}

class JitterBench {
 public:
  explicit JitterBench(const JitterOptions& o) : o_(o) {}

  int run() {
    fs::create_directories(o_.out);
    use_loopback_configuration();
    const std::size_t total = 4 + 2 * o_.vendors.size();
    Progress progress("bench jitter", total, "runs");
    std::size_t done = 0;
    nlohmann::json runs = nlohmann::json::array();
    for (bool realtime : {false, true}) {
      if (stop_requested()) break;
      runs.push_back(bare_loop(realtime));
      progress.update(++done);
      runs.push_back(cyclictest(realtime));
      progress.update(++done);
    }
    for (const std::string& v : o_.vendors) {
      for (bool realtime : {false, true}) {
        if (stop_requested()) break;
        runs.push_back(loop(v, realtime));
        progress.update(++done);
      }
    }
    progress.finish();
    print(runs);
    nlohmann::json report = machine();
    report["period_us"] = o_.period_us;
    report["runs"] = runs;
    std::ofstream(o_.out + "/jitter.json") << report.dump(2) << "\n";
    std::printf("\nwritten: %s/jitter.json (each process's log beside it)\n", o_.out.c_str());
    return stop_requested() ? 130 : 0;
  }

 private:
  // SCHED_FIFO, memory locked, the given CPU: as windpitch's options.
  std::vector<std::string> realtime_args(int cpu) const {
    return {"--realtime-priority", std::to_string(o_.priority), "--lock-memory", "--cpu", std::to_string(cpu)};
  }

  static const char* setting(bool realtime) { return realtime ? "SCHED_FIFO, locked, pinned" : "default"; }

  nlohmann::json bare_loop(bool realtime) {
    std::vector<std::string> argv{self(), "bench", "wakeup", "--seconds", std::to_string(o_.seconds), "--period-us",
                                  std::to_string(o_.period_us)};
    if (realtime) {
      const auto more = realtime_args(1);
      argv.insert(argv.end(), more.begin(), more.end());
    }
    const Ended e = finish(spawn(argv, log(std::string("bare_loop_") + (realtime ? "realtime" : "default"))));
    const auto overruns = numbers(e.output, R"((\d+) overrun)");
    return {{"kind", "bare loop"},
            {"setting", setting(realtime)},
            {"status", e.status},
            {"wakeup_us", percentiles_us(numbers(e.output, R"(woke after \d+ deadlines by \[us\]: )" + kPercentiles))},
            {"overruns", overruns.empty() ? -1.0 : overruns[0]},
            {"cpu_percent", e.cpu_percent}};
  }

  nlohmann::json cyclictest(bool realtime) {
    const std::string tag = std::string("cyclictest_") + (realtime ? "realtime" : "default");
    const std::string json = o_.out + "/" + tag + ".json";
    std::vector<std::string> argv{"cyclictest", "--quiet", "--default-system", "--interval",
                                  std::to_string(o_.period_us),
                                  "--loops", std::to_string(static_cast<long>(o_.seconds * 1e6 / o_.period_us)),
                                  "--histogram", "20000", "--histfile", o_.out + "/" + tag + "_histogram.txt",
                                  "--json", json};
    if (realtime) {
      argv.insert(argv.end(), {"--priority", std::to_string(o_.priority), "--policy", "fifo", "--mlockall",
                               "--affinity", "1"});
    } else {
      argv.insert(argv.end(), {"--policy", "other"});
    }
    fs::remove(json);
    const Ended e = finish(spawn(argv, log(tag)));
    return {{"kind", "cyclictest"},
            {"setting", setting(realtime)},
            {"status", e.status},
            {"wakeup_us", cyclictest_percentiles(json)},
            {"overruns", nullptr},
            {"cpu_percent", e.cpu_percent}};
  }

  nlohmann::json loop(const std::string& vendor, bool realtime) {
    ClosedLoop spec;
    spec.plant_vendor = spec.controller_vendor = vendor;
    spec.domain = o_.domain + domains_used_++;
    spec.speed = 10000.0 / static_cast<double>(o_.period_us);
    spec.seconds = o_.seconds;
    spec.log_prefix = log(std::string("loop_") + vendor + "_" + (realtime ? "realtime" : "default"));
    if (realtime) {
      spec.plant_args = realtime_args(1);
      spec.controller_args = realtime_args(0);
    }
    nlohmann::json r = run_closed_loop(spec);
    r["kind"] = "loop " + vendor;
    r["setting"] = setting(realtime);
    return r;
  }

  static void print(const nlohmann::json& runs) {
    std::printf("\n%-16s %-27s | %-31s | %8s | %-31s | %6s %6s\n", "run", "setting", "woke after the deadline [us]",
                "overruns", "round trip [us]", "late", "unansw");
    std::printf("%-16s %-27s | %7s %7s %7s %7s | %8s | %7s %7s %7s %7s |\n", "", "", "p50", "p99", "p99.9", "max", "",
                "p50", "p99", "p99.9", "max");
    for (const nlohmann::json& r : runs) {
      const nlohmann::json& w = r["wakeup_us"];
      const std::string overruns = r["overruns"].is_null() ? "-" : std::to_string(r["overruns"].get<long>());
      std::printf("%-16s %-27s | %7.0f %7.0f %7.0f %7.0f | %8s |", r["kind"].get<std::string>().c_str(),
                  r["setting"].get<std::string>().c_str(), at(w, "p50"), at(w, "p99"), at(w, "p999"), at(w, "max"),
                  overruns.c_str());
      if (r.contains("round_trip_us")) {
        const nlohmann::json& rt = r["round_trip_us"];
        std::printf(" %7.0f %7.0f %7.0f %7.0f | %6.0f %6.0f\n", at(rt, "p50"), at(rt, "p99"), at(rt, "p999"),
                    at(rt, "max"), r["late"].get<double>(), r["unanswered"].get<double>());
      } else {
        std::printf(" %7s %7s %7s %7s | %6s %6s\n", "-", "-", "-", "-", "-", "-");
      }
    }
  }

  std::string log(const std::string& tag) const { return o_.out + "/" + tag; }

  JitterOptions o_;
  int domains_used_ = 0;
};

}  // namespace

int run_jitter_bench(const JitterOptions& o) { return JitterBench(o).run(); }

int run_wakeup(const WakeupOptions& o) {
  o.realtime.apply();
  PeriodicSchedule schedule(std::chrono::microseconds(o.period_us));
  LatencyHistogram lateness;
  const auto cycles = static_cast<std::uint64_t>(o.seconds * 1e6 / static_cast<double>(o.period_us));
  for (std::uint64_t k = 0; k < cycles && !stop_requested(); ++k) {
    if (schedule.wait_for_next_cycle()) {
      lateness.add(std::chrono::duration<double>(Clock::now() - schedule.deadline()).count());
    }
  }
  const LatencyPercentiles w = lateness.percentiles();
  std::printf("windpitch bench wakeup: woke after %llu deadlines by [us]: p50 %.1f, p90 %.1f, p99 %.1f, p99.9 %.1f, "
              "max %.1f; %llu overrun(s)\n",
              static_cast<unsigned long long>(w.count), w.p50_s * 1e6, w.p90_s * 1e6, w.p99_s * 1e6, w.p999_s * 1e6,
              w.max_s * 1e6, static_cast<unsigned long long>(schedule.overruns()));
  return stop_requested() ? 130 : 0;
}

}  // namespace windpitch::bench
