#include "windpitch/study/montecarlo.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace windpitch::study {

const char* to_string(StudyCase c) { return c == StudyCase::c1 ? "C1" : "C2"; }

StudyCase study_case_from_string(const std::string& name) {
  if (name == "C1" || name == "c1") return StudyCase::c1;
  if (name == "C2" || name == "c2") return StudyCase::c2;
  throw std::invalid_argument("unknown case '" + name + "' (C1: with BAPC and the efficiency loss; C2: without)");
}

void apply_study_case(plant::Scenario& scenario, StudyCase c) {
  if (c != StudyCase::c1) return;
  plant::Fault bapc;
  bapc.kind = plant::FaultKind::blade_aero_profile;
  bapc.value = 0.9;  // a 10 % reduction of C_p (and so of C_q)
  plant::Fault efficiency;
  efficiency.kind = plant::FaultKind::drivetrain_efficiency;
  efficiency.value = 0.95 * scenario.turbine.turbine.drivetrain.efficiency;  // a 5 % reduction
  scenario.faults.push_back(bapc);
  scenario.faults.push_back(efficiency);
}

std::vector<StudyRun> plan_study(const std::vector<int>& sets, const std::vector<StudyCase>& cases, int runs,
                                 std::uint64_t first_seed) {
  std::vector<StudyRun> plan;
  for (int set : sets) {
    for (StudyCase c : cases) {
      for (int r = 0; r < runs; ++r) plan.push_back({set, c, r, first_seed + static_cast<std::uint64_t>(r)});
    }
  }
  return plan;
}

const char* to_string(PmStatistic s) {
  switch (s) {
    case PmStatistic::maximum: return "maximum";
    case PmStatistic::minimum: return "minimum";
    case PmStatistic::mean: return "mean";
    case PmStatistic::std_dev: return "standard_deviation";
  }
  return "?";
}

double pm_statistic(const RunSummary& run, PmStatistic s) {
  switch (s) {
    case PmStatistic::maximum: return run.pm_max_percent;
    case PmStatistic::minimum: return run.pm_min_percent;
    case PmStatistic::mean: return run.pm_mean_percent;
    case PmStatistic::std_dev: return run.pm_std_percent;
  }
  return 0;
}

BestAverageWorst best_average_worst(const std::vector<double>& values) {
  if (values.empty()) throw std::invalid_argument("best/average/worst of no runs");
  const auto [low, high] = std::minmax_element(values.begin(), values.end());
  return {*low, std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size()), *high};
}

PaperEntry paper_table5(int noise_set, StudyCase c, PmStatistic s) {
  // Table 5 as published: [set - 1][case][statistic] = {B, A, W}; a negative
  // value marks one the published table does not show legibly.
  static constexpr double kTable[3][2][4][3] = {
      {{{1.038, 1.151, 1.422}, {6.14e-8, 3.73e-4, 0.016}, {0.155, 0.186, 0.277}, {0.141, -1, -1}},
       {{1.142, 1.268, 1.531}, {7.51e-8, 6.14e-6, 2.37e-4}, {0.169, 0.197, 0.334}, {0.158, 0.168, 0.207}}},
      {{{1.033, 1.230, 1.641}, {1.13e-8, 5.53e-4, 0.014}, {0.155, 0.249, 0.576}, {0.144, 0.167, 0.209}},
       {{1.131, 1.359, 1.813}, {2.77e-10, 1.14e-5, 1.48e-4}, {0.117, 0.268, 0.629}, {0.158, 0.182, 0.228}}},
      {{{1.042, 1.419, 2.428}, {7.65e-9, 0.006, 0.349}, {0.155, 0.413, 1.374}, {0.143, 0.182, 0.214}},
       {{1.136, 1.446, 2.482}, {0.21e-8, 2.72e-5, 5.39e-4}, {0.171, 0.353, 1.285}, {0.158, 0.191, 0.234}}}};
  PaperEntry e;
  if (noise_set < 1 || noise_set > 3) return e;
  const double* v = kTable[noise_set - 1][c == StudyCase::c1 ? 0 : 1][static_cast<int>(s)];
  const auto legible = [](double x) { return x >= 0 ? std::optional<double>(x) : std::nullopt; };
  e.best = legible(v[0]);
  e.average = legible(v[1]);
  e.worst = legible(v[2]);
  return e;
}

}  // namespace windpitch::study
