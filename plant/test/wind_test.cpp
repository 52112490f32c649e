#include "windpitch/plant/wind.hpp"

#include <gtest/gtest.h>

#include <array>

#include <cmath>
#include <fstream>

namespace {

using namespace windpitch::plant;
constexpr double kPi = 3.14159265358979323846;

TEST(Turbulence, IsReproducedByItsSeedAndChangesWithIt) {
  TurbulenceSettings s;
  const WindSeries a = WindSeries::turbulent(s, 57.5, 200, 0.01);
  const WindSeries b = WindSeries::turbulent(s, 57.5, 200, 0.01);
  s.seed = 2;
  const WindSeries c = WindSeries::turbulent(s, 57.5, 200, 0.01);
  EXPECT_EQ(a.samples(), b.samples());
  EXPECT_NE(a.samples(), c.samples());
}

TEST(Turbulence, VariesAroundItsMeanAndGrowsWithIntensity) {
  TurbulenceSettings s;
  s.mean_m_s = 17.84;
  const WindSeries a = WindSeries::turbulent(s, 57.5, 4000, 0.05);
  EXPECT_NEAR(a.mean(), 17.84, 0.5);
  EXPECT_GT(a.standard_deviation(), 0.3);
  s.turbulence_intensity_percent = 24;
  const WindSeries b = WindSeries::turbulent(s, 57.5, 4000, 0.05);
  EXPECT_NEAR(b.standard_deviation() / a.standard_deviation(), 2.0, 1e-9);  // the filters are linear
}

TEST(WindSeries, RescalesToAnExactMeanAndDeviation) {
  const WindSeries a = WindSeries::turbulent(TurbulenceSettings{}, 57.5, 500, 0.05).rescaled(17.84, 1.94);
  EXPECT_NEAR(a.mean(), 17.84, 1e-9);
  EXPECT_NEAR(a.standard_deviation(), 1.94, 1e-9);
}

TEST(WindSeries, InterpolatesAndHoldsItsEnds) {
  const WindSeries w(0.5, {10.0, 12.0, 11.0});
  EXPECT_DOUBLE_EQ(w.at(-1), 10.0);
  EXPECT_DOUBLE_EQ(w.at(0.25), 11.0);
  EXPECT_DOUBLE_EQ(w.at(0.75), 11.5);
  EXPECT_DOUBLE_EQ(w.at(10), 11.0);
}

TEST(WindSeries, AUserCsvLoadsAndABadOneIsRefusedWithTheLine) {
  const std::string path = ::testing::TempDir() + "/wind.csv";
  std::ofstream(path) << "time_s,wind_m_s\n0,15\n0.1,16\n0.2,17\n";
  const WindSeries w = WindSeries::load_csv(path);
  EXPECT_DOUBLE_EQ(w.sample_time_s(), 0.1);
  EXPECT_DOUBLE_EQ(w.at(0.15), 16.5);
  std::ofstream(path) << "time_s,wind_m_s\n0,15\n0.1,-3\n";
  try {
    WindSeries::load_csv(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("wind.csv:3"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "time_s,wind_m_s\n0,15\n0.1,16\n0.3,17\n";
  EXPECT_THROW(WindSeries::load_csv(path), std::runtime_error);
}

TEST(BladeWind, ShearRaisesTheTopAndTheTowerShadowsTheBottom) {
  RotorWindParameters p;
  EXPECT_GT(blade_wind_m_s(p, 18.0, 0.0), 18.0);
  EXPECT_LT(blade_wind_m_s(p, 18.0, kPi), 18.0 * 0.95);  // about 7 % shadow when the blade passes the tower
  p.tower_shadow = false;
  EXPECT_LT(blade_wind_m_s(p, 18.0, kPi), 18.0);          // shear alone lowers the bottom
  p.shear = false;
  EXPECT_DOUBLE_EQ(blade_wind_m_s(p, 18.0, kPi), 18.0);
}

// The plant's three-blade rotor wind is the one-blade model, blade i at
// psi + 120 i deg, for every azimuth, with and without shear and shadow.
TEST(RotorWind, EqualsTheOneBladeModelAtEveryAzimuth) {
  for (int variant = 0; variant < 4; ++variant) {
    RotorWindParameters p;
    p.shear = (variant & 1) != 0;
    p.tower_shadow = (variant & 2) != 0;
    const RotorWind rotor(p);
    for (int k = -720; k < 3600; ++k) {
      const double psi = k * kPi / 1800 + 1e-7;  // off the shadow's edges at exactly 90 and 270 deg
      const std::array<double, 3> all = rotor.blades_m_s(17.84, psi);
      for (int i = 0; i < 3; ++i) {
        const double one = blade_wind_m_s(p, 17.84, psi + i * 2 * kPi / 3);
        ASSERT_NEAR(all[static_cast<std::size_t>(i)], one, 1e-12 * one) << "variant " << variant << " psi " << psi
                                                                        << " blade " << i;
      }
    }
  }
}

}  // namespace
