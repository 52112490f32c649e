#include "windpitch/plant/drivetrain.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "windpitch/turbine/aero_table.hpp"

namespace {

using namespace windpitch;
using namespace windpitch::plant;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct Bench {
  turbine::DriveTrainParameters drive;
  turbine::RotorParameters rotor;
  turbine::GeneratorParameters generator;
  turbine::AeroTable table = turbine::AeroTable::load_csv(WINDPITCH_CQ_TABLE);

  double aero_torque(double rotor_speed, double wind, double pitch) const {
    return rotor.blade_count * turbine::blade_torque_nm(table, rotor.air_density_kg_m3, rotor.radius_m, rotor.blade_count,
                                               rotor_speed, wind, pitch);
  }
  // The collective pitch that gives `torque` at this speed and wind, by bisection.
  double pitch_for(double torque, double rotor_speed, double wind) const {
    double lo = 0.0, hi = 30.0 * kDeg;  // T_a falls with pitch here
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (lo + hi);
      (aero_torque(rotor_speed, wind, mid) > torque ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
};

TEST(SteadyState, NominalSpeedAt17_84MetresPerSecondNeedsAbout11Degrees) {
  const Bench b;
  const double wr = turbine::nominal_rotor_speed_rad_s(b.drive, b.generator);
  const double tg = turbine::nominal_generator_torque_nm(b.generator);
  EXPECT_NEAR(tg, 30.23e3, 10.0);
  const auto eq = drivetrain_equilibrium(b.drive, b.drive.efficiency, wr, tg);
  EXPECT_NEAR(eq.aerodynamic_torque_nm, 3.68e6, 0.01e6);  // benchmark.md
  const double pitch = b.pitch_for(eq.aerodynamic_torque_nm, wr, 17.84);
  EXPECT_NEAR(pitch / kDeg, 11.2, 0.3);
  // dT_a/dbeta there is about -5.9e5 N m per degree (benchmark.md).
  const double slope = (b.aero_torque(wr, 17.84, pitch + 0.05 * kDeg) - b.aero_torque(wr, 17.84, pitch - 0.05 * kDeg)) /
                       0.1;
  EXPECT_NEAR(slope, -5.9e5, 0.3e5);
  // And the equilibrium is one: every derivative is zero there.
  const auto r = drivetrain_rates(b.drive, b.drive.efficiency, eq.state, eq.aerodynamic_torque_nm, tg);
  EXPECT_NEAR(r.rotor_acceleration_rad_s2, 0.0, 1e-9);
  EXPECT_NEAR(r.generator_acceleration_rad_s2, 0.0, 1e-9);
  EXPECT_NEAR(r.torsion_rate_rad_s, 0.0, 1e-12);
}

// State: w_r, w_g, th, and the integral of the power balance.
State<4> with_power(const Bench& b, const State<4>& s, double ta, double tg) {
  const DriveTrainState x{s[0], s[1], s[2]};
  const auto r = drivetrain_rates(b.drive, b.drive.efficiency, x, ta, tg);
  return {r.rotor_acceleration_rad_s2, r.generator_acceleration_rad_s2, r.torsion_rate_rad_s,
          drivetrain_power_balance_w(b.drive, b.drive.efficiency, x, ta, tg)};
}

State<4> simulate(const Bench& b, double h, double seconds) {
  // Off equilibrium: the generator 3 % fast and the shaft untwisted, so the
  // torsional mode rings.
  State<4> s{1.7, 1.03 * 95 * 1.7, 0.0, 0.0};
  const double ta = 3.6e6, tg = 30e3;
  const int steps = static_cast<int>(std::lround(seconds / h));
  for (int i = 0; i < steps; ++i) s = rk4_step(s, h, [&](const State<4>& x) { return with_power(b, x, ta, tg); });
  return s;
}

TEST(DriveTrain, StoredEnergyChangesByExactlyThePowerBalance) {
  const Bench b;
  const State<4> start{1.7, 1.03 * 95 * 1.7, 0.0, 0.0};
  const State<4> end = simulate(b, 1e-3, 5.0);
  const double e0 = drivetrain_energy_j(b.drive, b.drive.efficiency, {start[0], start[1], start[2]});
  const double e1 = drivetrain_energy_j(b.drive, b.drive.efficiency, {end[0], end[1], end[2]});
  ASSERT_GT(std::abs(end[3]), 1e5);  // something happened
  EXPECT_NEAR(e1 - e0, end[3], 1e-7 * std::abs(end[3]));
}

TEST(DriveTrain, OneMillisecondStepsConvergeToAFinerStepAtFourthOrder) {
  const Bench b;
  const State<4> fine = simulate(b, 1e-4, 2.0);
  const State<4> one_ms = simulate(b, 1e-3, 2.0);
  const State<4> two_ms = simulate(b, 2e-3, 2.0);
  // Generator speed: the 1 ms error is five orders below the smallest sensor
  // noise of the paper's Table 4 (0.5 rad/s).
  const double error_1ms = std::abs(one_ms[1] - fine[1]);
  const double error_2ms = std::abs(two_ms[1] - fine[1]);
  EXPECT_LT(error_1ms, 5e-6);
  EXPECT_LT(std::abs(one_ms[0] - fine[0]), 1e-8);  // rotor speed [rad/s]
  // Halving the step divides the error by about 2^4 = 16: RK4 works as RK4.
  EXPECT_GT(error_2ms / error_1ms, 12.0);
  EXPECT_LT(error_2ms / error_1ms, 20.0);
}

}  // namespace
