#include "windpitch/turbine/aero_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <vector>

namespace {

using windpitch::turbine::AeroTable;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

AeroTable small_table() {
  // C_q = lambda + 10 * pitch_deg on a 2 x 2 grid: bilinear is exact for it.
  return AeroTable({1.0, 3.0}, {0.0, 10.0 * kDeg}, {1.0, 101.0, 3.0, 103.0});
}

TEST(AeroTable, IsExactOnTheGridAndBilinearBetween) {
  const AeroTable t = small_table();
  EXPECT_DOUBLE_EQ(t.coefficient(1.0, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(t.coefficient(3.0, 10.0 * kDeg), 103.0);
  EXPECT_NEAR(t.coefficient(2.0, 5.0 * kDeg), 52.0, 1e-12);
}

TEST(AeroTable, ExtrapolatesLinearlyOutsideTheGrid) {
  const AeroTable t = small_table();
  EXPECT_NEAR(t.coefficient(5.0, 0.0), 5.0, 1e-12);
  EXPECT_NEAR(t.coefficient(1.0, -2.0 * kDeg), -19.0, 1e-12);
  EXPECT_NEAR(t.coefficient(0.0, 20.0 * kDeg), 200.0, 1e-12);
}

TEST(AeroTable, TheBenchmarkTableLoadsWithItsGrid) {
  const AeroTable t = AeroTable::load_csv(WINDPITCH_CQ_TABLE);
  ASSERT_EQ(t.tip_speed_ratios().size(), 25u);
  ASSERT_EQ(t.pitches_rad().size(), 33u);
  EXPECT_DOUBLE_EQ(t.tip_speed_ratios().front(), 1.0);
  EXPECT_NEAR(t.pitches_rad().back(), 95.0 * kDeg, 1e-12);
  // C_p = lambda C_q peaks at lambda 8, beta 0, where the published C_p table
  // says 0.4554 (benchmark.md). The published C_q table gives 8 x 0.0567 =
  // 0.4536 there: the two tables differ by 0.4 %, more than their rounding.
  EXPECT_DOUBLE_EQ(t.coefficient(8.0, 0.0), 0.0567);
  EXPECT_NEAR(8.0 * t.coefficient(8.0, 0.0) / 0.4554, 1.0, 0.005);
}

TEST(AeroTable, ABadFileIsRefusedWithFileAndLine) {
  const std::string path = ::testing::TempDir() + "/bad_cq.csv";
  std::ofstream(path) << "# comment\nlambda\\beta_deg,0,10\n1.0,0.1,0.2\n2.0,0.1,oops\n";
  try {
    AeroTable::load_csv(path);
    FAIL() << "accepted a table with a non-number";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad_cq.csv:4"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "lambda\\beta_deg,0,10\n1.0,0.1\n";
  EXPECT_THROW(AeroTable::load_csv(path), std::runtime_error);
  EXPECT_THROW(AeroTable::load_csv(path + ".missing"), std::runtime_error);
}

// ROSCO's rotor performance file: its C_q matrix, by the section titles; a
// C_p at the same point is lambda C_q, as the toolbox writes both.
TEST(AeroTable, RoscosPerformanceFileGivesItsTorqueCoefficients) {
  const AeroTable t = AeroTable::load_rosco(WINDPITCH_NREL5MW_TABLE);
  ASSERT_EQ(t.pitches_rad().size(), 36u);  // -5 to 30 deg
  ASSERT_EQ(t.tip_speed_ratios().size(), 26u);  // 2 to 14.5
  EXPECT_NEAR(t.pitches_rad().front(), -5.0 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(t.tip_speed_ratios().back(), 14.5);
  EXPECT_DOUBLE_EQ(t.coefficient(2.0, -5.0 * kDeg), 0.003340);  // the matrix's first value
  // The NREL 5 MW's C_p,max is about 0.48 near lambda 7.5, beta 0 (Jonkman et al. 2009).
  EXPECT_NEAR(7.5 * t.coefficient(7.5, 0.0), 0.48, 0.02);
}

TEST(AeroTable, ABadRoscoFileIsRefusedWithFileAndLine) {
  const std::string path = ::testing::TempDir() + "/bad_cp_ct_cq.txt";
  const std::string head = "# Pitch angle vector (deg)\n0 10\n# TSR vector\n4 8\n# Torque coefficient\n";
  std::ofstream(path) << head << "0.01 0.02\n0.03\n";
  try {
    AeroTable::load_rosco(path);
    FAIL() << "accepted a short row";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad_cp_ct_cq.txt:7"), std::string::npos) << e.what();
  }
  std::ofstream(path) << head << "0.01 0.02\n";
  EXPECT_THROW(AeroTable::load_rosco(path), std::runtime_error);  // a row missing
  std::ofstream(path) << "# Pitch angle vector (deg)\n0 10\n# TSR vector\n4 8\n# Power coefficient\n0 0\n0 0\n";
  EXPECT_THROW(AeroTable::load_rosco(path), std::runtime_error);  // no C_q at all
}

// The indexed grid finds the segment a binary search finds, on the grid's
// points, between them, just beside them and beyond both ends.
TEST(IndexedGrid, FindsTheSegmentABinarySearchFinds) {
  const std::vector<double> points{-2.0, -1.5, -1.0, -0.75, -0.5, -0.25, 0.0, 0.25, 0.5, 1.0, 2.0, 3.0, 5.0, 10.0, 95.0};
  const windpitch::turbine::IndexedGrid grid(points);
  std::vector<double> probes{-1e9, 1e9};
  for (double p : points) {
    for (double d : {0.0, 1e-12, -1e-12, 0.1, -0.1}) probes.push_back(p + d);
    probes.push_back(std::nextafter(p, -1e300));
    probes.push_back(std::nextafter(p, 1e300));
  }
  for (int k = 0; k < 20000; ++k) probes.push_back(-5.0 + k * 0.0051);
  for (double x : probes) {
    const auto upper = std::upper_bound(points.begin() + 1, points.end() - 1, x);
    const auto expected = static_cast<std::size_t>(upper - points.begin()) - 1;
    const auto [i, w] = grid.segment(x);
    ASSERT_EQ(i, expected) << "x = " << x;
    ASSERT_NEAR(w, (x - points[i]) / (points[i + 1] - points[i]), 1e-12 * std::max(1.0, std::abs(w))) << "x = " << x;
  }
}

}  // namespace
