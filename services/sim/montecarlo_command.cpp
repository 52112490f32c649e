// windpitch montecarlo: the paper's Table 5. Every run of the study is a
// `windpitch sim` of the single-fault scenario with its own noise seed; the
// runs are spread over threads, and the table is written as CSV, JSON and
// Markdown beside the paper's numbers.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "../common/progress.hpp"
#include "../common/shutdown.hpp"
#include "../common/subcommands.hpp"
#include "windpitch/study/montecarlo_report.hpp"
#include "run_choices.hpp"
#include "windpitch/study/run_files.hpp"
#include "windpitch/config_path.hpp"
#include "windpitch/control/law_config.hpp"
#include "windpitch/study/parallel_runs.hpp"

namespace windpitch::services {
using study::write_timeseries_header;
using study::write_timeseries_row;
using study::StudyDescription;
using study::runs_csv;
using study::table_csv;
using study::table_json;
using study::table_markdown;
namespace {

struct MonteCarloOptions {
  LawChoice law;  // its law_config is one file for every set; default: law_file_for
  std::string scenario = "scenarios/single_fault.yaml";
  plant::ScenarioOverrides overrides;  // its noise set is each run's
  std::vector<int> sets{1, 2, 3};
  std::vector<std::string> cases{"C1", "C2"};
  int runs = 100;
  std::uint64_t first_seed = 1;
  unsigned jobs = 0;  // 0: every core
  double duration_s = 0;
  std::string out_dir;
  bool keep_series = false;
  // PM statistics from 10 s on: the paper's x(0) has PM(0) = 8.07 %, above
  // every maximum of its Table 5 (docs/mnacc.md).
  study::RunLimits limits{1.736, 10.0};
};

std::string run_name(const std::string& prefix, const study::StudyRun& r) {
  char name[64];
  std::snprintf(name, sizeof name, "set%d_%s_run%03d", r.noise_set, study::to_string(r.study_case), r.run);
  return prefix + name;
}
std::string series_path(const std::string& dir, const study::StudyRun& r) {
  return run_name(dir + "/series/", r) + ".csv";
}

// One run of the study: the closed loop of `windpitch sim`, optionally with
// its time series.
study::RunSummary run_one(const MonteCarloOptions& o, const plant::Scenario& base,
                            const std::shared_ptr<const plant::WindSeries>& wind, const std::string& law_file,
                            std::uint64_t samples, const study::StudyRun& r) {
  plant::Scenario s = base;
  s.noise_set = r.noise_set;
  study::apply_study_case(s, r.study_case);
  plant::PlantRuntime plant(s, wind, r.noise_seed);
  auto law = make_run_law(o.law, law_file, plant::turbine_constants(s.turbine), run_name(o.out_dir + "/discon/", r));
  std::FILE* csv = nullptr;
  if (o.keep_series) {
    csv = std::fopen(series_path(o.out_dir, r).c_str(), "w");
    if (csv == nullptr) throw std::runtime_error("cannot write " + series_path(o.out_dir, r));
    write_timeseries_header(csv);
  }
  bool written = true;
  const study::RunSummary summary =
      study::run_closed_loop(
          plant, *law, samples, o.limits,
          [&](const study::SampleRecord& x) {
            if (csv != nullptr) written = write_timeseries_row(csv, x) && written;
          },
          [] { return stop_requested(); });
  if (csv != nullptr && (std::fclose(csv) != 0 || !written)) {
    throw std::runtime_error("writing " + series_path(o.out_dir, r) + " failed");
  }
  return summary;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  if (!f.flush()) throw std::runtime_error("cannot write " + path);
}

// Every law file is read once, before the study starts, so that a mistake
// stops it there; the file of each noise set.
std::map<int, std::string> read_law_files(const MonteCarloOptions& o, const plant::Scenario& base) {
  std::map<int, std::string> law_files;
  for (int set : o.sets) {
    law_files[set] = o.law.discon() ? o.law.discon_infile : law_file_for(o.law.law, set, o.law.law_config);
    make_run_law(o.law, law_files[set], plant::turbine_constants(base.turbine), o.out_dir + "/discon/check");
  }
  return law_files;
}

// runs.csv of every run, and Table 5 of those that completed (all, unless
// interrupted) as CSV, JSON and Markdown; returns the Markdown.
std::string write_reports(const std::string& dir, const StudyDescription& d, const std::vector<study::StudyRun>& plan,
                          const std::vector<study::RunSummary>& results, std::uint64_t samples) {
  write_file(dir + "/runs.csv", runs_csv(plan, results, samples));
  std::vector<study::StudyRun> table_plan;
  std::vector<study::RunSummary> table_results;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (d.interrupted && results[i].samples != samples) continue;
    table_plan.push_back(plan[i]);
    table_results.push_back(results[i]);
  }
  write_file(dir + "/table.csv", table_csv(table_plan, table_results));
  write_file(dir + "/table.json", table_json(d, table_plan, table_results, samples).dump(2) + "\n");
  const std::string markdown = table_markdown(d, table_plan, table_results, samples);
  write_file(dir + "/table.md", markdown);
  return markdown;
}

int run(const MonteCarloOptions& o) {
  std::vector<study::StudyCase> cases;
  for (const std::string& c : o.cases) cases.push_back(study::study_case_from_string(c));
  const plant::Scenario base = [&] {
    plant::Scenario s = plant::load_scenario(config_file(o.scenario));
    plant::apply_overrides(o.overrides, s);
    return s;
  }();
  const std::map<int, std::string> law_files = read_law_files(o, base);
  const double dt = base.turbine.turbine.sample_time_s;
  const double duration = o.duration_s > 0 ? o.duration_s : base.duration_s;
  const auto samples = static_cast<std::uint64_t>(std::llround(duration / dt));
  const auto wind = plant::make_wind(base, dt);  // the same wind for every run: only the noise differs
  const std::vector<study::StudyRun> plan = study::plan_study(o.sets, cases, o.runs, o.first_seed);

  std::filesystem::create_directories(o.out_dir);
  if (o.law.discon()) std::filesystem::create_directories(o.out_dir + "/discon");
  if (o.keep_series) std::filesystem::create_directories(o.out_dir + "/series");
  std::vector<study::RunSummary> results(plan.size());
  const auto started = std::chrono::steady_clock::now();
  // Runs never started (Ctrl-C) are written as not completed, with 0 samples.
  Progress progress("montecarlo " + o.law.label(), plan.size(), "runs");
  const unsigned jobs = std::max(1u, std::min<unsigned>(o.jobs ? o.jobs : std::thread::hardware_concurrency(),
                                                        static_cast<unsigned>(plan.size())));
  study::ParallelRuns runs;
  runs.count = plan.size();
  runs.jobs = jobs;
  runs.run = [&](std::size_t i) {
    results[i] = run_one(o, base, wind, law_files.at(plan[i].noise_set), samples, plan[i]);
  };
  runs.stop = [] { return stop_requested(); };
  runs.progress = [&](std::size_t done) { progress.update(done); };
  const std::size_t done = study::run_in_parallel(runs);
  const bool interrupted = stop_requested();
  progress.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  StudyDescription d;
  d.law = o.law.label();
  d.scenario_file = o.scenario;
  d.scenario_name = base.name;
  d.law_has_constraints = !o.law.discon() && o.law.law.rfind("mnacc", 0) == 0;
  d.runs_per_cell = o.runs;
  d.first_seed = o.first_seed;
  d.duration_s = duration;
  d.pm_statistics_from_s = o.limits.pm_statistics_from_s;
  d.jobs = jobs;
  d.wall_time_s = wall;
  d.law_files = law_files;
  d.interrupted = interrupted;
  const std::string markdown = write_reports(o.out_dir, d, plan, results, samples);
  std::fputs(markdown.c_str(), stdout);
  std::printf("\n%zu runs in %.0f s on %u threads; %s/{runs.csv,table.csv,table.json,table.md}%s\n",
              done, wall, jobs, o.out_dir.c_str(),
              interrupted ? " (INTERRUPTED: the runs not completed are marked so)" : "");
  if (interrupted) return 130;
  const bool all_completed = std::all_of(results.begin(), results.end(), [&](const study::RunSummary& s) {
    return s.finite && s.samples == samples;
  });
  return all_completed ? 0 : 4;
}

}  // namespace

