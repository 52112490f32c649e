#include "windpitch/bench/bench_process.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "windpitch/config_path.hpp"

namespace windpitch::bench {

namespace fs = std::filesystem;

const std::string kPercentiles = R"(p50 ([\d.]+), p90 ([\d.]+), p99 ([\d.]+), p99\.9 ([\d.]+), max ([\d.]+))";

namespace {

// A process's peak resident memory [KiB] from /proc; 0 once it has exited.
long high_water_kib(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmHWM:", 0) == 0) return std::atol(line.c_str() + 6);
  }
  return 0;
}

}  // namespace

Child spawn(const std::vector<std::string>& argv, const std::string& log) {
  Child c;
  c.log = log;
  c.started = std::chrono::steady_clock::now();
  try {
    c.process = std::make_unique<services::ChildProcess>(
        argv, services::ChildOptions{services::ChildOptions::Output::file_both, log, {}, true});
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "windpitch bench: %s\n", e.what());
    return c;
  }
  // Until the child has exited (a zombie's status has no VmHWM line).
  std::thread([pid = c.process->pid(), peak = c.peak_rss_kib] {
    for (long kib = 0; (kib = high_water_kib(pid)) > 0; std::this_thread::sleep_for(std::chrono::milliseconds(100))) {
      peak->store(std::max(peak->load(), kib));
    }
  }).detach();
  return c;
}

constexpr std::chrono::seconds kStopGrace{15};

Ended finish(const Child& c, bool stop) {
  Ended e;
  if (!c.process) return e;
  services::ChildProcess& p = *c.process;
  // A child that does not end within kStopGrace of SIGTERM is killed (a
  // Fast DDS writer's deletion has been seen to wait minutes on its
  // heartbeat thread): the run's status says so, the bench goes on.
  if (stop && !p.terminate(kStopGrace)) {
    std::fprintf(stderr, "windpitch bench: %s did not end %lld s after SIGTERM: killed\n", c.log.c_str(),
                 static_cast<long long>(kStopGrace.count()));
  }
  e.status = p.wait();
  const rusage& usage = p.usage();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - c.started).count();
  const double cpu = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                     static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
  e.cpu_percent = 100 * cpu / std::max(wall, 1e-9);
  e.max_rss_kib = c.peak_rss_kib->load();
  std::ifstream in(c.log);
  std::stringstream text;
  text << in.rdbuf();
  e.output = text.str();
  return e;
}

std::vector<double> numbers(const std::string& text, const std::string& pattern) {
  std::smatch m;
  std::vector<double> out;
  if (!std::regex_search(text, m, std::regex(pattern))) return out;
  for (std::size_t i = 1; i < m.size(); ++i) out.push_back(std::stod(m[i].str()));
  return out;
}

nlohmann::json percentiles_us(const std::vector<double>& v) {
  if (v.size() < 5) return nullptr;
  return {{"p50", v[0]}, {"p90", v[1]}, {"p99", v[2]}, {"p999", v[3]}, {"max", v[4]}};
}

double at(const nlohmann::json& percentiles, const char* key) {
  return percentiles.is_null() ? -1.0 : percentiles[key].get<double>();
}

nlohmann::json machine() {
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  std::ifstream in("/proc/meminfo");
  std::string key;
  long kib = 0;
  in >> key >> kib;
  return {{"date", date}, {"cores", std::thread::hardware_concurrency()}, {"memory_kib", kib}};
}

void use_loopback_configuration() {
  ::setenv("CYCLONEDDS_URI", ("file://" + fs::weakly_canonical(config_file("dds/cyclonedds.xml")).string()).c_str(), 0);
  ::setenv("FASTRTPS_DEFAULT_PROFILES_FILE", fs::weakly_canonical(config_file("dds/fastdds.xml")).c_str(), 0);
}

std::string self() { return fs::read_symlink("/proc/self/exe").string(); }

}  // namespace windpitch::bench

