#include "windpitch/study/montecarlo_report.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "windpitch/units.hpp"

namespace windpitch::study {
namespace {

using study::BestAverageWorst;
using study::PmStatistic;
using study::RunSummary;
using study::StudyCase;
using study::StudyRun;

struct Cell {
  int noise_set = 0;
  StudyCase study_case = StudyCase::c1;
  std::vector<std::size_t> runs;  // indices into the plan
};

// The plan's cells in its order (sets outer, cases inner).
std::vector<Cell> cells_of(const std::vector<StudyRun>& plan) {
  std::vector<Cell> cells;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (cells.empty() || cells.back().noise_set != plan[i].noise_set ||
        cells.back().study_case != plan[i].study_case) {
      cells.push_back({plan[i].noise_set, plan[i].study_case, {}});
    }
    cells.back().runs.push_back(i);
  }
  return cells;
}

BestAverageWorst over_cell(const Cell& c, const std::vector<RunSummary>& results, PmStatistic s) {
  std::vector<double> values;
  for (std::size_t i : c.runs) values.push_back(study::pm_statistic(results[i], s));
  return study::best_average_worst(values);
}

struct CellChecks {
  std::size_t runs_with_violations = 0, runs_not_completed = 0;
  std::uint64_t violation_samples = 0, estimated_violation_samples = 0, with_laws_alpha1_samples = 0;
  double worst_peak_rotor_speed_rad_s = 0;
  double worst_peak_after_start_rad_s = 0;  // from the PM statistics' start on
};

CellChecks checks_of(const Cell& c, const std::vector<RunSummary>& results, std::uint64_t samples) {
  CellChecks k;
  for (std::size_t i : c.runs) {
    const RunSummary& r = results[i];
    k.runs_with_violations += r.constraint_violation_samples > 0 ? 1 : 0;
    k.runs_not_completed += r.finite && r.samples == samples ? 0 : 1;
    k.violation_samples += r.constraint_violation_samples;
    k.estimated_violation_samples += r.estimated_constraint_violation_samples;
    k.with_laws_alpha1_samples += r.violation_samples_with_laws_alpha1;
    k.worst_peak_rotor_speed_rad_s = std::max(k.worst_peak_rotor_speed_rad_s, r.peak_rotor_speed_rad_s);
    k.worst_peak_after_start_rad_s = std::max(k.worst_peak_after_start_rad_s, r.peak_rotor_speed_after_start_rad_s);
  }
  return k;
}

// Where a run's samples outside are: "FROM-TO:SAMPLES" per span [s], spaces
// between, "+N unplaced" after the last kept span.
std::string violation_places(const RunSummary& r) {
  std::ostringstream out;
  char span[64];
  for (std::size_t i = 0; i < r.violation_span_count; ++i) {
    const study::ViolationSpan& v = r.violation_spans[i];
    std::snprintf(span, sizeof span, "%s%.2f-%.2f:%llu", i ? " " : "", v.from_s, v.to_s,
                  static_cast<unsigned long long>(v.samples));
    out << span;
  }
  if (r.unplaced_violation_samples > 0) out << " +" << r.unplaced_violation_samples << " unplaced";
  return out.str();
}

std::string exact(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

std::string readable(double x) {
  char b[32];
  std::snprintf(b, sizeof b, x != 0 && std::abs(x) < 1e-3 ? "%.2e" : "%.3f", x);
  return b;
}

std::string paper_value(const std::optional<double>& x) { return x ? readable(*x) : "-"; }

nlohmann::json optional_json(const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(); }

}  // namespace

std::string runs_csv(const std::vector<StudyRun>& plan, const std::vector<RunSummary>& results,
                     std::uint64_t samples) {
  std::ostringstream out;
  out << "noise_set,case,run,noise_seed,pm_max_percent,pm_min_percent,pm_mean_percent,pm_std_percent,"
         "constraint_violation_samples,estimated_constraint_violation_samples,peak_rotor_speed_rad_s,completed,"
         "peak_rotor_speed_after_start_rad_s,pitch_travel_deg,reference_travel_deg,reference_step_median_deg,"
         "reference_step_p99_deg,reference_step_max_deg,samples_outside_at,violation_samples_with_laws_alpha1\n";
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const RunSummary& r = results[i];
    out << plan[i].noise_set << ',' << study::to_string(plan[i].study_case) << ',' << plan[i].run << ','
        << plan[i].noise_seed << ',' << exact(r.pm_max_percent) << ',' << exact(r.pm_min_percent) << ','
        << exact(r.pm_mean_percent) << ',' << exact(r.pm_std_percent) << ',' << r.constraint_violation_samples << ','
        << r.estimated_constraint_violation_samples << ',' << exact(r.peak_rotor_speed_rad_s) << ','
        << (r.finite && r.samples == samples ? "true" : "false") << ','
        << exact(r.peak_rotor_speed_after_start_rad_s) << ',' << exact(rad_to_deg(r.pitch_travel_rad)) << ','
        << exact(rad_to_deg(r.reference_travel_rad)) << ',' << exact(rad_to_deg(r.reference_step_median_rad)) << ','
        << exact(rad_to_deg(r.reference_step_p99_rad)) << ',' << exact(rad_to_deg(r.reference_step_max_rad)) << ','
        << violation_places(r) << ',' << r.violation_samples_with_laws_alpha1 << '\n';
  }
  return out.str();
}

