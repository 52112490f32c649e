#pragma once
// Sensors: every measured signal is the true one plus Gaussian noise with the
// standard deviations of the paper's Table 4 (Set 1, 2 or 3), drawn from one
// seeded source in a fixed order, so a run is reproduced exactly by its seed.

#include <array>
#include <cstdint>

#include "windpitch/random.hpp"

namespace windpitch::plant {

struct NoiseStandardDeviations {
  double rotor_speed_rad_s = 0;
  double generator_speed_rad_s = 0;
  double generator_torque_nm = 0;
  double pitch_rad = 0;
  double wind_m_s = 0;  // not in the paper; the anemometer's own noise
};

// Table 4. Set 0 is noise-free. Throws std::invalid_argument for another set.
NoiseStandardDeviations paper_noise_set(int set);

struct SensorParameters {
  NoiseStandardDeviations noise;
  double anemometer_offset_m_s = 1.5;   // the benchmark's anemometer reads this much high
  double generator_efficiency = 0.98;   // P_g,s = eta_g omega_g,s T_g,s
};

struct MeasuredSignals {
  double rotor_speed_rad_s = 0;
  double generator_speed_rad_s = 0;
  std::array<double, 3> pitch_rad{};
  double generator_torque_nm = 0;
  double electrical_power_w = 0;
  double wind_speed_m_s = 0;
  // The reference the pitch drives follow (their echo of the setpoint, a
  // digital value: no noise) [rad]. A standby controller's actuator model
  // follows it, so that it takes over without a jump.
  std::array<double, 3> pitch_reference_applied_rad{};
};

struct TrueSignals {
  double rotor_speed_rad_s = 0;
  double generator_speed_rad_s = 0;
  std::array<double, 3> pitch_rad{};
  double generator_torque_nm = 0;
  double hub_wind_m_s = 0;
};

class Sensors {
 public:
  Sensors(SensorParameters p, std::uint64_t seed) : p_(p), noise_(seed) {}
  // Seven draws per call, in the order of the fields. Allocates nothing.
  MeasuredSignals measure(const TrueSignals& truth);

 private:
  SensorParameters p_;
  GaussianSource noise_;
};

}  // namespace windpitch::plant