namespace windpitch::bench {

RunningLoop start_closed_loop(const ClosedLoop& spec) {
  RunningLoop r{spec, {}, {}, {}};
  const std::string domain = std::to_string(spec.domain), turbines = std::to_string(spec.turbines);
  const std::string exe = self();
  if (spec.monitor) {
    r.monitor = spawn({exe, "monitor", "--dds", spec.plant_vendor, "--domain", domain, "--name", "bench-monitor",
                       "--max-turbines", turbines, "--report", spec.log_prefix + "_monitor.json", "--journal",
                       spec.log_prefix + "_alarms.jsonl", "--no-recover"},
                      spec.log_prefix + "_monitor.log");
  }
  std::vector<std::string> controller{exe, "controller", "--dds", spec.controller_vendor, "--domain", domain,
                                      "--name", "bench-controller-" + std::to_string(spec.first_turbine_id),
                                      "--max-turbines", turbines, "--turbines", turbines, "--first-turbine-id",
                                      std::to_string(spec.first_turbine_id)};
  controller.insert(controller.end(), spec.controller_args.begin(), spec.controller_args.end());
  controller.insert(controller.end(), {"--report", spec.log_prefix + "_controller.json"});
  r.controller = spawn(controller, spec.log_prefix + "_controller.log");
  std::vector<std::string> plant{exe, "plant", "--dds", spec.plant_vendor, "--domain", domain, "--name",
                                 "bench-plant-" + std::to_string(spec.first_turbine_id), "--turbines", turbines,
                                 "--first-turbine-id", std::to_string(spec.first_turbine_id)};
  if (spec.speed == 0) {
    plant.insert(plant.end(), {"--lockstep", "--duration", std::to_string(spec.lockstep_samples / 100.0)});
  } else {
    plant.insert(plant.end(), {"--await-controllers", "--speed", std::to_string(spec.speed), "--duration",
                               std::to_string(spec.seconds * spec.speed)});
  }
  plant.insert(plant.end(), {"--report", spec.log_prefix + "_plant.json"});
  plant.insert(plant.end(), spec.plant_args.begin(), spec.plant_args.end());
  r.plant = spawn(plant, spec.log_prefix + "_plant.log");
  return r;
}

namespace {

// A service's run report (--report); null when it is missing or not JSON.
nlohmann::json read_report(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nullptr;
  }
}

int monitored_turbines(const std::string& report_path) {
  const nlohmann::json report = read_report(report_path);
  return report.is_object() && report.contains("turbines") ? static_cast<int>(report["turbines"].size()) : -1;
}

// {p50, p90, p99, p999, max} of a report's percentiles [us]; null without them.
nlohmann::json report_percentiles(const nlohmann::json& p) {
  if (!p.is_object() || p.value("count", 0) == 0) return nullptr;
  return {{"p50", p["p50"]}, {"p90", p["p90"]}, {"p99", p["p99"]}, {"p999", p["p99.9"]}, {"max", p["max"]}};
}

}  // namespace

nlohmann::json finish_closed_loop(const RunningLoop& running) {
  const ClosedLoop& spec = running.spec;
  const Ended p = finish(running.plant);
  const Ended c = finish(running.controller, true);
  const Ended m = spec.monitor ? finish(running.monitor, true) : Ended{0, 0, 0, {}};
  // The plant's figures from its run report; -1 where it wrote none.
  const nlohmann::json plant = read_report(spec.log_prefix + "_plant.json");
  const bool reported = plant.is_object();
  const nlohmann::json none = nlohmann::json::object();
  const nlohmann::json& all = reported ? plant["all"] : none;
  const double samples = reported ? plant["samples"].get<double>() : 0.0;
  const double loop_s = reported ? plant["loop_s"].get<double>() : 0.0;
  const nlohmann::json controller = read_report(spec.log_prefix + "_controller.json");
  nlohmann::json cpu = {{"plant", p.cpu_percent}, {"controller", c.cpu_percent}};
  nlohmann::json rss = {{"plant", p.max_rss_kib}, {"controller", c.max_rss_kib}};
  if (spec.monitor) {
    cpu["monitor"] = m.cpu_percent;
    rss["monitor"] = m.max_rss_kib;
  }
  return {{"status", std::max({p.status, c.status, m.status})},
          {"turbines", spec.turbines},
          {"round_trip_us", report_percentiles(all.value("round_trip_us", none))},
          {"samples", samples},
          {"steps_per_s", samples / std::max(loop_s, 1e-9)},
          {"late", all.value("late", -1.0)},
          {"unanswered", all.value("samples_without_answer", -1.0)},
          {"late_applied", reported && !plant["turbines"].empty() ? plant["turbines"][0]["late_applied"].get<double>() : -1.0},
          {"overruns", reported ? plant.value("deadline_overruns", 0.0) : 0.0},
          {"wakeup_us", report_percentiles(reported ? plant.value("wakeup_lateness_us", none) : none)},
          {"cpu_percent", cpu},
          {"max_rss_kib", rss},
          {"compute_us", controller.is_object() ? report_percentiles(controller["compute_us"]) : nlohmann::json(nullptr)},
          {"monitored_turbines", spec.monitor ? monitored_turbines(spec.log_prefix + "_monitor.json") : -1}};
}

nlohmann::json run_closed_loop(const ClosedLoop& spec) { return finish_closed_loop(start_closed_loop(spec)); }

}  // namespace windpitch::bench
