// Table 3 with the paper's eq. 49 as printed (docs/mnacc.md, "The printed
// eq. 49"): the 15 deg bias under pump wear acts as 36 deg, and the
// half-effective actuator with air in its oil answers with the opposite sign
// from 500 to 800 s. What the law does there is asserted, the limit
// included: the Nussbaum search finds the reversed direction, but only after
// the rotor has left its limit, and its gain walks on into the next lobe.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "windpitch/control/law_config.hpp"
#include "windpitch/study/closed_loop.hpp"

namespace {

using namespace windpitch;

constexpr double kRotorSpeedLimit = 1.736;  // delta_omega_r [rad/s]

struct Timeline {
  double pm_sum_held = 0;              // 10 to 500 s, through the 36 deg bias
  int pm_samples_held = 0;
  double peak_before_reversal = 0;     // rotor speed, 10 to 500 s [rad/s]
  double first_over_after_500 = -1;    // the rotor above its limit [s]
  double first_sign_change = -1;       // N(zeta_1) turns negative [s]
  double back_below = -1;              // the rotor below its limit again [s]
  double second_sign_change = -1;      // N(zeta_1) positive again, before 800 s [s]
};

Timeline run_table3_as_printed() {
  plant::Scenario s = plant::load_scenario(WINDPITCH_CONFIG_DIR "/scenarios/simultaneous_fault.yaml");
  plant::set_actuator_fault_model(s, "paper");
  plant::PlantRuntime plant(s, plant::make_wind(s, s.turbine.turbine.sample_time_s), s.noise_seed);
  control::Mnacc law(control::load_mnacc(WINDPITCH_CONFIG_DIR "/controller/mnacc.yaml", plant::turbine_constants(s.turbine)),
                     s.turbine.turbine.sample_time_s);
  Timeline t;
  study::run_closed_loop(plant, law, 80000, {kRotorSpeedLimit, 10.0}, [&t](const study::SampleRecord& x) {
    const double speed = x.truth->drivetrain.rotor_speed_rad_s, gain = x.output->signals.nussbaum_gain;
    if (x.time_s >= 10 && x.time_s < 500) {
      t.pm_sum_held += x.pm_percent;
      ++t.pm_samples_held;
      t.peak_before_reversal = std::max(t.peak_before_reversal, speed);
    }
    if (x.time_s < 500) return;
    if (t.first_over_after_500 < 0 && speed > kRotorSpeedLimit) t.first_over_after_500 = x.time_s;
    if (t.first_sign_change < 0 && gain < 0) t.first_sign_change = x.time_s;
    if (t.first_sign_change > 0 && t.back_below < 0 && speed < kRotorSpeedLimit) t.back_below = x.time_s;
    if (t.first_sign_change > 0 && t.second_sign_change < 0 && gain > 0) t.second_sign_change = x.time_s;
  });
  return t;
}

TEST(MnaccPaperEq49, FindsTheReversedDirectionOnlyAfterTheRotorLeftItsLimit) {
  const Timeline t = run_table3_as_printed();
  // The 36 deg bias is held: the actuator offset's limit (40 deg) covers it.
  EXPECT_LT(t.peak_before_reversal, kRotorSpeedLimit);
  EXPECT_LT(t.pm_sum_held / t.pm_samples_held, 0.2);
  // The reversal at 500 s: the rotor is above its limit within 2 s, whatever
  // the law asks, and the search needs more than 5 s to turn the gain.
  EXPECT_GT(t.first_over_after_500, 500.0);
  EXPECT_LT(t.first_over_after_500, 502.0);
  EXPECT_GT(t.first_sign_change, 505.0);
  EXPECT_LT(t.first_sign_change, 530.0);
  // Then the rotor is regulated again ...
  EXPECT_GT(t.back_below, t.first_sign_change);
  EXPECT_LT(t.back_below, 560.0);
  // ... until zeta_1, which eq. 34 only raises, walks into the next lobe,
  // where N is positive again, before the reversal ends.
  EXPECT_GT(t.second_sign_change, 560.0);
  EXPECT_LT(t.second_sign_change, 800.0);
}

}  // namespace
