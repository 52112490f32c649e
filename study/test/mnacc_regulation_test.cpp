// MNACC on the benchmark plant, in process: what it achieves today (see
// docs/mnacc.md for what it does not yet).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "windpitch/config/yaml_reader.hpp"
#include "windpitch/study/closed_loop.hpp"
#include "windpitch/control/law_config.hpp"
#include "windpitch/study/montecarlo.hpp"
#include "windpitch/control/nussbaum.hpp"
#include "windpitch/turbine/aero_table.hpp"
#include "windpitch/units.hpp"

namespace {

using namespace windpitch;

constexpr double kRotorSpeedLimit = 1.736;  // delta_omega_r [rad/s], the paper's requirement (ii)
constexpr double kRotorSpeedReference = 162.0 / 95.0;  // omega_r,d [rad/s]
// The power band the speed limit implies at the full-load torque (the
// constraints of the paper's Figure 8): |P_g - P_g,N| / P_g,N below
// delta_omega_r / omega_r,d - 1 = 1.80 %.
constexpr double kPowerBandPercent = 100 * (kRotorSpeedLimit / kRotorSpeedReference - 1);
// The PM statistics start here (the paper's x(0) gives PM(0) = 8.07 %,
// above all of Table 5; docs/mnacc.md): the start must be over by then.
constexpr double kPmFromS = 10.0;

// The paper's Table 5 for a noise set, case C2 (the single-fault scenario
// without BAPC and efficiency loss, as the shipped scenarios are).
double paper_best(int noise_set, study::PmStatistic s) {
  return *study::paper_table5(noise_set, study::StudyCase::c2, s).best;
}
double paper_average(int noise_set, study::PmStatistic s) {
  return *study::paper_table5(noise_set, study::StudyCase::c2, s).average;
}

struct Outcome {
  study::RunSummary summary;               // PM statistics from kPmFromS on
  double start_end_s = -1;                   // when the rotor first fell below its limit
  double peak_rotor_speed_after_start = 0;   // [rad/s], from then on
  double actuator_offset_at_250_s = 0;       // [rad]
  double pm_mean_after_100_s = 0;
  double max_abs_e1_after_10_s = 0;
  double final_nussbaum_gain = 0;
  double first_violation_s = -1, last_violation_s = -1;  // of the true state
  // The largest error of the law's rotor acceleration estimate in the 3 s
  // after Table 2's bias ends at 300 s [rad/s^2].
  double acceleration_error_at_bias_end_rad_s2 = 0;
};

Outcome simulate(const std::string& law, const control::MnaccParameters* mnacc, std::uint64_t samples,
                 const std::string& scenario = "fault_free", const std::string& fault_model = "", int noise_set = -1) {
  plant::Scenario s = plant::load_scenario(WINDPITCH_CONFIG_DIR "/scenarios/" + scenario + ".yaml");
  if (!fault_model.empty()) plant::set_actuator_fault_model(s, fault_model);
  if (noise_set >= 0) s.noise_set = noise_set;
  plant::PlantRuntime p(s, plant::make_wind(s, 0.01), s.noise_seed);
  std::unique_ptr<control::PitchLaw> l =
      mnacc ? std::make_unique<control::Mnacc>(*mnacc, 0.01)
            : control::make_law(law, WINDPITCH_CONFIG_DIR "/controller/" + law + ".yaml", plant::turbine_constants(s.turbine));
  Outcome r;
  bool above_once = false;
  double pm_sum = 0;
  int pm_count = 0;
  const study::RunLimits limits{kRotorSpeedLimit, kPmFromS};
  r.summary = study::run_closed_loop(p, *l, samples, limits, [&](const study::SampleRecord& x) {
    const double speed = x.truth->drivetrain.rotor_speed_rad_s;
    const double e1 = speed - kRotorSpeedReference;
    if (speed > kRotorSpeedLimit) above_once = true;
    if (r.start_end_s < 0 && above_once && speed < kRotorSpeedLimit) r.start_end_s = x.time_s;
    if (r.start_end_s >= 0) r.peak_rotor_speed_after_start = std::max(r.peak_rotor_speed_after_start, speed);
    if (x.sample == 25000) r.actuator_offset_at_250_s = x.output->signals.actuator_offset_estimate_rad;
    if (x.time_s > kPmFromS) r.max_abs_e1_after_10_s = std::max(r.max_abs_e1_after_10_s, std::abs(e1));
    if (x.time_s > 100) {
      pm_sum += x.pm_percent;
      ++pm_count;
    }
    const control::ControllerSignals& c = x.output->signals;
    const double e2 = x.truth->rotor_acceleration_rad_s2 - c.alpha1_rad_s2;
    const bool outside = c.e1_upper_rad_s != 0 && (e1 >= c.e1_upper_rad_s || e1 <= c.e1_lower_rad_s ||
                                                   e2 >= c.e2_upper_rad_s2 || e2 <= c.e2_lower_rad_s2);
    if (outside && r.first_violation_s < 0) r.first_violation_s = x.time_s;
    if (outside) r.last_violation_s = x.time_s;
    r.final_nussbaum_gain = c.nussbaum_gain;
    if (x.time_s >= 300 && x.time_s < 303) {
      r.acceleration_error_at_bias_end_rad_s2 =
          std::max(r.acceleration_error_at_bias_end_rad_s2,
                   std::abs(c.rotor_acceleration_estimate_rad_s2 - x.truth->rotor_acceleration_rad_s2));
    }
  });
  r.pm_mean_after_100_s = pm_count ? pm_sum / pm_count : 0;
  return r;
}

control::MnaccParameters shipped(const std::string& file = "mnacc.yaml") {
  const plant::Scenario s = plant::load_scenario(WINDPITCH_CONFIG_DIR "/scenarios/fault_free.yaml");
  return control::load_mnacc(WINDPITCH_CONFIG_DIR "/controller/" + file, plant::turbine_constants(s.turbine));
}

// What docs/mnacc.md claims of every noise Set 1 run from the paper's x(0):
// e1 and e2 of the true state inside their constraints for the whole run (the
// paper's Theorem), the start over before the PM statistics begin, the rotor
// below its limit from then on, and a PM mean after the start below the PI's.
void expect_constrained_and_better_than_the_pi(const Outcome& mnacc, const Outcome& pi) {
  ASSERT_TRUE(mnacc.summary.finite);
  EXPECT_EQ(mnacc.summary.samples, 100000u);
  EXPECT_EQ(mnacc.summary.constraint_violation_samples, 0u);
  EXPECT_GT(mnacc.start_end_s, 0.0);
  EXPECT_LT(mnacc.start_end_s, kPmFromS);
  EXPECT_LT(mnacc.peak_rotor_speed_after_start, kRotorSpeedLimit);
  EXPECT_LT(mnacc.summary.pm_mean_percent, pi.summary.pm_mean_percent);
}

// Fault-free: all of the above, a PM mean below the gain-scheduled PI's too
// (not the maximum: the benchmark's PI has the lower one here, 0.61 against
// 0.64 %, docs/mnacc.md), e1 inside the paper's final bounds (b_1 = 0.02
// rad/s) after the start, and PM maximum and mean below the best of the
// paper's 100 single-fault runs (Table 5, Set 1, C2), which had faults to
// handle besides.
TEST(MnaccOnTheBenchmark, RegulatesTheFaultFreeRunWithNoiseSet1BetterThanBothBaselines) {
  const control::MnaccParameters p = shipped();
  const Outcome mnacc = simulate("mnacc", &p, 100000);
  const Outcome pi = simulate("pi", nullptr, 100000);
  const Outcome gspi = simulate("gspi", nullptr, 100000);
  expect_constrained_and_better_than_the_pi(mnacc, pi);
  EXPECT_LT(mnacc.summary.pm_mean_percent, gspi.summary.pm_mean_percent);
  EXPECT_LT(mnacc.max_abs_e1_after_10_s, 0.02);
  EXPECT_LT(mnacc.summary.pm_max_percent, paper_best(1, study::PmStatistic::maximum));
  EXPECT_LT(mnacc.summary.pm_mean_percent, paper_best(1, study::PmStatistic::mean));
}

// From the paper's x(0) the rotor accelerates at 0.052 rad/s^2 from 1.7355
// rad/s: it passes its 1.736 rad/s limit within the first sample, before any
// command can act, even one asking for the blades' full range at once. No law
// can meet "never above 1.736 rad/s" from there; the tests ask it of
// everything after this start, which ends when the rotor first falls back
// below the limit.
TEST(MnaccOnTheBenchmark, NoLawKeepsTheRotorBelowItsLimitInThePapersFirstSample) {
  const plant::Scenario s = plant::load_scenario(WINDPITCH_CONFIG_DIR "/scenarios/single_fault.yaml");
  plant::PlantRuntime p(s, plant::make_wind(s, 0.01), s.noise_seed);
  ASSERT_LT(p.truth().drivetrain.rotor_speed_rad_s, kRotorSpeedLimit);
  p.command({deg_to_rad(90), deg_to_rad(90), deg_to_rad(90)});
  p.step();
  EXPECT_GT(p.truth().drivetrain.rotor_speed_rad_s, kRotorSpeedLimit);
}

// Table 2's faults one at a time, noise Set 1 (seed 1 is one of the paper's
// 100 C2 runs): PM maximum below the PI's, maximum and mean below the best of
// the paper's Table 5.
TEST(MnaccOnTheBenchmark, HoldsItsConstraintsThroughEachSingleFaultBetterThanThePiAndThePaper) {
  const control::MnaccParameters p = shipped();
  const Outcome mnacc = simulate("mnacc", &p, 100000, "single_fault");
  const Outcome pi = simulate("pi", nullptr, 100000, "single_fault");
  expect_constrained_and_better_than_the_pi(mnacc, pi);
  EXPECT_LT(mnacc.summary.pm_max_percent, pi.summary.pm_max_percent);
  EXPECT_LT(mnacc.summary.pm_max_percent, paper_best(1, study::PmStatistic::maximum));
  EXPECT_LT(mnacc.summary.pm_mean_percent, paper_best(1, study::PmStatistic::mean));
}

// Table 3's overlapping faults, with the benchmark's actuator fault model
// (with the paper's eq. 49 as printed, the half-effective actuator with high
// air content answers with the opposite sign at 500 s and the rotor overspeeds
// while the Nussbaum gain turns: docs/mnacc.md). The paper gives no PM
// figure for it: the power stays inside the band the speed limit implies.
TEST(MnaccOnTheBenchmark, HoldsItsConstraintsThroughTheSimultaneousFaultsBetterThanThePi) {
  const control::MnaccParameters p = shipped();
  const Outcome mnacc = simulate("mnacc", &p, 100000, "simultaneous_fault", "benchmark");
  const Outcome pi = simulate("pi", nullptr, 100000, "simultaneous_fault", "benchmark");
  expect_constrained_and_better_than_the_pi(mnacc, pi);
  EXPECT_LT(mnacc.summary.pm_max_percent, pi.summary.pm_max_percent);
  EXPECT_LT(mnacc.summary.pm_max_percent, kPowerBandPercent);
}

// The actuator observer finds Table 2's 10 deg bias (200 to 300 s).
TEST(MnaccOnTheBenchmark, TheActuatorObserverEstimatesTheBias) {
  const control::MnaccParameters p = shipped();
  ASSERT_EQ(p.actuator_observer, control::ActuatorObserverMode::input_offset);
  const Outcome r = simulate("mnacc", &p, 26000, "single_fault");
  // Within three times the estimate's sample-to-sample noise, about 0.5 deg
  // (the pitch sensors' 0.2 deg through a 40 rad/s observer; docs/mnacc.md).
  EXPECT_NEAR(r.actuator_offset_at_250_s, deg_to_rad(10), deg_to_rad(1.5));
}

TEST(MnaccOnTheBenchmark, StartingWithTheWrongSignOfTheGainStillRegulates) {
  control::MnaccParameters p = shipped();
  p.zeta1_initial = 2.0;  // N(2) = 4 cos 2 = -1.66: the pitch first moves the wrong way
  ASSERT_LT(control::nussbaum_gain(p.zeta1_initial), 0.0);
  const Outcome r = simulate("mnacc", &p, 30000);
  ASSERT_TRUE(r.summary.finite);
  EXPECT_GT(r.final_nussbaum_gain, 0.0);  // the Nussbaum gain found the right sign
  // Once it has, as well regulated as the paper's best run (Table 5, Set 1).
  EXPECT_LT(r.pm_mean_after_100_s, paper_best(1, study::PmStatistic::mean));
}

// Noise Set 3 (rotor speed sigma 0.008 rad/s, pitch 2 deg), Table 2's faults:
// with the rotor-speed observer of mnacc_set3.yaml the law regulates, the
// rotor below its limit after the start, the power inside the band the limit
// implies and its PM mean below the paper's average for Set 3 (Table 5, C2);
// no sample leaves its constraints, and where Table 2's bias ends its
// acceleration estimate stays within e2's bound (0.05 rad/s^2) of the
// truth: the rotor observer sees the blade move through the actuator
// observer's pitch (with the actuator model's pitch the error was 0.051,
// and samples outside from 201.5 s; docs/mnacc.md). The same law with the
// rotor speed regressed instead loses the rotor.
TEST(MnaccOnTheBenchmark, RegulatesNoiseSet3WithTheRotorSpeedObserver) {
  control::MnaccParameters p = shipped("mnacc_set3.yaml");
  ASSERT_EQ(p.rotor_observer, control::RotorObserverMode::speed_and_torque_rate);
  const Outcome observed = simulate("mnacc", &p, 100000, "single_fault", "", 3);
  ASSERT_TRUE(observed.summary.finite);
  EXPECT_LT(observed.peak_rotor_speed_after_start, kRotorSpeedLimit);
  EXPECT_LT(observed.summary.pm_max_percent, kPowerBandPercent);
  EXPECT_LT(observed.summary.pm_mean_percent, paper_average(3, study::PmStatistic::mean));
  EXPECT_EQ(observed.summary.constraint_violation_samples, 0u);
  EXPECT_LT(observed.acceleration_error_at_bias_end_rad_s2, 0.05);

  p.rotor_observer = control::RotorObserverMode::off;
  const Outcome regressed = simulate("mnacc", &p, 100000, "single_fault", "", 3);
  EXPECT_GT(regressed.peak_rotor_speed_after_start, kRotorSpeedLimit);
}

// A whole single-fault run with noise Set 3, case c, noise seed `seed`.
study::RunSummary run_set3(const control::MnaccParameters& p, study::StudyCase c, std::uint64_t seed) {
  plant::Scenario s = plant::load_scenario(WINDPITCH_CONFIG_DIR "/scenarios/single_fault.yaml");
  study::apply_study_case(s, c);
  s.noise_set = 3;
  s.noise_seed = seed;
  plant::PlantRuntime plant(s, plant::make_wind(s, 0.01), s.noise_seed);
  control::Mnacc law(p, 0.01);
  return study::run_closed_loop(plant, law, 100000, {kRotorSpeedLimit, kPmFromS});
}

// The run's samples outside all in [from_s, to_s), and some.
void expect_outside_only_in(const study::RunSummary& r, double from_s, double to_s, std::uint64_t seed) {
  EXPECT_GT(r.constraint_violation_samples, 0u) << "seed " << seed;
  for (std::size_t i = 0; i < r.violation_span_count; ++i) {
    EXPECT_GE(r.violation_spans[i].from_s, from_s) << "seed " << seed;
    EXPECT_LT(r.violation_spans[i].to_s, to_s) << "seed " << seed;
  }
}

// Noise Set 3, Table 2's faults, C2 seeds 38 and 83: without the
// offset-return detector the true state leaves its constraints where the
// bias ends (the actuator observer, at 11 rad/s under 2 deg of pitch noise,
// learns the offset's return late); with it, as mnacc_set3.yaml ships it,
// not once (docs/mnacc.md, "The offset-return detector").
TEST(MnaccOffsetReturn, KeepsSet3InsideItsConstraintsWhereTheBiasEnds) {
  for (std::uint64_t seed : {38u, 83u}) {
    control::MnaccParameters p = shipped("mnacc_set3.yaml");
    ASSERT_TRUE(p.offset_return.enabled);
    const study::RunSummary with = run_set3(p, study::StudyCase::c2, seed);
    ASSERT_EQ(with.samples, 100000u);
    EXPECT_EQ(with.constraint_violation_samples, 0u) << "seed " << seed;
    p.offset_return.enabled = false;
    expect_outside_only_in(run_set3(p, study::StudyCase::c2, seed), 300.0, 303.0, seed);
  }
}

// Noise Set 3, Table 2's faults, C1 seeds 60 and 90: at the wind ramp out
// of a lull near 155 s the rotor observer's estimate lags, e1 nears its
// bound and the barrier drives alpha_1 to the guard's limit. At the
// paper's 0.07 rad/s^2 e2 = omega_r' - alpha_1 then asks the rotor to
// decelerate at 0.015 rad/s^2 at once, and both runs leave e2's bound
// there (53 and 29 samples in 155.5 to 156.1 s). At mnacc_set3.yaml's
// 0.035 they stay inside, e1 included (docs/mnacc.md, "The guard").
TEST(MnaccLullRamp, KeepsSet3InsideItsConstraintsWithAlpha1BelowE2sBound) {
  for (std::uint64_t seed : {60u, 90u}) {
    control::MnaccParameters p = shipped("mnacc_set3.yaml");
    ASSERT_LT(p.alpha1_limit_rad_s2, p.e2.b_upper);
    const study::RunSummary shipped_limit = run_set3(p, study::StudyCase::c1, seed);
    ASSERT_EQ(shipped_limit.samples, 100000u);
    EXPECT_EQ(shipped_limit.constraint_violation_samples, 0u) << "seed " << seed;
    p.alpha1_limit_rad_s2 = 0.07;
    expect_outside_only_in(run_set3(p, study::StudyCase::c1, seed), 150.0, 159.0, seed);
  }
}

// The law file refuses the detector without the actuator observer it
// corrects, without the pitch's noise, or with a window it cannot hold.
TEST(MnaccLawFile, RefusesAnOffsetReturnDetectorWithoutWhatItNeeds) {
  const plant::Scenario s = plant::load_scenario(WINDPITCH_CONFIG_DIR "/scenarios/fault_free.yaml");
  const std::string path = ::testing::TempDir() + "offset_return.yaml";
  const auto refusal = [&](const std::string& extra) -> std::string {
    std::ofstream(path) << "inherits: " WINDPITCH_CONFIG_DIR "/controller/mnacc_set3.yaml\n" << extra;
    try {
      control::load_mnacc(path, plant::turbine_constants(s.turbine));
    } catch (const config::ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(refusal(""), "");
  const std::string no_observers = "actuator_observer: off\nrotor_observer: off\n";
  EXPECT_NE(refusal(no_observers).find("offset_return"), std::string::npos);
  EXPECT_NE(refusal(no_observers).find("actuator_observer: input_offset"), std::string::npos);
  EXPECT_NE(refusal("offset_return_threshold: 0\n").find("offset_return_threshold"), std::string::npos);
  EXPECT_NE(refusal("actuator_observer_pole_rad_s: 0\n").find("actuator_observer_pole_rad_s"), std::string::npos);
  EXPECT_NE(refusal("offset_return_pitch_noise_deg: 0\n").find("offset_return_pitch_noise_deg"), std::string::npos);
  EXPECT_NE(refusal("offset_return_window_s: 5\n").find("offset_return_window_s"), std::string::npos);
}

// The law exactly as the paper prints it (config/controller/mnacc_as_printed.yaml:
// eq. 18's output, zeta_1(0) = 0, a = e(0), no guard) fails the way
// docs/mnacc.md's pitfalls 1 and 4 predict, from the paper's x(0) with noise Set 1:
// with N(0) = 0 it gives no pitch action, e1 of the true state reaches its
// bound within a second, past it sec^2 means nothing and the Nussbaum gain
// explodes, the output bangs between the blade's limits and the rotor is
// lost (below half its nominal speed: the turbine no longer produces).
TEST(MnaccAsPrinted, LosesTheRotorWithinSecondsAsTheNotesPredict) {
  const plant::Scenario s = plant::load_scenario(WINDPITCH_CONFIG_DIR "/scenarios/fault_free.yaml");
  plant::PlantRuntime p(s, plant::make_wind(s, 0.01), s.noise_seed);
  auto law = control::make_law("mnacc_as_printed", WINDPITCH_CONFIG_DIR "/controller/mnacc_as_printed.yaml",
                               plant::turbine_constants(s.turbine));
  double first_breach_s = -1, largest_gain_in_first_second = 0, lowest_rotor_speed = 1e9;
  const study::RunSummary r = study::run_closed_loop(p, *law, 3000, {}, [&](const study::SampleRecord& x) {
    const control::ControllerSignals& c = x.output->signals;
    const double e1 = x.truth->drivetrain.rotor_speed_rad_s - 162.0 / 95.0;
    if (first_breach_s < 0 && (e1 >= c.e1_upper_rad_s || e1 <= c.e1_lower_rad_s)) first_breach_s = x.time_s;
    if (x.time_s < 1.0) {
      largest_gain_in_first_second = std::max(largest_gain_in_first_second, std::abs(c.nussbaum_gain));
    }
    lowest_rotor_speed = std::min(lowest_rotor_speed, x.truth->drivetrain.rotor_speed_rad_s);
  });
  EXPECT_EQ(r.samples, 3000u);
  EXPECT_GT(first_breach_s, 0.0);
  EXPECT_LT(first_breach_s, 1.0);
  // 1e6 rad per rad/s^3: a millionth of a rad/s^3 of alpha_2 then asks for a
  // radian of pitch; the shipped law's gain stays near N(0.4) = 0.15.
  EXPECT_GT(largest_gain_in_first_second, 1e6);
  EXPECT_GT(r.saturated_samples, 0.9 * 3000);
  EXPECT_LT(lowest_rotor_speed, 0.5 * 162.0 / 95.0);
}

// eq. 10's bounds, which the paper does not give (docs/mnacc.md): L bounds
// |dT_a/dbeta| where the turbine runs (at nominal rotor speed, the pitch that
// holds it, every wind of the default sequence), and T_g,max every generator
// torque it sees (the paper's x(0) and the full-load torque).
TEST(MnaccLawFile, Eq10sBoundsHoldOnTheBenchmark) {
  const plant::Scenario s = plant::load_scenario(WINDPITCH_CONFIG_DIR "/scenarios/single_fault.yaml");
  const control::MnaccParameters p = shipped();
  const plant::TurbineConfig& c = s.turbine.turbine;
  const double wr = turbine::nominal_rotor_speed_rad_s(c.drivetrain, c.generator);
  const double tg = turbine::nominal_generator_torque_nm(c.generator);
  const double needed =
      plant::drivetrain_equilibrium(c.drivetrain, c.drivetrain.efficiency, wr, tg).aerodynamic_torque_nm;
  const auto torque = [&](double wind, double pitch) {
    return c.rotor.blade_count * turbine::blade_torque_nm(*s.turbine.aero, c.rotor.air_density_kg_m3, c.rotor.radius_m,
                                                        c.rotor.blade_count, wr, wind, pitch);
  };
  const auto wind = plant::make_wind(s, c.sample_time_s);
  double low = 1e9, high = 0;
  for (int k = 0; k * c.sample_time_s < s.duration_s; ++k) {
    low = std::min(low, wind->at(k * c.sample_time_s));
    high = std::max(high, wind->at(k * c.sample_time_s));
  }
  double steepest = 0;
  for (double v = low; v <= high; v += 0.1) {
    double lo = deg_to_rad(-2), hi = deg_to_rad(40);  // T_a falls with pitch here
    for (int i = 0; i < 60; ++i) (torque(v, 0.5 * (lo + hi)) > needed ? lo : hi) = 0.5 * (lo + hi);
    const double b = 0.5 * (lo + hi), h = deg_to_rad(0.05);
    steepest = std::max(steepest, std::abs(torque(v, b + h) - torque(v, b - h)) / (2 * h));
  }
  EXPECT_GT(steepest, 1e7);  // the slope is real: -5.9e5 N m/deg = -3.4e7 N m/rad at 17.84 m/s
  EXPECT_LE(steepest, p.plant.torque_pitch_bound_nm_per_rad);
  EXPECT_GE(p.plant.max_generator_torque_nm, s.initial.generator_torque_nm);
  EXPECT_GE(p.plant.max_generator_torque_nm, tg);
}

// The keys that derive a turbine's constants from its file (the NREL 5 MW's
// law file has them) give, on the benchmark turbine, the numbers the paper
// and the benchmark's files write: the derivation is the same turbine
// property, not a new tuning. Both forms of one constant are refused.
TEST(MnaccLawFile, ConstantsDerivedFromTheTurbineFileReproduceTheBenchmarksNumbers) {
  const plant::Scenario s = plant::load_scenario(WINDPITCH_CONFIG_DIR "/scenarios/single_fault.yaml");
  const auto benchmark = plant::turbine_constants(s.turbine);
  const control::MnaccParameters written = shipped();
  const control::MnaccParameters derived =
      control::load_mnacc(WINDPITCH_CONFIG_DIR "/controller/nrel_5mw/mnacc.yaml", benchmark);
  EXPECT_NEAR(derived.rotor_speed_limit_rad_s / written.rotor_speed_limit_rad_s, 1.0, 5e-4);  // 1.736 rad/s
  EXPECT_NEAR(derived.plant.torque_pitch_bound_nm_per_rad / written.plant.torque_pitch_bound_nm_per_rad, 1.0, 0.01);
  EXPECT_NEAR(derived.plant.max_generator_torque_nm / written.plant.max_generator_torque_nm, 1.0, 0.01);
  // Set 3's observer slope, now derived, is the -5.9e5 N m/deg measured at 17.84 m/s before.
  const control::MnaccParameters set3 =
      control::load_mnacc(WINDPITCH_CONFIG_DIR "/controller/mnacc_set3.yaml", benchmark);
  EXPECT_NEAR(set3.nominal_torque_pitch_slope_nm_per_rad * kRadPerDeg, -5.9e5, 0.01 * 5.9e5);

  const std::string path = ::testing::TempDir() + "both.yaml";
  std::ofstream(path) << "inherits: " WINDPITCH_CONFIG_DIR "/controller/mnacc.yaml\nrotor_speed_limit_per_nominal: 1.02\n";
  try {
    control::load_mnacc(path, benchmark);
    FAIL() << "accepted the limit as a number and as a ratio";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("rotor_speed_limit_per_nominal"), std::string::npos) << e.what();
  }
}

// The observer's file errors name the key: it needs the actuator model
// (model_incremental), a negative dT_a/dbeta and its pole.
TEST(MnaccLawFile, RefusesARotorObserverWithoutWhatItNeeds) {
  const plant::Scenario s = plant::load_scenario(WINDPITCH_CONFIG_DIR "/scenarios/fault_free.yaml");
  const std::string path = ::testing::TempDir() + "observer.yaml";
  const auto refusal = [&](const std::string& extra) -> std::string {
    std::ofstream(path) << "inherits: " WINDPITCH_CONFIG_DIR "/controller/mnacc.yaml\nrotor_observer: speed\n"
                        << "rotor_observer_pole_rad_s: 5\n"
                        << extra;
    try {
      control::load_mnacc(path, plant::turbine_constants(s.turbine));
    } catch (const config::ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(refusal("").find("nominal_torque_pitch_slope_nm_per_deg"), std::string::npos);
  EXPECT_NE(refusal("nominal_torque_pitch_slope_nm_per_deg: 5.0e5\n").find("nominal_torque_pitch_slope"),
            std::string::npos);
  EXPECT_NE(refusal("nominal_torque_pitch_slope_nm_per_deg: -5.9e5\noutput: incremental\n").find("model_incremental"),
            std::string::npos);
  EXPECT_EQ(refusal("nominal_torque_pitch_slope_nm_per_deg: -5.9e5\n"), "");
  EXPECT_NE(refusal("nominal_torque_pitch_slope_nm_per_deg: -5.9e5\nrotor_observer_pole_rad_s: 0\n")
                .find("rotor_observer_pole_rad_s"),
            std::string::npos);
  EXPECT_NE(refusal("rotor_observer: always\n").find("rotor_observer"), std::string::npos);
}

}  // namespace
