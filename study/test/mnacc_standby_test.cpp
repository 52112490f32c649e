// Hot standby without a jump: two MNACCs answer every sample, the plant
// applies one of them. The one not applied runs its actuator model on the
// reference the pitch drives report they follow (Measurement's
// pitch_reference_applied_rad), so that its estimate of the actuator's input
// offset stays the true one, and its first applied reference continues the
// other's (docs/reliability.md, "Hot standby").

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "windpitch/control/law_config.hpp"
#include "windpitch/control/mnacc.hpp"
#include "windpitch/plant/plant_runtime.hpp"
#include "windpitch/study/closed_loop.hpp"
#include "windpitch/units.hpp"

namespace {

using namespace windpitch;

struct Takeover {
  double step_rad = 0;          // |applied reference at the takeover - the one before|
  double largest_before_rad = 0; // the largest sample-to-sample step in the second before
};

// The law `first` is in command from the start, `late` (reset at late_start_s)
// from late_start_s, and `first` again from takeover_s: the sequence of a
// failover whose primary joined after its backup.
// A shipped scenario and MNACC's shipped law file for its turbine.
struct Setup {
  plant::Scenario scenario;
  control::MnaccParameters law;
  double dt;
};

Setup setup(const std::string& scenario_name) {
  const plant::Scenario s = plant::load_scenario(WINDPITCH_CONFIG_DIR "/scenarios/" + scenario_name + ".yaml");
  return {s, control::load_mnacc(WINDPITCH_CONFIG_DIR "/controller/mnacc.yaml", plant::turbine_constants(s.turbine)),
          s.turbine.turbine.sample_time_s};
}

Takeover hand_back(const std::string& scenario_name, double late_start_s, double takeover_s, bool echo) {
  const auto [s, p, dt] = setup(scenario_name);
  control::Mnacc first(p, dt), late(p, dt);
  plant::PlantRuntime plant(s, plant::make_wind(s, dt), s.noise_seed);
  const auto late_k = static_cast<std::uint64_t>(std::lround(late_start_s / dt));
  const auto takeover_k = static_cast<std::uint64_t>(std::lround(takeover_s / dt));
  Takeover t;
  double previous = 0;
  for (std::uint64_t k = 0; k <= takeover_k; ++k) {
    const plant::MeasuredSignals& m = plant.measure();
    control::ControllerInput in = study::controller_input(plant.time_s(), m);
    in.has_applied_reference = echo;
    if (k == 0) first.reset(in);
    if (k == late_k) late.reset(in);
    const control::ControllerOutput a = first.step(in, dt);
    const control::ControllerOutput b = k >= late_k ? late.step(in, dt) : a;
    const bool late_in_command = k >= late_k && k < takeover_k;
    const double applied = (late_in_command ? b : a).pitch_reference_rad[0];
    const double step = std::abs(applied - previous);
    if (k == takeover_k) t.step_rad = step;
    else if (k + 100 >= takeover_k) t.largest_before_rad = std::max(t.largest_before_rad, step);
    previous = applied;
    plant.command((late_in_command ? b : a).pitch_reference_rad);
    plant.step();
  }
  return t;
}

// Without the echo the law back in command had run its actuator model for 6 s
// on references the plant did not apply; its offset estimate absorbed the
// difference, and its first reference jumps by 42 deg here (by 4.6 deg in the
// CI run of failover_kill_cyclonedds_to_fastdds that raised e2 alarms). With
// the echo the takeover (0.02 deg) is no larger than the steps the loop makes
// anyway (up to 2.3 deg in the second before, Set 1's noise).
TEST(MnaccStandby, TakesCommandBackWithoutAJumpAfterALateStartedLawRan) {
  const Takeover with_echo = hand_back("fault_free", 2.0, 8.0, true);
  const Takeover without = hand_back("fault_free", 2.0, 8.0, false);
  EXPECT_LE(with_echo.step_rad, with_echo.largest_before_rad)
      << rad_to_deg(with_echo.step_rad) << " deg against " << rad_to_deg(with_echo.largest_before_rad);
  EXPECT_GT(without.step_rad, 2 * without.largest_before_rad)  // the mechanism the echo removes
      << rad_to_deg(without.step_rad) << " deg against " << rad_to_deg(without.largest_before_rad);
}

// Table 2's 10 deg bias starts at 200 s while the law that will take over is
// standing by: it learns the offset from the echo as the one in command does.
TEST(MnaccStandby, LearnsABiasThatStartsWhileItStandsBy) {
  const Takeover t = hand_back("single_fault", 150.0, 250.0, true);
  EXPECT_LE(t.step_rad, t.largest_before_rad)
      << rad_to_deg(t.step_rad) << " deg against " << rad_to_deg(t.largest_before_rad);
}

// What the standby would fly, against what the owner flies: both answer every
// sample, the owner's command is applied, and the standby (reset at
// standby_start_s) runs its actuator model on the echo. Over [from_s, to_s)
// the largest difference of their references, and the median of the owner's
// own sample-to-sample steps (what Set 1's sensor noise moves it by).
struct WouldFly {
  double largest_difference_rad = 0, at_s = 0;
  double noise_step_rad = 0;
};

WouldFly would_fly(const std::string& scenario_name, double standby_start_s, double from_s, double to_s) {
  const auto [s, p, dt] = setup(scenario_name);
  control::Mnacc owner(p, dt), standby(p, dt);
  plant::PlantRuntime plant(s, plant::make_wind(s, dt), s.noise_seed);
  WouldFly w;
  std::vector<double> steps;
  double previous = 0;
  for (std::uint64_t k = 0; plant.time_s() < to_s; ++k) {
    const control::ControllerInput in = study::controller_input(plant.time_s(), plant.measure());
    if (k == 0) owner.reset(in);
    const bool standing_by = plant.time_s() >= standby_start_s - dt / 2;
    if (standing_by && k == static_cast<std::uint64_t>(std::lround(standby_start_s / dt))) standby.reset(in);
    const control::ControllerOutput a = owner.step(in, dt);
    if (standing_by) {
      const control::ControllerOutput b = standby.step(in, dt);
      const double d = std::abs(b.pitch_reference_rad[0] - a.pitch_reference_rad[0]);
      if (plant.time_s() >= from_s && d > w.largest_difference_rad) {
        w.largest_difference_rad = d;
        w.at_s = plant.time_s();
      }
    }
    if (plant.time_s() >= from_s) steps.push_back(std::abs(a.pitch_reference_rad[0] - previous));
    previous = a.pitch_reference_rad[0];
    plant.command(a.pitch_reference_rad);
    plant.step();
  }
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  w.noise_step_rad = steps[steps.size() / 2];
  return w;
}

// A standby warm for 3 s or more would, at every sample, fly the owner's
// command to within the noise's median step: its actuator model and offset
// estimate follow the echo, and what remains apart (its Nussbaum argument,
// its constraints' start) moves the reference by a tenth of a degree
// (docs/reliability.md, "Bumpless transfer"). Broken on purpose (the echo
// ignored), the difference is tens of degrees.
TEST(MnaccStandby, WouldFlyTheOwnersCommandWithinTheNoise) {
  const WouldFly fault_free = would_fly("fault_free", 30.0, 33.0, 130.0);
  EXPECT_LT(fault_free.largest_difference_rad, fault_free.noise_step_rad)
      << rad_to_deg(fault_free.largest_difference_rad) << " deg at " << fault_free.at_s << " s against "
      << rad_to_deg(fault_free.noise_step_rad);
  // Standing by from before Table 2's bias to just before its end (300 s):
  // the bias is learnt from the echo as the owner learns it.
  const WouldFly bias = would_fly("single_fault", 150.0, 153.0, 299.0);
  EXPECT_LT(bias.largest_difference_rad, bias.noise_step_rad)
      << rad_to_deg(bias.largest_difference_rad) << " deg at " << bias.at_s << " s against "
      << rad_to_deg(bias.noise_step_rad);
}

// A law (re)started mid-run flies apart from the owner until its start
// transient is over (its regressions fill, its observer learns the offset):
// started during Table 2's bias, by more than the noise's step in its first
// half second, within it from 3 s on.
// Hence the plant's failback asks a returning controller to agree with the
// owner (--failback-agreement, 0.5 deg), not only to answer for a second.
// At the end of Table 2's bias the offset-return test may decide a sample
// apart in the two laws: the one residual of the transfer, printed here.
TEST(MnaccStandby, ARestartedLawAgreesOnlyOnceItsStartTransientIsOver) {
  const WouldFly start = would_fly("single_fault", 250.0, 250.0, 250.5);
  const WouldFly settled = would_fly("single_fault", 250.0, 253.0, 299.0);
  EXPECT_GT(start.largest_difference_rad, start.noise_step_rad)
      << rad_to_deg(start.largest_difference_rad) << " deg against " << rad_to_deg(start.noise_step_rad);
  EXPECT_LT(settled.largest_difference_rad, settled.noise_step_rad)
      << rad_to_deg(settled.largest_difference_rad) << " deg against " << rad_to_deg(settled.noise_step_rad);
  const WouldFly bias_end = would_fly("single_fault", 150.0, 299.0, 305.0);
  std::printf("a law started at 250 s flies %.3f deg apart in its first 0.5 s, %.3f deg at most from 3 s on "
              "(noise step %.3f deg); at the bias's end (299-305 s) %.3f deg at %.2f s\n",
              rad_to_deg(start.largest_difference_rad), rad_to_deg(settled.largest_difference_rad),
              rad_to_deg(settled.noise_step_rad), rad_to_deg(bias_end.largest_difference_rad), bias_end.at_s);
}
}  // namespace
