#include "windpitch/plant/turbine.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "windpitch/plant/command_guard.hpp"
#include "windpitch/plant/sensors.hpp"

namespace {

using namespace windpitch;
using namespace windpitch::plant;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::shared_ptr<const turbine::AeroTable> table() {
  static const auto t = std::make_shared<const turbine::AeroTable>(turbine::AeroTable::load_csv(WINDPITCH_CQ_TABLE));
  return t;
}

TurbineConfig uniform_wind_config() {
  TurbineConfig c;
  c.wind_geometry.shear = false;
  c.wind_geometry.tower_shadow = false;
  return c;
}

InitialCondition nominal_start(double pitch_rad) {
  InitialCondition x0;
  x0.rotor_speed_rad_s = 162.0 / 95.0;
  x0.generator_speed_rad_s = 162.0;
  x0.generator_torque_nm = turbine::nominal_generator_torque_nm(turbine::GeneratorParameters{});
  x0.pitch_rad = pitch_rad;
  return x0;
}

std::array<double, 3> collective(double pitch_rad) { return {pitch_rad, pitch_rad, pitch_rad}; }

TEST(Turbine, HoldsNominalSpeedAtAbout11DegreesIn17_84MetresPerSecond) {
  const auto wind = std::make_shared<const WindSeries>(WindSeries::constant(17.84));
  // The pitch that makes the rotor's acceleration zero at nominal speed.
  double lo = 5 * kDeg, hi = 20 * kDeg;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    Turbine t(uniform_wind_config(), table(), wind, {}, nominal_start(mid));
    (t.truth().rotor_acceleration_rad_s2 > 0 ? lo : hi) = mid;
  }
  const double pitch = 0.5 * (lo + hi);
  EXPECT_NEAR(pitch / kDeg, 11.2, 0.3);
  // Held there for 60 s, the rotor stays at nominal speed and the electrical
  // power at rated.
  Turbine t(uniform_wind_config(), table(), wind, {}, nominal_start(pitch));
  for (int i = 0; i < 6000; ++i) t.step(collective(pitch));
  EXPECT_NEAR(t.truth().drivetrain.rotor_speed_rad_s, 162.0 / 95.0, 1e-4);
  EXPECT_NEAR(t.truth().electrical_power_w, 4.8e6, 5e3);
  EXPECT_NEAR(t.truth().blades[0].pitch_rad, pitch, 1e-9);
}

TEST(Turbine, BladeAeroProfileChangeScalesTheAerodynamicTorqueExactly) {
  const auto wind = std::make_shared<const WindSeries>(WindSeries::constant(17.84));
  FaultSchedule bapc({{FaultKind::blade_aero_profile, 0, 1e9, 0, 0.9, 0}});
  Turbine healthy(TurbineConfig{}, table(), wind, {}, InitialCondition{});
  Turbine faulty(TurbineConfig{}, table(), wind, bapc, InitialCondition{});
  healthy.step(collective(3 * kDeg));  // faults take effect from the first step
  faulty.step(collective(3 * kDeg));
  // Same state after the first step would need the same torque; compare the
  // torque each gives at the initial state instead.
  Turbine h0(TurbineConfig{}, table(), wind, {}, InitialCondition{});
  Turbine f0(TurbineConfig{}, table(), wind, bapc, InitialCondition{});
  EXPECT_NEAR(f0.truth().aerodynamic_torque_nm / h0.truth().aerodynamic_torque_nm, 0.9, 1e-12);
  EXPECT_LT(faulty.truth().drivetrain.rotor_speed_rad_s, healthy.truth().drivetrain.rotor_speed_rad_s);
}

// The generator equation of benchmark.md, written out here (not the
// library's drivetrain_rates): J_g dw_g/dt = (eta K / N) th + (eta B_dt / N) w_r
// - (eta B_dt / N^2 + B_g) w_g - T_g.
double benchmark_generator_acceleration(double eta, const TurbineTruth& x) {
  const double jg = 390.0, k = 2.7e9, b = 775.49, bg = 45.6, n = 95.0;
  const double wr = x.drivetrain.rotor_speed_rad_s, wg = x.drivetrain.generator_speed_rad_s;
  return (eta * k / n * x.drivetrain.torsion_angle_rad + eta * b / n * wr - (eta * b / (n * n) + bg) * wg -
          x.generator_torque_nm) /
         jg;
}

// The generator's acceleration over one 1 us step of the whole turbine, from
// the paper's x(0), with the drive-train efficiency the schedule gives.
double generator_acceleration_over_one_microsecond(const FaultSchedule& faults, TurbineTruth* start) {
  const auto wind = std::make_shared<const WindSeries>(WindSeries::constant(17.84));
  TurbineConfig c;
  c.sample_time_s = 1e-6;
  c.substeps = 1;
  Turbine t(c, table(), wind, faults, InitialCondition{});
  *start = t.truth();
  t.step(collective(3 * kDeg));
  return (t.truth().drivetrain.generator_speed_rad_s - start->drivetrain.generator_speed_rad_s) / c.sample_time_s;
}

