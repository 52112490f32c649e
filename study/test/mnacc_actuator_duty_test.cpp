// What MNACC asks of the pitch actuators: its blade travel against the PI's,
// the reference's rate bound, and a command that arrives one sample late
// (docs/results.md, "What the actuators are asked").

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "windpitch/control/law_config.hpp"
#include "windpitch/study/closed_loop.hpp"
#include "windpitch/study/montecarlo.hpp"
#include "windpitch/units.hpp"

namespace {

using namespace windpitch;

constexpr std::uint64_t kWholeRun = 100000;  // 1000 s
const study::RunLimits kLimits{1.736, 10.0};  // delta_omega_r; PM from 10 s, after the start

plant::Scenario scenario(const std::string& name, int command_delay_samples = 0) {
  plant::Scenario s = plant::load_scenario(WINDPITCH_CONFIG_DIR "/scenarios/" + name + ".yaml");
  if (name == "simultaneous_fault") plant::set_actuator_fault_model(s, "benchmark");
  s.command_delay_samples = command_delay_samples;
  return s;
}

control::MnaccParameters shipped_mnacc(const plant::Scenario& s) {
  return control::load_mnacc(WINDPITCH_CONFIG_DIR "/controller/mnacc.yaml", plant::turbine_constants(s.turbine));
}

study::RunSummary run(const plant::Scenario& s, control::PitchLaw& law, std::uint64_t samples,
                      const std::function<void(const study::SampleRecord&)>& observe = {}) {
  plant::PlantRuntime plant(s, plant::make_wind(s, s.turbine.turbine.sample_time_s), s.noise_seed);
  return study::run_closed_loop(plant, law, samples, kLimits, observe);
}

study::RunSummary run_shipped(const std::string& law, const plant::Scenario& s) {
  auto l = control::make_law(law, WINDPITCH_CONFIG_DIR "/controller/" + law + ".yaml", plant::turbine_constants(s.turbine));
  return run(s, *l, kWholeRun);
}

// Issue 16: on the single-fault scenario (noise Set 1, seed 1) MNACC moves
// the true blades no more than the benchmark PI does, with a PM maximum at
// most a third of the PI's. Without the leak on zeta_1 the noise raises the
// Nussbaum gain 3.7-fold over the run and MNACC travels 28 % more than the PI
// (docs/mnacc.md).
TEST(MnaccActuatorDuty, MovesTheBladesNoMoreThanThePiWithAThirdOfItsPmMaximum) {
  const plant::Scenario s = scenario("single_fault");
  control::Mnacc mnacc(shipped_mnacc(s), s.turbine.turbine.sample_time_s);
  const study::RunSummary ours = run(s, mnacc, kWholeRun);
  const study::RunSummary pi = run_shipped("pi", s);
  ASSERT_EQ(ours.samples, kWholeRun);
  ASSERT_EQ(pi.samples, kWholeRun);
  EXPECT_LE(ours.pitch_travel_rad, pi.pitch_travel_rad)
      << rad_to_deg(ours.pitch_travel_rad) << " against " << rad_to_deg(pi.pitch_travel_rad) << " deg";
  EXPECT_LE(ours.pm_max_percent, pi.pm_max_percent / 3);
  EXPECT_EQ(ours.constraint_violation_samples, 0u);
}

// With reference_rate_limit_deg_s, every published reference of the paper's
// three scenarios is at most the bound times the sample time from the one
// before, and inside the reference's range: on every sample, whatever the law
// would have asked.
TEST(MnaccReferenceBound, HoldsOnEverySampleOfThePapersScenarios) {
  for (const char* name : {"fault_free", "single_fault", "simultaneous_fault"}) {
    const plant::Scenario s = scenario(name);
    control::MnaccParameters p = shipped_mnacc(s);
    p.reference_rate_limit_rad_s = deg_to_rad(8);
    const double dt = s.turbine.turbine.sample_time_s, step = p.reference_rate_limit_rad_s * dt;
    control::Mnacc mnacc(p, dt);
    // From the first reference on: the law starts from the measured pitch.
    double previous = 0, largest = 0;
    std::uint64_t outside_range = 0;
    const study::RunSummary r = run(s, mnacc, kWholeRun, [&](const study::SampleRecord& x) {
      const double reference = x.output->pitch_reference_rad[0];
      if (x.sample > 0) largest = std::max(largest, std::abs(reference - previous));
      if (reference < p.min_reference_rad || reference > p.max_reference_rad) ++outside_range;
      previous = reference;
    });
    ASSERT_EQ(r.samples, kWholeRun) << name;
    EXPECT_LE(largest, step * (1 + 1e-9)) << name;
    EXPECT_LE(r.reference_step_max_rad, step * (1 + 1e-9)) << name;
    EXPECT_EQ(outside_range, 0u) << name;
    EXPECT_GT(r.saturated_samples, 0u) << name;  // the bound acted: the test is not vacuous
  }
}

// A command applied one sample late (command_delay_samples: 1), noise Set 1:
// MNACC still keeps e1 and e2 of the true state inside their constraints
// through Table 2's faults, its PM maximum below the best of the paper's
// Table 5 and below the PI's with the same delay.
TEST(MnaccCommandDelay, HoldsItsConstraintsWithOneSampleOfDelay) {
  const plant::Scenario s = scenario("single_fault", 1);
  control::Mnacc mnacc(shipped_mnacc(s), s.turbine.turbine.sample_time_s);
  const study::RunSummary ours = run(s, mnacc, kWholeRun);
  const study::RunSummary pi = run_shipped("pi", s);
  ASSERT_EQ(ours.samples, kWholeRun);
  EXPECT_EQ(ours.constraint_violation_samples, 0u);
  EXPECT_LT(ours.pm_max_percent, *study::paper_table5(1, study::StudyCase::c2, study::PmStatistic::maximum).best);
  EXPECT_LT(ours.pm_max_percent, pi.pm_max_percent);
}

// An hour of full-load turbulence (scenarios/full_load_hour.yaml) with each
// noise set and its shipped file: the Nussbaum argument stays below pi/2,
// where N(zeta_1) = zeta_1^2 cos zeta_1 would change sign, and e1 and e2 stay
// inside their constraints. Without the dead zone on zeta_1's adaptation the
// sensors' noise alone carries zeta_1 past pi/2 within the hour and the
// rotor is lost (docs/mnacc.md, "The Nussbaum argument's dead zone").
TEST(MnaccLongRun, TheNoiseDoesNotTurnTheNussbaumGainInAnHour) {
  constexpr std::uint64_t kHour = 360000;
  for (int noise_set : {1, 2, 3}) {
    plant::Scenario s = scenario("full_load_hour");
    s.noise_set = noise_set;
    const std::string file = noise_set == 1 ? "mnacc.yaml" : "mnacc_set" + std::to_string(noise_set) + ".yaml";
    control::Mnacc mnacc(control::load_mnacc(WINDPITCH_CONFIG_DIR "/controller/" + file, plant::turbine_constants(s.turbine)),
                         s.turbine.turbine.sample_time_s);
    double largest_argument = 0;
    const study::RunSummary r = run(s, mnacc, kHour, [&](const study::SampleRecord& x) {
      largest_argument = std::max(largest_argument, x.output->signals.nussbaum_argument);
    });
    ASSERT_EQ(r.samples, kHour) << "Set " << noise_set;
    EXPECT_LT(largest_argument, kPi / 2) << "Set " << noise_set;
    EXPECT_LT(r.peak_rotor_speed_after_start_rad_s, kLimits.rotor_speed_limit_rad_s) << "Set " << noise_set;
    EXPECT_EQ(r.constraint_violation_samples, 0u) << "Set " << noise_set;
  }
}

}  // namespace
