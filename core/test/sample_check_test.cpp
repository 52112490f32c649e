#include "windpitch/sample_check.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "windpitch/units.hpp"

namespace {

using namespace windpitch;

turbine::TurbineConstants benchmark() {
  turbine::TurbineConstants t;
  t.min_pitch_rad = deg_to_rad(-2);
  t.max_pitch_rad = deg_to_rad(90);
  return t;
}

TEST(PhysicalRanges, HoldTheNominalStateAndNotTheAbsurd) {
  const turbine::PhysicalRanges r = turbine::physical_ranges(benchmark());
  EXPECT_TRUE(r.rotor_speed_rad_s.contains(162.0 / 95.0));
  EXPECT_TRUE(r.rotor_speed_rad_s.contains(0.0));
  EXPECT_FALSE(r.rotor_speed_rad_s.contains(10.0));
  EXPECT_TRUE(r.generator_speed_rad_s.contains(162.0));
  EXPECT_TRUE(r.generator_torque_nm.contains(30.2e3));
  EXPECT_TRUE(r.electrical_power_w.contains(4.8e6));
  EXPECT_FALSE(r.electrical_power_w.contains(1e300));
  EXPECT_TRUE(r.pitch_rad.contains(deg_to_rad(-2.5)));  // noise around the lower stop
  EXPECT_FALSE(r.pitch_rad.contains(deg_to_rad(120)));
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {
    EXPECT_FALSE(r.rotor_speed_rad_s.contains(bad));
    EXPECT_FALSE(r.wind_speed_m_s.contains(bad));
  }
}

TEST(SampleCheck, KeepsTheFirstReasonAndSaysIt) {
  const turbine::ValueRange speed{0, 5};
  const double pitch[3] = {0.1, std::nan(""), 1e300};
  SampleCheck c;
  c.within("rotor_speed_rad_s", 1.7, speed).each_within("pitch_rad", pitch, 3, {-1, 2}).within("power_w", -1, {0, 1});
  ASSERT_FALSE(c.ok());
  char text[96];
  EXPECT_EQ(std::string(c.describe(text, sizeof text)), "pitch_rad[1] = nan, not in [-1, 2]");

  SampleCheck fine;
  fine.within("rotor_speed_rad_s", 1.7, speed).require(true, "never");
  EXPECT_TRUE(fine.ok());
  EXPECT_EQ(std::string(fine.describe(text, sizeof text)), "");

  SampleCheck reason;
  reason.within("rotor_speed_rad_s", 1.7, speed).require(false, "sequence went backwards");
  EXPECT_EQ(std::string(reason.describe(text, sizeof text)), "sequence went backwards");
}

TEST(SequenceTracker, MovesForwardRepeatsAndRefusesToGoBack) {
  SequenceTracker t;
  EXPECT_EQ(t.observe(500), SequenceVerdict::next);  // the first, whatever its number
  EXPECT_EQ(t.observe(501), SequenceVerdict::next);
  EXPECT_EQ(t.observe(501), SequenceVerdict::repeat);
  EXPECT_EQ(t.observe(590), SequenceVerdict::next);  // a jump forward: samples skipped
  EXPECT_EQ(t.observe(0), SequenceVerdict::backwards);
  EXPECT_EQ(t.last(), 590u);                          // a rejected number is not kept
  EXPECT_EQ(t.observe(1000000), SequenceVerdict::unconfirmed_jump);  // one corrupt number
  EXPECT_EQ(t.observe(591), SequenceVerdict::next);                  // does not make the rest old
  EXPECT_EQ(t.observe(900), SequenceVerdict::unconfirmed_jump);      // a real jump (a paused reader)
  EXPECT_EQ(t.observe(901), SequenceVerdict::next);                  // is confirmed by the next sample
  EXPECT_EQ(t.last(), 901u);
  t.reset();
  EXPECT_EQ(t.observe(0), SequenceVerdict::next);     // a new writer followed
}

TEST(WriterFollower, FollowsOneWriterUntilItFallsSilent) {
  using namespace std::chrono_literals;
  WriterFollower f(500ms);
  const WriterFollower::Clock::time_point t0{};
  EXPECT_EQ(f.observe(7, t0 + 1s), FollowVerdict::adopted);
  EXPECT_EQ(f.observe(7, t0 + 1010ms), FollowVerdict::followed);
  EXPECT_FALSE(f.follows(9, t0 + 1020ms));
  EXPECT_EQ(f.observe(9, t0 + 1020ms), FollowVerdict::other);  // a second writer of the same key
  EXPECT_EQ(f.observe(7, t0 + 1400ms), FollowVerdict::followed);
  EXPECT_EQ(f.observe(9, t0 + 1800ms), FollowVerdict::other);  // 400 ms of silence: still followed
  EXPECT_EQ(f.observe(9, t0 + 1901ms), FollowVerdict::adopted);  // 501 ms: the other is followed now
  EXPECT_EQ(f.observe(7, t0 + 1910ms), FollowVerdict::other);
  EXPECT_EQ(f.followed(), 9u);
}

}  // namespace
