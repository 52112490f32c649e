// windpitch sim: the plant and a pitch law in one process, no DDS, as fast as
// the machine allows. Writes the time series (CSV) and summary.json.

#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "../common/allocation_watch.hpp"
#include "../common/progress.hpp"
#include "../common/shutdown.hpp"
#include "../common/subcommands.hpp"
#include "windpitch/study/openfast_output.hpp"
#include "run_choices.hpp"
#include "../common/plot_run.hpp"
#include "windpitch/study/run_files.hpp"
#include "windpitch/config_path.hpp"
#include "windpitch/study/closed_loop.hpp"
#include "windpitch/control/law_config.hpp"
#include "windpitch/discon/discon_law.hpp"
#include "windpitch/units.hpp"

namespace windpitch::services {
using study::write_timeseries_header;
using study::write_timeseries_row;
using study::run_summary_json;
using study::write_openfast_header;
using study::write_openfast_row;
namespace {

struct SimOptions {
  std::string scenario = "scenarios/single_fault.yaml";
  LawChoice law;
  std::int64_t seed = -1;
  plant::ScenarioOverrides overrides;
  double duration_s = 0;
  std::string out_dir;
  int every = 1;
  bool plot = false;
  bool openfast_out = false;
  std::string compare_dir;
  study::RunLimits limits;
};

// The run's files as it goes: timeseries.csv with --out, timeseries.out
// (OpenFAST's text layout) with --openfast-out; closed when done.
struct SeriesFiles {
  std::FILE* csv = nullptr;
  std::FILE* openfast = nullptr;
  SeriesFiles(const SimOptions& o, const std::string& title) {
    if (!o.out_dir.empty()) {
      csv = open(o.out_dir + "/timeseries.csv");
      write_timeseries_header(csv);
    }
    if (o.openfast_out) {
      openfast = open(o.out_dir + "/timeseries.out");
      write_openfast_header(openfast, title);
    }
  }
  SeriesFiles(const SeriesFiles&) = delete;
  SeriesFiles& operator=(const SeriesFiles&) = delete;
  ~SeriesFiles() { close(); }
  void write(const study::SampleRecord& r) const {
    if (csv != nullptr) write_timeseries_row(csv, r);
    if (openfast != nullptr) write_openfast_row(openfast, r);
  }
  void close() {
    for (std::FILE** f : {&csv, &openfast}) {
      if (*f != nullptr) std::fclose(*f);
      *f = nullptr;
    }
  }
  static std::FILE* open(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (f == nullptr) throw std::runtime_error("cannot write " + path);
    return f;
  }
};

// summary.json: the run's statistics, what was run, and what a DISCON
// library said along the way (a held sample, a bridge's late command).
nlohmann::json sim_summary(const SimOptions& o, const plant::Scenario& scenario, std::uint64_t seed,
                           const study::RunSummary& s, std::uint64_t samples, double wall_s,
                           const control::PitchLaw& law) {
  nlohmann::json summary = run_summary_json(s, o.limits, scenario.turbine);
  summary.update({{"scenario", scenario.name}, {"law", o.law.label()}, {"single_precision", o.law.single_precision},
                  {"noise_set", scenario.noise_set}, {"noise_seed", seed}, {"completed", s.samples == samples},
                  {"interrupted", s.interrupted}, {"wall_time_s", wall_s}});
  if (const auto* d = dynamic_cast<const discon::DisconLaw*>(&law)) {
    summary["discon_warnings"] = d->warnings();
    summary["discon_last_message"] = d->last_message();
    if (d->warnings() > 0) {
      std::fprintf(stderr, "windpitch sim: the DISCON library warned %llu time(s); the last: %s\n",
                   static_cast<unsigned long long>(d->warnings()), d->last_message());
    }
  }
  return summary;
}

void print_summary_line(const std::string& title, const study::RunSummary& s, double dt, double wall_s) {
  std::printf(
      "%s: PM max %.3f %% mean %.3f %% std %.3f %%, constraint violations %llu (with the law's alpha_1 "
      "%llu, estimated %llu), "
      "peak rotor speed %.4f rad/s, %.0f s in %.1f s%s\n",
      title.c_str(), s.pm_max_percent, s.pm_mean_percent, s.pm_std_percent,
      static_cast<unsigned long long>(s.constraint_violation_samples),
      static_cast<unsigned long long>(s.violation_samples_with_laws_alpha1),
      static_cast<unsigned long long>(s.estimated_constraint_violation_samples), s.peak_rotor_speed_rad_s,
      static_cast<double>(s.samples) * dt, wall_s,
      !s.finite ? " (STOPPED: a signal stopped being finite)" : s.interrupted ? " (INTERRUPTED: not complete)" : "");
}

int run(const SimOptions& o) {
  plant::Scenario scenario = plant::load_scenario(config_file(o.scenario));
  plant::apply_overrides(o.overrides, scenario);
  const std::uint64_t seed = o.seed >= 0 ? static_cast<std::uint64_t>(o.seed) : scenario.noise_seed;
  const std::string law_file = o.law.discon() ? "" : law_file_for(o.law.law, scenario.noise_set, o.law.law_config);
  if (!o.out_dir.empty()) std::filesystem::create_directories(o.out_dir);
  auto law = make_run_law(o.law, law_file, plant::turbine_constants(scenario.turbine),
                          o.out_dir.empty() ? "windpitch-sim" : o.out_dir + "/discon");
  const double dt = scenario.turbine.turbine.sample_time_s;
  const double duration = o.duration_s > 0 ? o.duration_s : scenario.duration_s;
  const auto samples = static_cast<std::uint64_t>(std::llround(duration / dt));
  plant::PlantRuntime plant(scenario, plant::make_wind(scenario, dt), seed);

  SeriesFiles files(o, scenario.name + ", " + o.law.label() + ", noise seed " + std::to_string(seed));
  Progress progress("sim " + scenario.name + " " + o.law.label(), samples);
  const auto started = std::chrono::steady_clock::now();
  AllocationWatch allocations;  // from the 200th sample on: none (tests/alloc; a DISCON library's too)
  const study::RunSummary s = study::run_closed_loop(
      plant, *law, samples, o.limits, [&](const study::SampleRecord& r) {
        if (r.sample == 200) allocations.start(r.sample);
        if (r.sample % static_cast<std::uint64_t>(o.every) == 0) files.write(r);
        if (r.sample % 1000 == 0) progress.update(r.sample);
      },
      [] { return stop_requested(); });
  allocations.report("windpitch sim", s.samples);
  progress.update(s.samples);
  progress.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  files.close();

  const nlohmann::json summary = sim_summary(o, scenario, seed, s, samples, wall, *law);
  if (!o.out_dir.empty()) std::ofstream(o.out_dir + "/summary.json") << summary.dump(2) << "\n";
  print_summary_line(scenario.name + " " + o.law.label() + " seed " + std::to_string(seed), s, dt, wall);
  if (s.interrupted) return 130;  // as a shell reports a command stopped by SIGINT
  if (o.plot && plot_run(o.out_dir, o.compare_dir) != 0) return 6;
  return s.finite && s.samples == samples ? 0 : 4;
}

}  // namespace

void add_sim_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<SimOptions>();
  CLI::App* cmd = app.add_subcommand("sim", "Plant and pitch law in one process, no DDS: time series and summary");
  cmd->add_option("--scenario", o->scenario, "Scenario file (a path, or relative to config/)")->capture_default_str();
  add_law_options(*cmd, o->law);
  cmd->add_option("--seed", o->seed, "Noise seed (default: the scenario's)");
  cmd->add_option("--noise-set", o->overrides.noise_set, "Table 4 noise set 0-3 (default: the scenario's)")
      ->check(CLI::Range(0, 3));
  cmd->add_option("--actuator-fault-model", o->overrides.actuator_fault_model,
                  "paper (eqs. 6, 49 as printed) or benchmark (the benchmark's blend); default: the scenario's")
      ->check(CLI::IsMember({"paper", "benchmark"}));
  add_command_delay_option(*cmd, o->overrides.command_delay_samples);
  cmd->add_option("--duration", o->duration_s, "Simulated seconds (default: the scenario's)");
  CLI::Option* out = cmd->add_option("--out", o->out_dir, "Write DIR/timeseries.csv and DIR/summary.json");
  cmd->add_flag("--openfast-out", o->openfast_out,
                "Also write DIR/timeseries.out in OpenFAST's text output layout (Time, Wind1VelX, RotSpeed, GenSpeed, "
                "BldPitch1-3, GenPwr, GenTq in OpenFAST's units), for tools that read OpenFAST's runs")
      ->needs(out);
  cmd->add_option("--pm-from", o->limits.pm_statistics_from_s,
                  "PM statistics of the summary from this time on [s] (default: the whole run)")
      ->check(CLI::NonNegativeNumber);
  CLI::Option* plot =
      cmd->add_flag("--plot", o->plot, "Also draw the paper's Figures 3 to 9 for the run as DIR/fig*.png")->needs(out);
  cmd->add_option("--compare", o->compare_dir,
                  "With --plot: Figure 10, this run's pitch minus that of the run in this directory")
      ->needs(plot)
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--every", o->every, "Write every Nth sample to the CSV")->check(CLI::Range(1, 100000));
  cmd->callback([o, &exit_code] { exit_code = run(*o); });
}

}  // namespace windpitch::services