// The efficiency fault (the paper's 5 % loss) changes the generator's
// acceleration by what the generator equation says, through Turbine::step;
// eta is not in the rotor's equation, so the rotor does not see it at once.
TEST(Turbine, DrivetrainEfficiencyLossActsThroughTheGeneratorEquation) {
  const double healthy_eta = 0.97, faulty_eta = 0.97 * 0.95;
  TurbineTruth healthy_start, faulty_start;
  const double healthy = generator_acceleration_over_one_microsecond({}, &healthy_start);
  const double faulty = generator_acceleration_over_one_microsecond(
      FaultSchedule({{FaultKind::drivetrain_efficiency, 0, 1e9, 0, faulty_eta, 0}}), &faulty_start);
  EXPECT_DOUBLE_EQ(faulty_start.faults.drivetrain_efficiency, faulty_eta);
  // Over 1 us the finite difference is the derivative to within
  // d2w_g/dt2 h / 2, about 1e-4 rad/s^2 here (T_g settles at 50 rad/s).
  EXPECT_NEAR(healthy, benchmark_generator_acceleration(healthy_eta, healthy_start), 1e-3);
  EXPECT_NEAR(faulty, benchmark_generator_acceleration(faulty_eta, faulty_start), 1e-3);
  // The loss takes about 5 rad/s^2 off the generator's acceleration: far more
  // than the tolerance, so a generator equation without eta fails above.
  EXPECT_LT(faulty - healthy, -1.0);
  EXPECT_DOUBLE_EQ(faulty_start.rotor_acceleration_rad_s2, healthy_start.rotor_acceleration_rad_s2);
}

// Turbine::step as a whole (drive train, generator, three actuators, the
// aerodynamics, the wind at the sub-step times) converges at RK4's fourth
// order: halving the sub-step divides the error by about 16. Off equilibrium
// (the paper's x(0)), with a small pitch step that keeps the blades below
// their rate limit (its clamp is not smooth), in uniform wind (the tower
// shadow is not smooth in azimuth either: with it the rotor speed converges
// at about second order). The generator torque's transient from x(0) is over
// within 0.2 s, so its error is at rounding level after 2 s and is not used.
State<4> turbine_after(int substeps, const TurbineConfig& base) {
  const auto wind = std::make_shared<const WindSeries>(WindSeries::constant(17.84));
  TurbineConfig c = base;
  c.substeps = substeps;
  Turbine t(c, table(), wind, {}, InitialCondition{});
  for (int i = 0; i < 200; ++i) t.step(collective(3.5 * kDeg));  // 2 s
  const TurbineTruth& x = t.truth();
  return {x.drivetrain.rotor_speed_rad_s, x.drivetrain.generator_speed_rad_s, x.drivetrain.torsion_angle_rad,
          x.blades[0].pitch_rad};
}

TEST(Turbine, TheWholeStepConvergesAtFourthOrder) {
  const TurbineConfig uniform = uniform_wind_config();
  const State<4> fine = turbine_after(80, uniform);
  const State<4> coarse = turbine_after(2, uniform), half = turbine_after(4, uniform);
  const char* names[] = {"rotor speed", "generator speed", "torsion", "pitch"};
  for (std::size_t i = 0; i < 4; ++i) {
    const double coarse_error = std::abs(coarse[i] - fine[i]), half_error = std::abs(half[i] - fine[i]);
    ASSERT_GT(coarse_error, 0.0) << names[i];
    EXPECT_GT(coarse_error / half_error, 12.0) << names[i];
    EXPECT_LT(coarse_error / half_error, 20.0) << names[i];
  }
  // The shipped 1 ms sub-step with the shipped wind geometry: the generator
  // speed within 1e-5 rad/s of a 0.1 ms solution, five orders below the
  // paper's smallest sensor noise (0.5 rad/s).
  const TurbineConfig shipped;
  EXPECT_LT(std::abs(turbine_after(10, shipped)[1] - turbine_after(100, shipped)[1]), 1e-5);
}

struct Recording {
  std::vector<double> signals;
};

