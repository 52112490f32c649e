#pragma once
// The paper's Monte-Carlo study (Section 8, Table 5): for each noise set and
// case, runs of one scenario that differ only in their noise seed, and the
// best, average and worst over the runs of each run's PM maximum, minimum,
// mean and standard deviation. Pure: the runs themselves are
// run_closed_loop's; the service spreads them over threads and writes files.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "windpitch/study/closed_loop.hpp"
#include "windpitch/plant/setup.hpp"

namespace windpitch::study {

// C1: with the 10 % BAPC and the 5 % drive-train efficiency loss for the whole
// run; C2: without (Section 8).
enum class StudyCase { c1, c2 };
const char* to_string(StudyCase c);
StudyCase study_case_from_string(const std::string& name);  // "C1" or "C2"; throws std::invalid_argument

// Adds the case's faults to a scenario (C1: C_q x 0.9 and eta_dt x 0.95 from
// t = 0 to the end).
void apply_study_case(plant::Scenario& scenario, StudyCase c);

struct StudyRun {
  int noise_set = 1;
  StudyCase study_case = StudyCase::c1;
  int run = 0;                // 0-based within its cell
  std::uint64_t noise_seed = 0;
};

// The runs of a study, cell by cell (sets outer, cases inner); run r of every
// cell has noise seed first_seed + r, so cells differ only in set and case.
std::vector<StudyRun> plan_study(const std::vector<int>& sets, const std::vector<StudyCase>& cases, int runs,
                                 std::uint64_t first_seed);

// The four PM statistics of Table 5, in the paper's order.
enum class PmStatistic { maximum, minimum, mean, std_dev };
inline constexpr std::array<PmStatistic, 4> kPmStatistics = {PmStatistic::maximum, PmStatistic::minimum,
                                                             PmStatistic::mean, PmStatistic::std_dev};
const char* to_string(PmStatistic s);
double pm_statistic(const RunSummary& run, PmStatistic s);

// Best (smallest), average and worst (largest) of one statistic over a cell's
// runs [%].
struct BestAverageWorst {
  double best = 0, average = 0, worst = 0;
};
BestAverageWorst best_average_worst(const std::vector<double>& values);

// The paper's Table 5 entry [%]; nullopt where the published table has no
// legible value (Set 1, C1: the standard deviation's average and worst).
struct PaperEntry {
  std::optional<double> best, average, worst;
};
PaperEntry paper_table5(int noise_set, StudyCase c, PmStatistic s);

}  // namespace windpitch::study
