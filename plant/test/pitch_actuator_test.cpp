#include "windpitch/plant/pitch_actuator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "windpitch/plant/rk4.hpp"

namespace {

using namespace windpitch::plant;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

struct StepResponse {
  double overshoot;   // (peak - final) / final
  double peak_time_s;
  double final_rad;
};

// A 1 deg step of the reference from rest, with no rate limit.
StepResponse step_response(const ActuatorFaults& faults) {
  PitchActuatorParameters p;
  p.max_rate_rad_s = 0;
  const ActuatorDynamics d = actuator_dynamics(p, faults);
  ActuatorState x;
  double peak = 0, peak_time = 0;
  const double h = 1e-4;
  for (int i = 1; i <= 100000; ++i) {  // 10 s
    const State<2> s = rk4_step(State<2>{x.pitch_rad, x.rate_rad_s}, h, [&](const State<2>& y) {
      return actuator_derivative(d, faults, {y[0], y[1]}, 1.0 * kDeg);
    });
    x = apply_limits(p, {s[0], s[1]});
    if (x.pitch_rad > peak) {
      peak = x.pitch_rad;
      peak_time = i * h;
    }
  }
  return {(peak - x.pitch_rad) / x.pitch_rad, peak_time, x.pitch_rad};
}

struct Row {
  const char* name;
  double alpha_f1, alpha_f2;
  double omega_n, zeta;  // benchmark.md's table
};

void PrintTo(const Row& row, std::ostream* os) { *os << row.name; }

class ActuatorCondition : public ::testing::TestWithParam<Row> {};

TEST_P(ActuatorCondition, StepResponseHasTheTablesFrequencyAndDamping) {
  const Row row = GetParam();
  ActuatorFaults f;
  f.alpha_f1 = row.alpha_f1;
  f.alpha_f2 = row.alpha_f2;
  // The indicator pair reproduces the condition's row (to 0.01, benchmark.md).
  const ActuatorDynamics d = actuator_dynamics(PitchActuatorParameters{}, f);
  const double wn = std::sqrt(d.stiffness_rad2_s2), zeta = d.damping_rad_s / (2 * wn);
  EXPECT_NEAR(wn, row.omega_n, 0.02) << row.name;
  EXPECT_NEAR(zeta, row.zeta, 0.01) << row.name;
  // Its simulated step response has the overshoot exp(-zeta pi / sqrt(1 -
  // zeta^2)) and the peak time pi / (w_n sqrt(1 - zeta^2)) of that w_n, zeta.
  const StepResponse r = step_response(f);
  const double damped = std::sqrt(1 - zeta * zeta);
  EXPECT_NEAR(r.final_rad, 1.0 * kDeg, 1e-6);
  EXPECT_NEAR(r.overshoot, std::exp(-zeta * kPi / damped), 1e-3) << row.name;
  EXPECT_NEAR(r.peak_time_s / (kPi / (wn * damped)), 1.0, 2e-3) << row.name;
}

INSTANTIATE_TEST_SUITE_P(Benchmark, ActuatorCondition,
                         ::testing::Values(Row{"normal", 0, 0, 11.11, 0.6}, Row{"pump_wear", 0.63, 0.30, 7.27, 0.75},
                                           Row{"hydraulic_leak", 1, 0.88, 3.42, 0.9},
                                           Row{"high_air_content", 0.81, 1, 5.73, 0.45}),
                         [](const auto& p) { return std::string(p.param.name); });

TEST(PitchActuator, BiasAndEffectivenessActOnTheReferenceAsEquationFiveSays) {
  ActuatorFaults f;
  f.bias_rad = 10 * kDeg;
  f.effectiveness = 0.7;
  const StepResponse r = step_response(f);  // reference 1 deg
  EXPECT_NEAR(r.final_rad, 0.7 * 1.0 * kDeg + 10 * kDeg, 1e-6);
}

TEST(PitchActuator, TheBladeStaysInsideItsRangeAndRate) {
  PitchActuatorParameters p;
  ActuatorState x = apply_limits(p, {100 * kDeg, 5.0});
  EXPECT_DOUBLE_EQ(x.pitch_rad, p.max_pitch_rad);
  EXPECT_LE(x.rate_rad_s, 0.0);
  x = apply_limits(p, {-10 * kDeg, -5.0});
  EXPECT_DOUBLE_EQ(x.pitch_rad, p.min_pitch_rad);
  EXPECT_GE(x.rate_rad_s, 0.0);
  x = apply_limits(p, {10 * kDeg, 1.0});
  EXPECT_DOUBLE_EQ(x.rate_rad_s, p.max_rate_rad_s);
}

}  // namespace

namespace {

// The steady pitch for a 1 deg reference under a fault.
double steady_pitch(ActuatorFaultModel model, const ActuatorFaults& f) {
  PitchActuatorParameters p;
  p.max_rate_rad_s = 0;
  p.min_pitch_rad = -1.0;  // room below zero, to see a reversed response
  p.fault_model = model;
  const ActuatorDynamics d = actuator_dynamics(p, f);
  ActuatorState x;
  for (int i = 0; i < 200000; ++i) {
    const State<2> s = rk4_step(State<2>{x.pitch_rad, x.rate_rad_s}, 1e-4, [&](const State<2>& y) {
      return actuator_derivative(d, f, {y[0], y[1]}, 1.0 * kDeg);
    });
    x = apply_limits(p, {s[0], s[1]});
  }
  return x.pitch_rad / kDeg;
}

TEST(ActuatorFaultModel, ThePapersEquationsScaleABiasUnderPumpWear) {
  ActuatorFaults f;
  f.bias_rad = 15 * kDeg;
  f.alpha_f1 = 0.63;
  f.alpha_f2 = 0.30;  // Table 3, first period
  const double wn2 = 11.11 * 11.11, d = 0.63 * (3.42 * 3.42 - wn2);
  EXPECT_NEAR(steady_pitch(ActuatorFaultModel::paper, f), 1.0 + 15.0 * wn2 / (wn2 + d), 1e-3);  // ~36 deg
  EXPECT_NEAR(steady_pitch(ActuatorFaultModel::benchmark, f), 16.0, 1e-3);
}

TEST(ActuatorFaultModel, ThePapersEquationsReverseAHalfEffectiveActuatorWithHighAirContent) {
  ActuatorFaults f;
  f.effectiveness = 0.5;
  f.alpha_f1 = 0.81;
  f.alpha_f2 = 1.0;  // Table 3, second period
  const double wn2 = 11.11 * 11.11, d = 0.81 * (3.42 * 3.42 - wn2);
  EXPECT_NEAR(steady_pitch(ActuatorFaultModel::paper, f), (0.5 * wn2 + d) / (wn2 + d), 1e-3);  // negative
  EXPECT_LT(steady_pitch(ActuatorFaultModel::paper, f), 0.0);
  EXPECT_NEAR(steady_pitch(ActuatorFaultModel::benchmark, f), 0.5, 1e-3);
}

}  // namespace
