// GuardedLaw: a bad input never reaches the law, and a law's state never
// becomes non-finite. Each law runs twice, one copy behind the guard fed the
// bad samples in between: the outputs after them must be identical, bit for
// bit, to those of the copy that never saw them.

#include "windpitch/control/guarded_law.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "windpitch/config_path.hpp"
#include "windpitch/control/law_config.hpp"
#include "windpitch/turbine/physical_ranges.hpp"

namespace {

using namespace windpitch;
using namespace windpitch::control;

constexpr double kDt = 0.01;
constexpr double kInf = std::numeric_limits<double>::infinity();

turbine::TurbineConstants benchmark() {
  turbine::TurbineConstants t;
  t.actuator_natural_frequency_rad_s = 11.11;
  t.actuator_damping_ratio = 0.6;
  t.max_pitch_rate_rad_s = deg_to_rad(8);
  t.min_pitch_rad = deg_to_rad(-2);
  t.max_pitch_rad = deg_to_rad(90);
  t.sample_time_s = kDt;
  t.aero = std::make_shared<turbine::AeroTable>(
      turbine::AeroTable::load_csv(WINDPITCH_CONFIG_DIR "/turbine/cq_table.csv"));
  return t;
}

// A plausible full-load sample k: the rotor a little fast and slowing.
ControllerInput good(int k) {
  const double w = 1.712 - 0.00002 * k;
  return {k * kDt, w, 95 * w, {0.15, 0.15, 0.15}, 30234, 4.8e6, true, {0.15, 0.15, 0.15}};
}

// Bad inputs at sample k, each with one field (or the time) wrong.
std::vector<ControllerInput> bad_inputs(int k) {
  std::vector<ControllerInput> bad;
  for (double v : {std::nan(""), kInf, -kInf, 1e300}) {
    ControllerInput speed = good(k), pitch = good(k), power = good(k), torque = good(k), applied = good(k);
    speed.rotor_speed_rad_s = v;
    pitch.pitch_rad[1] = v;
    power.electrical_power_w = v;
    torque.generator_torque_nm = v;
    applied.pitch_reference_applied_rad[2] = v;
    bad.insert(bad.end(), {speed, pitch, power, torque, applied});
  }
  ControllerInput backwards = good(k);
  backwards.time_s = (k - 50) * kDt;  // an old sample replayed
  ControllerInput same_time = good(k - 1);
  ControllerInput far_ahead = good(k);
  far_ahead.time_s += 1000;  // 1000 s ahead, once
  bad.insert(bad.end(), {backwards, same_time, far_ahead});
  return bad;
}

class EveryLaw : public ::testing::TestWithParam<const char*> {};

TEST_P(EveryLaw, NoBadInputChangesItsState) {
  const turbine::TurbineConstants t = benchmark();
  const std::string file = config_file(default_law_file(GetParam()));
  std::unique_ptr<PitchLaw> guarded_law = make_law(GetParam(), file, t), bare = make_law(GetParam(), file, t);
  GuardedLaw guard(*guarded_law, turbine::physical_ranges(t), kDt);
  bare->reset(good(0));
  int k = 0;
  for (; k < 100; ++k) {
    const ControllerOutput& out = guard.step(good(k));
    ASSERT_EQ(guard.status(), LawStatus::ok);
    EXPECT_EQ(out.pitch_reference_rad, bare->step(good(k), kDt).pitch_reference_rad);
  }
  // Each bad input at the sample it claims to be, so that only its wrong
  // field, not a time gone backwards, is what the guard can refuse it for.
  const std::size_t kinds = bad_inputs(k).size();
  for (std::size_t i = 0; i < kinds; ++i) {
    const ControllerInput in = bad_inputs(k)[i];
    const ControllerOutput held = guard.output();
    const ControllerOutput& out = guard.step(in);
    // Held; or not sent at all where the sample's time makes the held output
    // look stale (the sample far ahead).
    EXPECT_TRUE(guard.status() == LawStatus::held_invalid_input || guard.status() == LawStatus::silent)
        << guard.last_rejection();
    EXPECT_EQ(out.pitch_reference_rad, held.pitch_reference_rad);  // the last output, held
    EXPECT_TRUE(guarded_law->state_finite());
    EXPECT_NE(std::string(guard.last_rejection()), "");
    guard.step(good(k));  // a good sample between: the held count starts again
    bare->step(good(k), kDt);
    ++k;
  }
  EXPECT_EQ(guard.rejected_inputs(), bad_inputs(k).size());
  for (int end = k + 200; k < end; ++k) {
    const ControllerOutput& out = guard.step(good(k));
    ASSERT_EQ(guard.status(), LawStatus::ok);
    ASSERT_EQ(out.pitch_reference_rad, bare->step(good(k), kDt).pitch_reference_rad) << "sample " << k;
  }
}

TEST_P(EveryLaw, HoldsABoundedNumberOfSamplesThenFallsSilent) {
  const turbine::TurbineConstants t = benchmark();
  std::unique_ptr<PitchLaw> law = make_law(GetParam(), config_file(default_law_file(GetParam())), t);
  GuardSettings settings;
  settings.max_held_samples = 5;
  GuardedLaw guard(*law, turbine::physical_ranges(t), kDt, settings);
  ControllerInput nan_speed = good(0);
  nan_speed.rotor_speed_rad_s = std::nan("");
  guard.step(nan_speed);
  EXPECT_FALSE(guard.answer());  // nothing valid yet: nothing to hold
  int k = 1;
  for (; k < 50; ++k) guard.step(good(k));
  for (int held = 1; held <= 5; ++held) {
    nan_speed.time_s = (k++) * kDt;
    guard.step(nan_speed);
    EXPECT_TRUE(guard.answer()) << held;
  }
  guard.step(nan_speed);
  EXPECT_EQ(guard.status(), LawStatus::silent);
  EXPECT_FALSE(guard.answer());  // the plant's own hold-then-feather takes over
  guard.step(good(k++));
  EXPECT_EQ(guard.status(), LawStatus::ok);
  EXPECT_TRUE(guard.answer());
}

TEST_P(EveryLaw, RestartsAfterAGapInTime) {
  const turbine::TurbineConstants t = benchmark();
  std::unique_ptr<PitchLaw> law = make_law(GetParam(), config_file(default_law_file(GetParam())), t);
  GuardedLaw guard(*law, turbine::physical_ranges(t), kDt);
  for (int k = 0; k < 100; ++k) guard.step(good(k));
  guard.step(good(100000));  // one corrupt time, far ahead: not stepped, and not answered
  EXPECT_EQ(guard.status(), LawStatus::silent);
  guard.step(good(100));     // does not make the next samples old
  EXPECT_EQ(guard.status(), LawStatus::ok);
  guard.step(good(101 + 300));  // 3 s later: a plant, or this controller, was paused
  EXPECT_EQ(guard.status(), LawStatus::silent);  // held, but what it holds is 3 s old: not sent
  EXPECT_FALSE(guard.answer());
  guard.step(good(102 + 300));  // the next sample continues from it: the law starts afresh
  EXPECT_EQ(guard.status(), LawStatus::restarted);
  EXPECT_EQ(guard.restarts(), 1u);
  EXPECT_TRUE(law->state_finite());
  guard.step(good(103 + 300));
  EXPECT_EQ(guard.status(), LawStatus::ok);
}

INSTANTIATE_TEST_SUITE_P(Laws, EveryLaw, ::testing::Values("mnacc", "mnacc_as_printed", "pi", "gspi"));

// A law whose state goes non-finite (a defect of its own) is restarted and
// its last finite output held; it never publishes the non-finite one.
class BreaksAtSample final : public PitchLaw {
 public:
  explicit BreaksAtSample(int k) : breaks_at_(k) {}
  void reset(const ControllerInput&) override { state_ = 0; ++resets; }
  ControllerOutput step(const ControllerInput&, double) override {
    state_ = ++steps == breaks_at_ ? std::nan("") : state_ + 0.001;
    ControllerOutput out;
    out.pitch_reference_rad.fill(state_);
    return out;
  }
  const char* name() const override { return "breaks"; }
  bool state_finite() const override { return std::isfinite(state_); }
  int steps = 0, resets = 0;

 private:
  int breaks_at_;
  double state_ = 0;
};

TEST(GuardedLaw, RestartsALawWhoseStateBecameNonFinite) {
  const turbine::TurbineConstants t = benchmark();
  BreaksAtSample law(10);
  GuardedLaw guard(law, turbine::physical_ranges(t), kDt);
  for (int k = 0; k < 9; ++k) guard.step(good(k));
  const double last = guard.output().pitch_reference_rad[0];
  const ControllerOutput& out = guard.step(good(9));
  EXPECT_EQ(guard.status(), LawStatus::held_law_failed);
  EXPECT_EQ(out.pitch_reference_rad[0], last);
  EXPECT_EQ(guard.law_failures(), 1u);
  guard.step(good(10));
  EXPECT_EQ(guard.status(), LawStatus::ok);
  EXPECT_EQ(law.resets, 2);
  EXPECT_TRUE(std::isfinite(guard.output().pitch_reference_rad[0]));
}

}  // namespace
