// One MNACC step from the paper's x(0), with the laws' library alone: the
// turbine's constants are the benchmark's (core/) and the healthy actuator of
// config/turbine/benchmark_4p8mw.yaml, the law's file is the shipped one.
// Prints the pitch reference [rad] and e1 [rad/s] of the step.

#include <cmath>
#include <cstdio>
#include <exception>

#include "windpitch/control/law_config.hpp"
#include "windpitch/units.hpp"

int main() {
  using namespace windpitch;
  turbine::TurbineConstants t;  // the benchmark's drive train, rotor, generator
  t.actuator_natural_frequency_rad_s = 11.11;
  t.actuator_damping_ratio = 0.6;
  t.max_pitch_rate_rad_s = deg_to_rad(8.0);
  t.min_pitch_rad = deg_to_rad(-2.0);
  t.max_pitch_rad = deg_to_rad(90.0);
  t.sample_time_s = 0.01;
  try {
    auto law = control::make_law("mnacc", WINDPITCH_CONFIG_DIR "/controller/mnacc.yaml", t);
    // x(0) of Section 8.1: omega_r, omega_g, beta, T_g; P_g = eta_g omega_g T_g.
    const double pitch = deg_to_rad(3.0), torque = 32107.0, generator_speed = 164.87;
    const control::ControllerInput in{0.0,    1.7355, generator_speed, {pitch, pitch, pitch},
                                      torque, t.generator.efficiency * generator_speed * torque};
    law->reset(in);
    const control::ControllerOutput out = law->step(in, t.sample_time_s);
    std::printf("{\"pitch_reference_rad\": %.17g, \"e1_rad_s\": %.17g}\n", out.pitch_reference_rad[0],
                out.signals.e1_rad_s);
    return std::isfinite(out.pitch_reference_rad[0]) ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "one_mnacc_step: %s\n", e.what());
    return 2;
  }
}
