// What MNACC asks of the pitch actuators: its blade travel against the PI's,
// the reference's rate bound, and a command that arrives one sample late
// (docs/results.md, "What the actuators are asked").

#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <string>

#include "windpitch/config/yaml_reader.hpp"
#include "windpitch/control/law_config.hpp"
#include "windpitch/study/closed_loop.hpp"
#include "windpitch/study/montecarlo.hpp"
#include "windpitch/turbine/aero_table.hpp"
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

// At the actuator's own rate (8 deg/s) the rate bound keeps the rotor: the
// true state leaves its constraints only in the seconds after Table 2's 10
// deg bias starts (200 s) and ends (300 s), where a reference that moves no
// faster than the blade can cancel the step only halfway (docs/mnacc.md, "The
// reference's rate bound"), and MNACC's PM mean stays below the PI's. While
// the bound held the actuator observer's offset estimate with the adaptation
// (as the reference's range limits do), the estimate froze on 94 % of the
// samples and the rotor was lost (PM mean 11 %).
TEST(MnaccReferenceBound, AtTheActuatorsRateLeavesTheConstraintsOnlyAtTheBiasSteps) {
  const plant::Scenario s = scenario("single_fault");
  control::MnaccParameters p = shipped_mnacc(s);
  p.reference_rate_limit_rad_s = deg_to_rad(8);
  control::Mnacc mnacc(p, s.turbine.turbine.sample_time_s);
  const study::RunSummary ours = run(s, mnacc, kWholeRun);
  const study::RunSummary pi = run_shipped("pi", s);
  ASSERT_EQ(ours.samples, kWholeRun);
  EXPECT_EQ(ours.unplaced_violation_samples, 0u);
  for (std::size_t i = 0; i < ours.violation_span_count; ++i) {
    const study::ViolationSpan& v = ours.violation_spans[i];
    const bool at_a_bias_step = (v.from_s >= 200 && v.to_s < 205) || (v.from_s >= 300 && v.to_s < 305);
    EXPECT_TRUE(at_a_bias_step) << v.samples << " samples outside from " << v.from_s << " to " << v.to_s << " s";
  }
  EXPECT_LT(ours.pm_mean_percent, pi.pm_mean_percent);
}

// The largest excursion [rad] of a healthy blade, resting at its reference,
// when a bias step of bias_rad enters its actuator and the reference moves
// against it at rate_rad_s from the step's first instant (what a law that
// knew the fault could do at best under the bound); the plant's own actuator,
// in 1 ms steps over 3 s.
double oracle_blade_excursion(const plant::PitchActuatorParameters& p, double bias_rad, double rate_rad_s) {
  plant::ActuatorFaults faults;
  faults.bias_rad = bias_rad;
  const plant::ActuatorDynamics d = plant::actuator_dynamics(p, faults);
  const double rest = deg_to_rad(15), h = 1e-3;
  plant::ActuatorState x{rest, 0};
  double largest = 0;
  for (int i = 0; i < 3000; ++i) {
    const double reference = rest - std::copysign(std::min(std::abs(bias_rad), rate_rad_s * i * h), bias_rad);
    const std::array<double, 2> dx = plant::actuator_derivative(d, faults, x, reference);
    x = plant::apply_limits(p, {x.pitch_rad + h * dx[0], x.rate_rad_s + h * dx[1]});
    largest = std::max(largest, std::abs(x.pitch_rad - rest));
  }
  return largest;
}

// Why the bound cannot be the actuator's own rate and keep the constraints
// through Table 2's bias (docs/mnacc.md, "The reference's rate bound"): a
// reference that moves no faster than the blade meets it halfway, so when the
// 10 deg bias ends at 300 s the blade leaves its pitch by at least the
// oracle's excursion, whatever the law. The rotor's acceleration that makes,
// with dT_a/dbeta of the turbine's C_q table at the state of the shipped run
// at 299.99 s and the whole drive train's inertia, is past e2's bound (0.05
// rad/s^2, with e1 and so alpha_1 near 0 before the step) at 8 deg/s, and
// inside it at the 50 deg/s at which the law keeps the run's constraints.
TEST(MnaccReferenceBound, AtTheActuatorsRateNoLawCancelsTheBiasEndInsideE2sBound) {
  const plant::Scenario s = scenario("single_fault");
  const control::MnaccParameters law = shipped_mnacc(s);
  control::Mnacc mnacc(law, s.turbine.turbine.sample_time_s);
  plant::TurbineTruth before_end;
  run(s, mnacc, 30000, [&](const study::SampleRecord& x) { before_end = *x.truth; });
  ASSERT_NEAR(before_end.time_s, 299.99, 0.011);
  ASSERT_GT(before_end.faults.actuator[0].bias_rad, 0.0);  // the bias still acts

  const turbine::TurbineConstants c = plant::turbine_constants(s.turbine);
  const turbine::RotorParameters& r = c.rotor;
  const double wr = before_end.drivetrain.rotor_speed_rad_s, db = deg_to_rad(0.5);
  double slope_nm_per_rad = 0;  // dT_a/dbeta of the collective pitch
  for (int i = 0; i < 3; ++i) {
    const double beta = before_end.blades[i].pitch_rad, v = before_end.blade_wind_m_s[i];
    slope_nm_per_rad += (turbine::blade_torque_nm(*c.aero, r.air_density_kg_m3, r.radius_m, r.blade_count, wr, v, beta + db) -
                         turbine::blade_torque_nm(*c.aero, r.air_density_kg_m3, r.radius_m, r.blade_count, wr, v, beta - db)) /
                        (2 * db);
  }
  const double inertia = law.plant.drivetrain_inertia_kg_m2, e2_bound = law.e2.b_upper;
  const double bias_end = -before_end.faults.actuator[0].bias_rad;
  const auto excursion = [&](double rate_deg_s) {
    return oracle_blade_excursion(s.turbine.turbine.actuator, bias_end, deg_to_rad(rate_deg_s));
  };
  const double at_8 = excursion(8), at_50 = excursion(50);
  EXPECT_LT(slope_nm_per_rad, 0.0);  // full load: more pitch, less torque
  EXPECT_GT(std::abs(slope_nm_per_rad) * at_8 / inertia, e2_bound)
      << rad_to_deg(at_8) << " deg, " << slope_nm_per_rad * kRadPerDeg << " N m/deg";
  EXPECT_LT(std::abs(slope_nm_per_rad) * at_50 / inertia, e2_bound / 2);
}