std::string table_csv(const std::vector<StudyRun>& plan, const std::vector<RunSummary>& results) {
  std::ostringstream out;
  out << "noise_set,case,statistic,runs,best,average,worst,paper_best,paper_average,paper_worst\n";
  for (const Cell& c : cells_of(plan)) {
    for (PmStatistic s : study::kPmStatistics) {
      const BestAverageWorst v = over_cell(c, results, s);
      const study::PaperEntry p = study::paper_table5(c.noise_set, c.study_case, s);
      const auto paper = [](const std::optional<double>& x) { return x ? exact(*x) : std::string(); };
      out << c.noise_set << ',' << study::to_string(c.study_case) << ',' << study::to_string(s) << ','
          << c.runs.size() << ',' << exact(v.best) << ',' << exact(v.average) << ',' << exact(v.worst) << ','
          << paper(p.best) << ',' << paper(p.average) << ',' << paper(p.worst) << '\n';
    }
  }
  return out.str();
}

nlohmann::json table_json(const StudyDescription& d, const std::vector<StudyRun>& plan,
                          const std::vector<RunSummary>& results, std::uint64_t samples) {
  nlohmann::json cells = nlohmann::json::array();
  for (const Cell& c : cells_of(plan)) {
    nlohmann::json statistics;
    for (PmStatistic s : study::kPmStatistics) {
      const BestAverageWorst v = over_cell(c, results, s);
      const study::PaperEntry p = study::paper_table5(c.noise_set, c.study_case, s);
      statistics[study::to_string(s)] = {{"best", v.best},
                                           {"average", v.average},
                                           {"worst", v.worst},
                                           {"paper",
                                            {{"best", optional_json(p.best)},
                                             {"average", optional_json(p.average)},
                                             {"worst", optional_json(p.worst)}}}};
    }
    const CellChecks k = checks_of(c, results, samples);
    nlohmann::json cell = {{"noise_set", c.noise_set},
                           {"case", study::to_string(c.study_case)},
                           {"runs", c.runs.size()},
                           {"pm_percent", statistics},
                           {"runs_not_completed", k.runs_not_completed},
                           {"worst_peak_rotor_speed_rad_s", k.worst_peak_rotor_speed_rad_s},
                           {"worst_peak_rotor_speed_after_start_rad_s", k.worst_peak_after_start_rad_s}};
    if (d.law_has_constraints) {
      cell["runs_with_constraint_violations"] = k.runs_with_violations;
      cell["constraint_violation_samples"] = k.violation_samples;
      cell["estimated_constraint_violation_samples"] = k.estimated_violation_samples;
      cell["violation_samples_with_laws_alpha1"] = k.with_laws_alpha1_samples;
    }
    cells.push_back(cell);
  }
  nlohmann::json law_files;
  for (const auto& [set, file] : d.law_files) law_files[std::to_string(set)] = file;
  return {{"law", d.law},
          {"scenario", d.scenario_name},
          {"scenario_file", d.scenario_file},
          {"law_files", law_files},
          {"runs_per_cell", d.runs_per_cell},
          {"first_seed", d.first_seed},
          {"duration_s", d.duration_s},
          {"pm_statistics_from_s", d.pm_statistics_from_s},
          {"jobs", d.jobs},
          {"interrupted", d.interrupted},
          {"wall_time_s", d.wall_time_s},
          {"cells", cells}};
}

