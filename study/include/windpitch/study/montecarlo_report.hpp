#pragma once
// The Monte-Carlo study's files: every run (runs.csv), the table (table.csv,
// table.json) and the table laid out like the paper's Table 5 with the
// paper's numbers beside ours (table.md).

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "windpitch/study/montecarlo.hpp"

namespace windpitch::study {

struct StudyDescription {
  std::string law, scenario_file, scenario_name;
  bool law_has_constraints = false;  // MNACC: e1, e2 and their bounds (the baselines have none)
  int runs_per_cell = 0;
  std::uint64_t first_seed = 0;
  double duration_s = 0;
  double pm_statistics_from_s = 0;
  unsigned jobs = 0;
  double wall_time_s = 0;
  std::map<int, std::string> law_files;  // per noise set
  bool interrupted = false;              // Ctrl-C: not every run is complete
};

// `results[i]` is the run of `plan[i]`; a run is complete when it simulated
// `samples` samples with every signal finite.
std::string runs_csv(const std::vector<study::StudyRun>& plan, const std::vector<study::RunSummary>& results,
                     std::uint64_t samples);
std::string table_csv(const std::vector<study::StudyRun>& plan, const std::vector<study::RunSummary>& results);
nlohmann::json table_json(const StudyDescription& d, const std::vector<study::StudyRun>& plan,
                          const std::vector<study::RunSummary>& results, std::uint64_t samples);
std::string table_markdown(const StudyDescription& d, const std::vector<study::StudyRun>& plan,
                           const std::vector<study::RunSummary>& results, std::uint64_t samples);

}  // namespace windpitch::study
