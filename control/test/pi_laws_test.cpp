#include "windpitch/control/pi_laws.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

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

// Bumpless transfer: a standby PI, started at another time from another
// pitch, answers every sample beside the owner and is told (the pitch drives'
// echo) what the owner's reference was. From the sample after its first echo
// on, its output is the owner's, to rounding; without the echo it stays
// apart by the integrators' start difference for good.
template <class Law>
double largest_standby_difference(Law owner, Law standby, bool echo, int settle = 0) {
  double largest = 0;
  std::array<double, 3> applied{};
  for (int k = 0; k < 3000; ++k) {
    const double t = 0.01 * k;
    ControllerInput in = at_generator_speed(162.0 + 2.0 * std::sin(0.7 * t) + 0.3 * std::sin(9.1 * t),
                                            deg_to_rad(12.0) + 0.02 * std::sin(1.3 * t));
    in.time_s = t;
    in.has_applied_reference = k > 0;
    in.pitch_reference_applied_rad = applied;
    if (k == 0) owner.reset(in);
    const ControllerOutput o = owner.step(in, 0.01);
    if (k == 500) {
      ControllerInput other = in;
      other.pitch_rad = {deg_to_rad(3.0), deg_to_rad(3.0), deg_to_rad(3.0)};
      standby.reset(other);  // a standby started later, from another pitch
    }
    if (k >= 500) {
      ControllerInput seen = in;
      seen.has_applied_reference = echo && k > 500;
      const ControllerOutput s = standby.step(seen, 0.01);
      if (k > 501 + settle) largest = std::max(largest, std::abs(s.pitch_reference_rad[0] - o.pitch_reference_rad[0]));
    }
    applied = o.pitch_reference_rad;
  }
  return largest;
}

TEST(BenchmarkPi, AStandbyFollowsTheAppliedReferenceWithoutABump) {
  const BenchmarkPi pi(BenchmarkPiParameters{});
  EXPECT_LT(largest_standby_difference(pi, pi, true), 1e-12);
  EXPECT_GT(rad_to_deg(largest_standby_difference(pi, pi, false)), 5.0);  // the integrators' 9 deg apart
}

GainScheduledPi scheduled_pi() {
  const turbine::AeroTable table = turbine::AeroTable::load_csv(WINDPITCH_CONFIG_DIR "/turbine/cq_table.csv");
  const TurbineForSchedule t{57.5, 1.225, 95.0, 55e6, 390.0, 162.0 / 95.0, 3.684e6};
  GainScheduledPiParameters p;
  p.schedule = gain_schedule(table, t, 1.0, 0.7);
  return GainScheduledPi(p);
}

// Its gains are scheduled on its own integrator, so the first back-calculation
// uses the standby's gain, not the owner's: the difference that leaves shrinks
// by |dK_p/dbeta e| per sample (about 1e-2 here), until it is below the 1e-9
// rad at which an echo counts as the law's own (RecentReferences).
TEST(GainScheduledPi, AStandbyFollowsTheAppliedReferenceWithoutABump) {
  const GainScheduledPi pi = scheduled_pi();
  EXPECT_LT(largest_standby_difference(pi, pi, true, 5), 1e-9);
  EXPECT_GT(rad_to_deg(largest_standby_difference(pi, pi, false)), 5.0);
}

// Its own reference, applied late (a command delay), is no reason to track:
// a PI told its own output of two samples before does as one told nothing.
TEST(BenchmarkPi, ItsOwnReferenceAppliedLateChangesNothing) {
  BenchmarkPi told(BenchmarkPiParameters{}), untold(BenchmarkPiParameters{});
  std::array<double, 3> before{}, last{};
  for (int k = 0; k < 1000; ++k) {
    ControllerInput in = at_generator_speed(162.0 + 2.0 * std::sin(0.01 * k), deg_to_rad(12.0));
    if (k == 0) {
      told.reset(in);
      untold.reset(in);
    }
    ControllerInput delayed = in;
    delayed.has_applied_reference = k > 1;
    delayed.pitch_reference_applied_rad = before;
    const ControllerOutput a = told.step(delayed, 0.01), b = untold.step(in, 0.01);
    ASSERT_EQ(a.pitch_reference_rad[0], b.pitch_reference_rad[0]) << k;
    before = last;
    last = a.pitch_reference_rad;
  }
}

}  // namespace
