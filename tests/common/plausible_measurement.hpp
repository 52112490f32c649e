#pragma once
// A plausible Measurement of the benchmark turbine at rated speed and power,
// sample `sequence` of turbine `turbine_id`: what a stranger on the bus would
// send to pass every range check.

#include <cstdint>

#include "windpitch/msg/windpitch.hpp"

namespace windpitch::test {

inline msg::Measurement plausible_measurement(std::uint32_t turbine_id, std::uint64_t sequence) {
  msg::Measurement m{};
  m.turbine_id = turbine_id;
  m.sample_sequence = sequence;
  m.sim_time_s = static_cast<double>(sequence) * 0.01;  // 100 Hz [s]
  m.rotor_speed_rad_s = 162.0 / 95.0;                   // omega_nom [rad/s]
  m.generator_speed_rad_s = 162.0;                      // [rad/s]
  m.pitch_rad = {0.1, 0.1, 0.1};
  m.generator_torque_nm = 30234;                        // P_nom / omega_g [N m]
  m.electrical_power_w = 4.8e6;
  m.wind_speed_m_s = 18;
  m.pitch_reference_applied_rad = {0.1, 0.1, 0.1};
  return m;
}

}  // namespace windpitch::test
