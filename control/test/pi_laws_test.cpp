#include "windpitch/control/pi_laws.hpp"

#include <gtest/gtest.h>

#include "windpitch/units.hpp"

namespace {

using namespace windpitch;
using namespace windpitch::control;

ControllerInput at_generator_speed(double wg, double pitch_rad) {
  return {0.0, wg / 95.0, wg, {pitch_rad, pitch_rad, pitch_rad}, 30e3, 4.8e6};
}

TEST(BenchmarkPi, WorksInDegreesAtItsEdgeAndRadiansOutside) {
  BenchmarkPi pi(BenchmarkPiParameters{});
  pi.reset(at_generator_speed(162.0, deg_to_rad(10.0)));  // bumpless: the integrator holds 10 deg
  const ControllerOutput out = pi.step(at_generator_speed(163.0, deg_to_rad(10.0)), 0.01);
  // K_p 4 deg per rad/s of generator speed error, K_i 1 deg per rad: 10 + 4 + 0.01.
  EXPECT_NEAR(rad_to_deg(out.pitch_reference_rad[0]), 14.01, 1e-9);
  EXPECT_FALSE(out.signals.output_saturated);
}

TEST(BenchmarkPi, ItsIntegratorIsHeldInsideThePitchRange) {
  BenchmarkPi pi(BenchmarkPiParameters{});
  pi.reset(at_generator_speed(162.0, 0.0));
  ControllerOutput out;
  for (int i = 0; i < 100000; ++i) out = pi.step(at_generator_speed(200.0, 0.0), 0.01);  // a huge overspeed
  EXPECT_NEAR(rad_to_deg(out.pitch_reference_rad[0]), 90.0, 1e-9);
  EXPECT_NEAR(rad_to_deg(out.signals.integrator_state), 90.0, 1e-9);  // no wind-up past the limit
  out = pi.step(at_generator_speed(162.0 - 1.0, 0.0), 0.01);           // and it comes back at once
  EXPECT_LT(rad_to_deg(out.pitch_reference_rad[0]), 90.0);
}

TEST(GainSchedule, GivesPositiveGainsThatFallAsThePitchRises) {
  const turbine::AeroTable table = turbine::AeroTable::load_csv(WINDPITCH_CONFIG_DIR "/turbine/cq_table.csv");
  const TurbineForSchedule t{57.5, 1.225, 95.0, 55e6, 390.0, 162.0 / 95.0, 3.684e6};
  const auto schedule = gain_schedule(table, t, 1.0, 0.7);
  ASSERT_GE(schedule.size(), 10u);
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    EXPECT_GT(schedule[i].kp_rad_per_rad_s, 0.0);
    EXPECT_GT(schedule[i].ki_rad_per_rad, 0.0);
    if (i > 0) {
      EXPECT_GT(schedule[i].pitch_rad, schedule[i - 1].pitch_rad);  // more wind, more pitch
      EXPECT_LT(schedule[i].ki_rad_per_rad, schedule[i - 1].ki_rad_per_rad);  // |dT/dbeta| grows
    }
  }
  // The 17.84 m/s operating point of benchmark.md lies between the 17 and 18 m/s points.
  EXPECT_LT(schedule[4].pitch_rad, deg_to_rad(11.2));
  EXPECT_GT(schedule[5].pitch_rad, deg_to_rad(11.2));
}

}  // namespace