// The theorem bounds e2 = omega_r' - alpha_1(e1, t) of the true state. The
// law's own alpha_1 is taken at its estimate of e1, and counting the true
// omega_r' against that counts the estimate's noise as the state's. On Set 2,
// case C2, seed 38 (Table 2, mnacc_set2.yaml) the true state stays inside
// both constraints while the mixed measure leaves e2's bound at the end of
// the bias (docs/results.md, "Constraint violations, each explained").
TEST(MnaccTrueState, E2TakesTheLawsAlpha1AtTheTrueE1) {
  plant::Scenario s = scenario("single_fault");
  s.noise_set = 2;
  s.noise_seed = 38;
  control::Mnacc mnacc(control::load_mnacc(WINDPITCH_CONFIG_DIR "/controller/mnacc_set2.yaml",
                                           plant::turbine_constants(s.turbine)),
                       s.turbine.turbine.sample_time_s);
  const study::RunSummary r = run(s, mnacc, kWholeRun);
  ASSERT_EQ(r.samples, kWholeRun);
  EXPECT_EQ(r.constraint_violation_samples, 0u);
  EXPECT_GT(r.violation_samples_with_laws_alpha1, 0u);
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

namespace {

// MNACC (mnacc.yaml) behind a speed filter given as a law file's
// `speed_filter` lines, through the law factory as the services make it.
study::RunSummary run_filtered(const plant::Scenario& s, const std::string& filter_lines) {
  const std::string path = ::testing::TempDir() + "speed_filter.yaml";
  std::ofstream(path) << "inherits: " WINDPITCH_CONFIG_DIR "/controller/mnacc.yaml\nspeed_filter:\n" << filter_lines;
  auto law = control::make_law("mnacc", path, plant::turbine_constants(s.turbine));
  return run(s, *law, kWholeRun);
}

// A turbine controller's filters on the measured speeds (ROSCO's practice),
// in front of MNACC on the single-fault run. A notch at the drive train's
// torsional mode (sqrt(K_dt (1/J_r + 1/(N^2 J_g))) = 28.57 rad/s) keeps every
// constraint and takes blade travel off; a low-pass at 3 rad/s is lag that
// the law's estimators do not know, and the rotor is lost (PM past the
// 1.80 % band the speed limit implies; docs/mnacc.md, "Filters on the
// measured speeds").
TEST(MnaccSpeedFilter, TheDriveTrainNotchKeepsTheConstraintsALowPassLosesThem) {
  const plant::Scenario s = scenario("single_fault");
  control::Mnacc plain(shipped_mnacc(s), s.turbine.turbine.sample_time_s);
  const study::RunSummary unfiltered = run(s, plain, kWholeRun);
  const std::string notch = "  notch_frequency_rad_s: 28.57\n  notch_beta_num: 0.0\n  notch_beta_den: 0.25\n";
  const study::RunSummary notched = run_filtered(s, notch);
  ASSERT_EQ(notched.samples, kWholeRun);
  EXPECT_EQ(notched.constraint_violation_samples, 0u);
  EXPECT_LT(notched.pitch_travel_rad, unfiltered.pitch_travel_rad);
  const study::RunSummary low_passed =
      run_filtered(s, notch + "  low_pass_corner_rad_s: 3.0\n  low_pass_damping: 0.7\n");
  EXPECT_GT(low_passed.pm_max_percent, 1.80);
  EXPECT_GT(low_passed.constraint_violation_samples, 0u);
}

// A filter no filter can be is refused by its key, and so is one given to a
// caller that would drop it (load_mnacc alone makes no FilteredLaw).
TEST(MnaccSpeedFilter, RefusesAFilterItCannotBeOrWouldLose) {
  const plant::Scenario s = scenario("single_fault");
  const std::string path = ::testing::TempDir() + "speed_filter_refused.yaml";
  const auto refusal = [&](const std::string& filter, bool through_the_factory) -> std::string {
    std::ofstream(path) << "inherits: " WINDPITCH_CONFIG_DIR "/controller/mnacc.yaml\nspeed_filter:\n" << filter;
    try {
      if (through_the_factory) {
        control::make_law("mnacc", path, plant::turbine_constants(s.turbine));
      } else {
        control::load_mnacc(path, plant::turbine_constants(s.turbine));
      }
    } catch (const config::ConfigError& e) {
      return e.what();
    }
    return "";
  };
  const std::string notch = "  notch_frequency_rad_s: 28.57\n  notch_beta_num: 0.3\n  notch_beta_den: 0.25\n";
  EXPECT_NE(refusal(notch, true).find("beta_num"), std::string::npos);
  EXPECT_NE(refusal("  low_pass_corner_rad_s: 400\n", true).find("Nyquist"), std::string::npos);
  EXPECT_NE(refusal("  low_pass_corner_rad_s: 3\n", false).find("speed_filter"), std::string::npos);
  EXPECT_EQ(refusal("  low_pass_corner_rad_s: 3\n", true), "");
}

}  // namespace