Recording record(std::uint64_t noise_seed, int noise_set, int steps = 2000) {
  TurbulenceSettings s;
  const auto wind = std::make_shared<const WindSeries>(WindSeries::turbulent(s, 57.5, steps * 0.01, 0.01));
  Turbine t(TurbineConfig{}, table(), wind, {}, InitialCondition{});
  SensorParameters sp;
  sp.noise = paper_noise_set(noise_set);
  Sensors sensors(sp, noise_seed);
  Recording r;
  for (int i = 0; i < steps; ++i) {
    const auto& x = t.truth();
    const MeasuredSignals m =
        sensors.measure({x.drivetrain.rotor_speed_rad_s, x.drivetrain.generator_speed_rad_s,
                         {x.blades[0].pitch_rad, x.blades[1].pitch_rad, x.blades[2].pitch_rad},
                         x.generator_torque_nm, x.hub_wind_m_s});
    r.signals.push_back(m.rotor_speed_rad_s - x.drivetrain.rotor_speed_rad_s);
    r.signals.push_back(m.generator_speed_rad_s);
    r.signals.push_back(m.pitch_rad[1]);
    t.step(collective(12 * kDeg));
  }
  return r;
}

TEST(Reproducibility, TheSameSeedGivesABitIdenticalRun) {
  const Recording a = record(7, 1), b = record(7, 1);
  ASSERT_EQ(a.signals.size(), b.signals.size());
  EXPECT_EQ(std::memcmp(a.signals.data(), b.signals.data(), a.signals.size() * sizeof(double)), 0);
}

TEST(Reproducibility, AnotherSeedGivesOtherNoiseWithTheConfiguredDeviation) {
  const Recording a = record(7, 1, 20000), b = record(8, 1, 20000);
  EXPECT_NE(a.signals, b.signals);
  // Rotor speed noise (every third value): sigma 0.002 rad/s in Set 1.
  double sum = 0, sum2 = 0;
  int n = 0;
  for (std::size_t i = 0; i < a.signals.size(); i += 3, ++n) {
    sum += a.signals[i];
    sum2 += a.signals[i] * a.signals[i];
  }
  const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(sigma, 0.002, 0.002 * 0.03);  // 20000 draws: 3 % is about six standard errors
  EXPECT_NEAR(mean, 0.0, 0.002 * 0.05);
}

TEST(Robustness, NoCommandDrivesTheStateToNanOrInfinity) {
  const auto wind = std::make_shared<const WindSeries>(WindSeries::constant(17.84));
  Turbine t(TurbineConfig{}, table(), wind, {}, InitialCondition{});
  CommandGuard guard(ReferenceLimits{}, collective(3 * kDeg));
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const std::array<std::array<double, 3>, 5> commands{{{nan, 0, 0}, {inf, inf, inf}, {-inf, 0, 0}, {1e300, 1e300, 1e300},
                                                        {-1e300, 5, 0}}};
  for (int i = 0; i < 3000; ++i) {
    guard.accept(commands[static_cast<std::size_t>(i) % commands.size()]);
    t.step(guard.reference());
    const auto& x = t.truth();
    ASSERT_TRUE(std::isfinite(x.drivetrain.rotor_speed_rad_s) && std::isfinite(x.drivetrain.generator_speed_rad_s) &&
                std::isfinite(x.aerodynamic_torque_nm))
        << "step " << i;
    for (const auto& b : x.blades) {
      ASSERT_GE(b.pitch_rad, -2 * kDeg - 1e-12);
      ASSERT_LE(b.pitch_rad, 90 * kDeg + 1e-12);
    }
  }
  EXPECT_EQ(guard.rejected(), 1800u);
  EXPECT_EQ(guard.clamped(), 1200u);
}

TEST(Robustness, ExtremeWindKeepsTheStateFinite) {
  for (double v : {0.0, 0.5, 45.0, 80.0}) {
    const auto wind = std::make_shared<const WindSeries>(WindSeries::constant(v));
    Turbine t(TurbineConfig{}, table(), wind, {}, InitialCondition{});
    for (int i = 0; i < 6000; ++i) t.step(collective(i % 2 ? 90 * kDeg : -2 * kDeg));
    EXPECT_TRUE(std::isfinite(t.truth().drivetrain.rotor_speed_rad_s)) << v << " m/s";
    EXPECT_TRUE(std::isfinite(t.truth().electrical_power_w)) << v << " m/s";
  }
}

TEST(CommandGuard, ClampsToTheReferenceRangeAndRejectsWhatIsNotFinite) {
  ReferenceLimits wide{-30 * kDeg, 90 * kDeg};
  CommandGuard g(wide, collective(0.0));
  EXPECT_EQ(g.accept(collective(-8 * kDeg)), CommandVerdict::applied);  // outside the blade's range, inside the reference's
  EXPECT_DOUBLE_EQ(g.reference()[0], -8 * kDeg);
  EXPECT_EQ(g.accept(collective(-40 * kDeg)), CommandVerdict::clamped);
  EXPECT_DOUBLE_EQ(g.reference()[2], -30 * kDeg);
  EXPECT_EQ(g.accept({0.1, std::numeric_limits<double>::quiet_NaN(), 0.1}), CommandVerdict::rejected);
  EXPECT_DOUBLE_EQ(g.reference()[0], -30 * kDeg);  // the last good one is kept
}

}  // namespace