void add_montecarlo_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<MonteCarloOptions>();
  CLI::App* cmd = app.add_subcommand(
      "montecarlo", "The paper's Table 5: runs of a scenario with their own noise seeds, per noise set and case");
  add_law_options(*cmd, o->law);
  cmd->add_option("--scenario", o->scenario, "Scenario file (a path, or relative to config/)")->capture_default_str();
  cmd->add_option("--actuator-fault-model", o->overrides.actuator_fault_model, "paper or benchmark (default: the scenario's)")
      ->check(CLI::IsMember({"paper", "benchmark"}));
  add_command_delay_option(*cmd, o->overrides.command_delay_samples);
  cmd->add_option("--runs", o->runs, "Runs per set and case")->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->add_option("--sets", o->sets, "Table 4 noise sets")
      ->check(CLI::Range(0, 3))
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--cases", o->cases, "C1 (BAPC and efficiency loss), C2 (without)")
      ->check(CLI::IsMember({"C1", "C2"}))
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--first-seed", o->first_seed, "Noise seed of run 0; run r has first-seed + r")
      ->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "Threads (default: every core)");
  cmd->add_option("--duration", o->duration_s, "Simulated seconds per run (default: the scenario's)");
  cmd->add_option("--pm-from", o->limits.pm_statistics_from_s, "PM statistics from this time on [s]")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--out", o->out_dir, "Directory for runs.csv, table.csv, table.json, table.md")->required();
  cmd->add_flag("--keep-series", o->keep_series, "Also write every run's time series to OUT/series/");
  cmd->callback([o, &exit_code] { exit_code = run(*o); });
}

}  // namespace windpitch::services
