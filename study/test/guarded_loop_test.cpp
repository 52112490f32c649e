// MNACC on the benchmark turbine with corrupt measurements in the loop: from
// 20 s to 50 s, one sample in fifty is NaN, infinite, 1e300, an old sample
// replayed or one far ahead in time (the first row: unguarded, the
// law's state went NaN for good and the plant feathered). Behind GuardedLaw
// the law's state stays finite at every sample, each corrupt sample is held
// (or, far ahead in time, not answered: the plant holds),
// and the loop regulates as well as without them: the rotor below its limit,
// PM's maximum below the paper's best (Table 5, Set 1) and within 0.05
// percentage points of the clean run's.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "windpitch/config_path.hpp"
#include "windpitch/control/guarded_law.hpp"
#include "windpitch/control/law_config.hpp"
#include "windpitch/plant/plant_runtime.hpp"
#include "windpitch/power_metric.hpp"
#include "windpitch/study/montecarlo.hpp"

namespace {

using namespace windpitch;

constexpr double kRotorSpeedLimit = 1.736;  // delta_omega_r [rad/s]
constexpr double kPmFromS = 10.0;           // after the start (docs/mnacc.md)
constexpr std::uint64_t kSamples = 8000;    // 80 s

struct LoopRun {
  double pm_max_percent = 0;
  double peak_rotor_speed_rad_s = 0;
  std::uint64_t held = 0, corrupted = 0, non_finite_states = 0, safe_mode_samples = 0;
};

control::ControllerInput corrupt(control::ControllerInput in, int kind) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  switch (kind % 5) {
    case 0: in.rotor_speed_rad_s = in.generator_speed_rad_s = kNaN; in.pitch_rad = {kNaN, kNaN, kNaN}; break;
    case 1: in.generator_torque_nm = std::numeric_limits<double>::infinity(); break;
    case 2: in.electrical_power_w = 1e300; break;
    case 3: in.time_s -= 5.0; break;   // an old sample replayed
    case 4: in.time_s += 1e4; break;   // a time far ahead
  }
  return in;
}

LoopRun run(bool with_corruption) {
  const plant::Scenario s = plant::load_scenario(WINDPITCH_CONFIG_DIR "/scenarios/fault_free.yaml");
  plant::PlantRuntime plant(s, plant::make_wind(s, 0.01), s.noise_seed);
  const turbine::TurbineConstants t = plant::turbine_constants(s.turbine);
  auto law = control::make_law("mnacc", config_file(control::default_law_file("mnacc")), t);
  control::GuardedLaw guard(*law, turbine::physical_ranges(t), t.sample_time_s);
  LoopRun r;
  int kind = 0;
  for (std::uint64_t k = 0; k < kSamples; ++k) {
    const plant::MeasuredSignals& m = plant.measure();
    control::ControllerInput in{plant.time_s(), m.rotor_speed_rad_s, m.generator_speed_rad_s, m.pitch_rad,
                                m.generator_torque_nm, m.electrical_power_w};
    if (with_corruption && k >= 2000 && k < 5000 && k % 50 == 0) {
      in = corrupt(in, kind++);
      ++r.corrupted;
    }
    guard.step(in);
    // Held, or not answered (the time far ahead makes the held output look stale).
    if (guard.status() == control::LawStatus::held_invalid_input || guard.status() == control::LawStatus::silent) {
      ++r.held;
    }
    if (!law->state_finite()) ++r.non_finite_states;
    if (guard.answer()) plant.command(guard.output().pitch_reference_rad);
    const plant::TurbineTruth& truth = plant.truth();
    if (truth.time_s >= kPmFromS) {
      r.pm_max_percent = std::max(r.pm_max_percent, power_metric_percent(truth.electrical_power_w, 4.8e6));
      r.peak_rotor_speed_rad_s = std::max(r.peak_rotor_speed_rad_s, truth.drivetrain.rotor_speed_rad_s);
    }
    if (plant.mode() == plant::PlantMode::safe_feathering) ++r.safe_mode_samples;
    plant.step();
  }
  return r;
}

TEST(GuardedMnacc, RegulatesThroughCorruptMeasurements) {
  const LoopRun clean = run(false), corrupted = run(true);
  std::printf("clean: PM max %.4f %%, peak rotor %.5f rad/s; corrupted: PM max %.4f %%, peak rotor %.5f rad/s, "
              "%llu held\n", clean.pm_max_percent, clean.peak_rotor_speed_rad_s, corrupted.pm_max_percent,
              corrupted.peak_rotor_speed_rad_s, static_cast<unsigned long long>(corrupted.held));
  ASSERT_EQ(corrupted.corrupted, 60u);
  EXPECT_EQ(clean.held, 0u);
  EXPECT_EQ(corrupted.held, corrupted.corrupted);  // each corrupt sample held, and only those
  EXPECT_EQ(corrupted.non_finite_states, 0u);
  EXPECT_EQ(corrupted.safe_mode_samples, 0u);
  EXPECT_LT(corrupted.peak_rotor_speed_rad_s, kRotorSpeedLimit);
  const double paper_best = *study::paper_table5(1, study::StudyCase::c2, study::PmStatistic::maximum).best;
  EXPECT_LT(corrupted.pm_max_percent, paper_best);
  EXPECT_NEAR(corrupted.pm_max_percent, clean.pm_max_percent, 0.05);
}

}  // namespace
