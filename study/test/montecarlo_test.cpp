// The Monte-Carlo study's pure parts: its plan, its statistics, its cases and
// the paper's table. (tests/sim/montecarlo_test.py runs a reduced study.)

#include "windpitch/study/montecarlo.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using namespace windpitch::study;

TEST(MonteCarlo, RunRHasTheSameSeedInEveryCellAndCellsComeInThePapersOrder) {
  const auto plan = plan_study({1, 3}, {StudyCase::c1, StudyCase::c2}, 3, 10);
  ASSERT_EQ(plan.size(), 12u);
  EXPECT_EQ(plan[0].noise_set, 1);
  EXPECT_EQ(plan[0].study_case, StudyCase::c1);
  EXPECT_EQ(plan[3].study_case, StudyCase::c2);
  EXPECT_EQ(plan[6].noise_set, 3);
  for (const StudyRun& r : plan) EXPECT_EQ(r.noise_seed, 10u + static_cast<unsigned>(r.run));
}

TEST(MonteCarlo, BestIsTheSmallestAverageTheMeanWorstTheLargest) {
  const BestAverageWorst v = best_average_worst({0.3, 0.1, 0.5});
  EXPECT_DOUBLE_EQ(v.best, 0.1);
  EXPECT_DOUBLE_EQ(v.average, 0.3);
  EXPECT_DOUBLE_EQ(v.worst, 0.5);
  EXPECT_THROW(best_average_worst({}), std::invalid_argument);
}

TEST(MonteCarlo, CaseC1AddsBapcAndTheEfficiencyLossForTheWholeRun) {
  windpitch::plant::Scenario s;
  s.turbine.turbine.drivetrain.efficiency = 0.97;
  apply_study_case(s, StudyCase::c2);
  EXPECT_TRUE(s.faults.empty());
  apply_study_case(s, StudyCase::c1);
  ASSERT_EQ(s.faults.size(), 2u);
  EXPECT_EQ(s.faults[0].kind, windpitch::plant::FaultKind::blade_aero_profile);
  EXPECT_DOUBLE_EQ(s.faults[0].value, 0.9);
  EXPECT_EQ(s.faults[1].kind, windpitch::plant::FaultKind::drivetrain_efficiency);
  EXPECT_DOUBLE_EQ(s.faults[1].value, 0.97 * 0.95);
  for (const auto& f : s.faults) {
    EXPECT_EQ(f.start_s, 0.0);
    EXPECT_TRUE(std::isinf(f.end_s));
  }
  EXPECT_THROW(study_case_from_string("C3"), std::invalid_argument);
}

TEST(MonteCarlo, ThePapersTable5AsPublished) {
  const PaperEntry max_s1_c1 = paper_table5(1, StudyCase::c1, PmStatistic::maximum);
  EXPECT_EQ(max_s1_c1.best, 1.038);
  EXPECT_EQ(max_s1_c1.worst, 1.422);
  EXPECT_EQ(paper_table5(3, StudyCase::c2, PmStatistic::std_dev).worst, 0.234);
  EXPECT_EQ(paper_table5(2, StudyCase::c2, PmStatistic::minimum).best, 2.77e-10);
  const PaperEntry illegible = paper_table5(1, StudyCase::c1, PmStatistic::std_dev);
  EXPECT_EQ(illegible.best, 0.141);
  EXPECT_FALSE(illegible.average.has_value());
  EXPECT_FALSE(paper_table5(0, StudyCase::c1, PmStatistic::mean).best.has_value());  // no Set 0 in the paper
}

}  // namespace
