// windpitch bench farm: the loop at 100 Hz as the farm grows. First as keyed
// instances, N turbines in one plant and one controller process with a
// monitor watching them all (1, 10, 50, 100, 200 by default); then as one
// plant and one controller process per turbine, each pair on a DDS domain of
// its own (as turbines on networks of their own), up to what the machine
// holds. Round-trip percentiles over every command applied, late and
// unanswered samples, CPU (% of one core) and peak memory of each process,
// against the number of turbines. A table on stdout, JSON in --out.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/progress.hpp"
#include "common/shutdown.hpp"
#include "windpitch/bench/bench_runs.hpp"
#include "windpitch/bench/bench_process.hpp"

namespace windpitch::bench {
using services::Progress;
using services::stop_requested;
namespace {

namespace fs = std::filesystem;

class FarmBench {
 public:
  explicit FarmBench(const FarmOptions& o) : o_(o) {}

  int run() {
    fs::create_directories(o_.out);
    use_loopback_configuration();
    Progress progress("bench farm", o_.turbines.size() + o_.processes.size(), "runs");
    std::size_t done = 0;
    nlohmann::json runs = nlohmann::json::array();
    for (std::uint32_t n : o_.turbines) {
      if (stop_requested()) break;
      runs.push_back(keyed(n));
      progress.update(++done);
    }
    for (std::uint32_t n : o_.processes) {
      if (stop_requested()) break;
      runs.push_back(process_per_turbine(n));
      progress.update(++done);
    }
    progress.finish();
    print(runs);
    nlohmann::json report = machine();
    report["vendor"] = o_.vendor;
    report["runs"] = runs;
    std::ofstream(o_.out + "/farm.json") << report.dump(2) << "\n";
    std::printf("\nwritten: %s/farm.json (each process's log beside it)\n", o_.out.c_str());
    return stop_requested() ? 130 : 0;
  }

 private:
  ClosedLoop pair(std::uint32_t turbines, std::uint32_t first, int domain, const std::string& tag) const {
    ClosedLoop spec;
    spec.plant_vendor = spec.controller_vendor = o_.vendor;
    spec.domain = domain;
    spec.seconds = o_.seconds;
    spec.turbines = turbines;
    spec.first_turbine_id = first;
    spec.log_prefix = o_.out + "/" + tag;
    spec.plant_args = spec.controller_args = {"--batch-writes"};
    if (o_.priority > 0) {
      for (auto* args : {&spec.plant_args, &spec.controller_args}) {
        args->insert(args->end(), {"--realtime-priority", std::to_string(o_.priority), "--lock-memory"});
      }
    }
    return spec;
  }

  nlohmann::json keyed(std::uint32_t n) const {
    ClosedLoop spec = pair(n, 1, o_.domain, "keyed_" + std::to_string(n));
    spec.monitor = true;
    nlohmann::json r = run_closed_loop(spec);
    r["kind"] = "keyed";
    r["processes"] = 3;
    return r;
  }

  // n pairs at once; their figures summed (counts, CPU, memory) or taken at
  // the worst pair (the tails) or the median pair (the median).
  nlohmann::json process_per_turbine(std::uint32_t n) const {
    std::vector<RunningLoop> running;
    for (std::uint32_t i = 0; i < n; ++i) {
      running.push_back(start_closed_loop(
          pair(1, i + 1, o_.domain + static_cast<int>(i), "pairs_" + std::to_string(n) + "_" + std::to_string(i + 1))));
    }
    std::vector<nlohmann::json> pairs;
    for (const RunningLoop& r : running) pairs.push_back(finish_closed_loop(r));
    nlohmann::json sum = {{"kind", "process per turbine"}, {"turbines", n}, {"processes", 2 * n}};
    int status = 0;
    double late = 0, unanswered = 0, samples = 0, cpu_plant = 0, cpu_controller = 0, rss_plant = 0, rss_controller = 0;
    std::vector<double> p50;
    nlohmann::json worst = {{"p50", 0.0}, {"p90", 0.0}, {"p99", 0.0}, {"p999", 0.0}, {"max", 0.0}};
    for (const nlohmann::json& p : pairs) {
      status = std::max(status, p["status"].get<int>());
      late += p["late"].get<double>();
      unanswered += p["unanswered"].get<double>();
      samples += p["samples"].get<double>();
      cpu_plant += p["cpu_percent"]["plant"].get<double>();
      cpu_controller += p["cpu_percent"]["controller"].get<double>();
      rss_plant += p["max_rss_kib"]["plant"].get<double>();
      rss_controller += p["max_rss_kib"]["controller"].get<double>();
      if (p["round_trip_us"].is_null()) {
        status = std::max(status, 1);
        continue;
      }
      p50.push_back(p["round_trip_us"]["p50"].get<double>());
      for (const char* k : {"p90", "p99", "p999", "max"}) {
        worst[k] = std::max(worst[k].get<double>(), p["round_trip_us"][k].get<double>());
      }
    }
    if (!p50.empty()) {
      std::nth_element(p50.begin(), p50.begin() + static_cast<long>(p50.size() / 2), p50.end());
      worst["p50"] = p50[p50.size() / 2];
    }
    sum["status"] = status;
    sum["round_trip_us"] = p50.empty() ? nlohmann::json(nullptr) : worst;
    sum["late"] = late;
    sum["unanswered"] = unanswered;
    sum["samples"] = samples / std::max<std::uint32_t>(n, 1);
    sum["cpu_percent"] = {{"plant", cpu_plant}, {"controller", cpu_controller}};
    sum["max_rss_kib"] = {{"plant", rss_plant}, {"controller", rss_controller}};
    sum["monitored_turbines"] = -1;
    sum["pairs"] = pairs;
    return sum;
  }

  static void print(const nlohmann::json& runs) {
    std::printf("\n%-20s %8s %9s %9s %9s %9s %9s %7s %7s %15s %17s %9s\n", "layout", "turbines", "p50 [us]", "p90",
                "p99", "p99.9", "max", "late", "unansw", "CPU % p/c/m", "RSS MiB p/c/m", "monitored");
    for (const nlohmann::json& r : runs) {
      const nlohmann::json& rt = r["round_trip_us"];
      const nlohmann::json& cpu = r["cpu_percent"];
      const nlohmann::json& rss = r["max_rss_kib"];
      auto of = [](const nlohmann::json& j, const char* k) { return j.contains(k) ? j[k].get<double>() : 0.0; };
      std::printf("%-20s %8u %9.0f %9.0f %9.0f %9.0f %9.0f %7.0f %7.0f %5.0f/%4.0f/%4.0f %6.1f/%5.1f/%4.1f %9d\n",
                  r["kind"].get<std::string>().c_str(), r["turbines"].get<unsigned>(), at(rt, "p50"), at(rt, "p90"),
                  at(rt, "p99"), at(rt, "p999"), at(rt, "max"), r["late"].get<double>(),
                  r["unanswered"].get<double>(), of(cpu, "plant"), of(cpu, "controller"), of(cpu, "monitor"),
                  of(rss, "plant") / 1024, of(rss, "controller") / 1024, of(rss, "monitor") / 1024,
                  r["monitored_turbines"].get<int>());
    }
  }

  FarmOptions o_;
};

}  // namespace

int run_farm_bench(const FarmOptions& o) { return FarmBench(o).run(); }

}  // namespace windpitch::bench