std::string table_markdown(const StudyDescription& d, const std::vector<StudyRun>& plan,
                           const std::vector<RunSummary>& results, std::uint64_t samples) {
  const std::vector<Cell> cells = cells_of(plan);
  std::ostringstream out;
  out << "PM [%] of `" << d.law << "`, " << d.runs_per_cell << " runs per row (" << d.scenario_name << ", "
      << d.duration_s << " s, noise seeds " << d.first_seed << " to " << d.first_seed + d.runs_per_cell - 1
      << "; PM from " << d.pm_statistics_from_s
      << " s on); B, A, W: best, average and worst over the runs; the paper's Table 5 in parentheses.\n";
  if (d.interrupted) out << "\nINTERRUPTED (Ctrl-C): only the runs completed are in this table; runs.csv lists all.\n";
  const auto block = [&](PmStatistic first, PmStatistic second, const char* first_name, const char* second_name) {
    out << "\n| Set | Case | " << first_name << " B | " << first_name << " A | " << first_name << " W | "
        << second_name << " B | " << second_name << " A | " << second_name << " W |\n";
    out << "|---|---|---|---|---|---|---|---|\n";
    for (const Cell& c : cells) {
      out << "| Set " << c.noise_set << " | " << study::to_string(c.study_case);
      for (PmStatistic s : {first, second}) {
        const BestAverageWorst v = over_cell(c, results, s);
        const study::PaperEntry p = study::paper_table5(c.noise_set, c.study_case, s);
        out << " | " << readable(v.best) << " (" << paper_value(p.best) << ") | " << readable(v.average) << " ("
            << paper_value(p.average) << ") | " << readable(v.worst) << " (" << paper_value(p.worst) << ")";
      }
      out << " |\n";
    }
  };
  block(PmStatistic::maximum, PmStatistic::minimum, "Max", "Min");
  block(PmStatistic::mean, PmStatistic::std_dev, "Mean", "Std");
  out << "\n| Set | Case | runs | runs outside the constraints | samples outside: true (with the law's alpha_1; estimated) | runs not "
         "completed (a signal not finite) | worst peak rotor speed [rad/s] | from " << d.pm_statistics_from_s
      << " s on [rad/s] |\n"
         "|---|---|---|---|---|---|---|---|\n";
  for (const Cell& c : cells) {
    const CellChecks k = checks_of(c, results, samples);
    char peak[64];
    std::snprintf(peak, sizeof peak, "%.4f | %.4f", k.worst_peak_rotor_speed_rad_s, k.worst_peak_after_start_rad_s);
    out << "| Set " << c.noise_set << " | " << study::to_string(c.study_case) << " | " << c.runs.size() << " | ";
    if (d.law_has_constraints) {
      out << k.runs_with_violations << " | " << k.violation_samples << " (" << k.with_laws_alpha1_samples << "; "
          << k.estimated_violation_samples << ")";
    } else {
      out << "- | - (no constraints in this law)";
    }
    out << " | " << k.runs_not_completed << " | " << peak << " |\n";
  }
  return out.str();
}

}  // namespace windpitch::study
