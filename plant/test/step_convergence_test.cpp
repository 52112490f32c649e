// The plant's integration step is chosen by convergence, not by habit: the
// whole Turbine::step (every state, the actuators' limits, shear and tower
// shadow, every fault of the paper's single-fault scenario) with the shipped
// sub-steps stays within a tolerance of the same run with sub-steps of
// 0.1 ms (0.01 ms where a blade meets a limit), all 1000 s long. The pitch follows a PI law on the true
// generator speed, as the benchmark's baseline, so the run covers the
// operating range the laws are tested in.
//
// The tolerances are what the step may cost next to what matters: the
// sensors' noise (Table 4, Set 1: 0.025 rad/s on the rotor speed, 0.2 deg on
// the pitch) and the PM resolution the paper reports (0.01 %).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "windpitch/plant/setup.hpp"
#include "windpitch/plant/turbine.hpp"

namespace {

using namespace windpitch;
using namespace windpitch::plant;

struct Deviation {
  double rotor_speed_rad_s = 0, pitch_rad = 0, power_percent = 0, torsion_rad = 0;
};

struct Steps {
  int substeps, at_limits;
};

std::vector<TurbineTruth> run(const Scenario& s, Steps steps) {
  TurbineConfig config = s.turbine.turbine;
  config.substeps = steps.substeps;
  config.substeps_at_limits = steps.at_limits;
  Turbine t(config, s.turbine.aero, make_wind(s, config.sample_time_s), FaultSchedule(s.faults), s.initial);
  const double dt = config.sample_time_s, nominal_wg = config.generator.nominal_speed_rad_s;
  double integral = 0;
  std::vector<TurbineTruth> out;
  const auto samples = static_cast<int>(std::lround(s.duration_s / dt));
  out.reserve(static_cast<std::size_t>(samples));
  for (int k = 0; k < samples; ++k) {
    const double e = t.truth().drivetrain.generator_speed_rad_s - nominal_wg;
    integral += e * dt;
    const double ref = std::clamp(s.initial.pitch_rad + deg_to_rad(4.0) * e + deg_to_rad(1.0) * integral,
                                  deg_to_rad(-2.0), deg_to_rad(90.0));
    t.step({ref, ref, ref});
    out.push_back(t.truth());
  }
  return out;
}

Deviation largest_deviation(const std::vector<TurbineTruth>& a, const std::vector<TurbineTruth>& b, double rated_w) {
  Deviation d;
  for (std::size_t k = 0; k < a.size(); ++k) {
    d.rotor_speed_rad_s = std::max(d.rotor_speed_rad_s, std::abs(a[k].drivetrain.rotor_speed_rad_s -
                                                                 b[k].drivetrain.rotor_speed_rad_s));
    d.torsion_rad = std::max(d.torsion_rad, std::abs(a[k].drivetrain.torsion_angle_rad - b[k].drivetrain.torsion_angle_rad));
    d.power_percent = std::max(d.power_percent, 100 * std::abs(a[k].electrical_power_w - b[k].electrical_power_w) / rated_w);
    for (int i = 0; i < 3; ++i) {
      d.pitch_rad = std::max(d.pitch_rad, std::abs(a[k].blades[i].pitch_rad - b[k].blades[i].pitch_rad));
    }
  }
  return d;
}

TEST(TurbineStep, ShippedSubStepsConvergeToATenthOfAMillisecond) {
  const Scenario s = load_scenario(std::string(WINDPITCH_CONFIG_DIR) + "/scenarios/single_fault.yaml");
  const Steps shipped{s.turbine.turbine.substeps, s.turbine.turbine.substeps_at_limits};
  const Steps reference{100, 10};  // 0.1 ms, 0.01 ms where a limit is met
  ASSERT_LE(10 * shipped.substeps * shipped.at_limits, reference.substeps * reference.at_limits)
      << "the reference must be at least ten times finer";
  const auto fine = run(s, reference);
  const double rated_w = s.turbine.turbine.generator.rated_power_w;
  // The shipped steps, and what they are chosen against: uniform steps, with
  // or without the finer ones at the limits.
  for (const Steps steps : {shipped, Steps{1, 1}, Steps{5, 1}, Steps{10, 1}, Steps{1, 5}, Steps{1, 10}}) {
    const Deviation d = largest_deviation(run(s, steps), fine, rated_w);
    const bool is_shipped = steps.substeps == shipped.substeps && steps.at_limits == shipped.at_limits;
    std::printf("%2d sub-step(s) of %.1f ms, %2d at a limit%s: rotor speed %.3g rad/s, pitch %.3g rad, power %.3g %% "
                "of rated, torsion %.3g rad\n",
                steps.substeps, 1e3 * s.turbine.turbine.sample_time_s / steps.substeps, steps.at_limits,
                is_shipped ? " (shipped)" : "", d.rotor_speed_rad_s, d.pitch_rad, d.power_percent, d.torsion_rad);
    if (!is_shipped) continue;
    EXPECT_LT(d.rotor_speed_rad_s, 0.025 / 100) << "a hundredth of the rotor-speed noise";
    EXPECT_LT(d.pitch_rad, deg_to_rad(0.2) / 100) << "a hundredth of the pitch noise";
    EXPECT_LT(d.power_percent, 0.01 / 10) << "a tenth of the PM resolution";
  }
}

}  // namespace
