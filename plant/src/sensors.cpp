#include "windpitch/plant/sensors.hpp"

#include <stdexcept>
#include <string>

#include "windpitch/units.hpp"

namespace windpitch::plant {

NoiseStandardDeviations paper_noise_set(int set) {
  NoiseStandardDeviations n;
  switch (set) {
    case 0:
      return n;
    case 1:
      n = {0.002, 0.5, 90.0, 0.2 * kRadPerDeg, 0.0};
      break;
    case 2:
      n = {0.004, 1.0, 100.0, 1.0 * kRadPerDeg, 0.0};
      break;
    case 3:
      n = {0.008, 3.0, 120.0, 2.0 * kRadPerDeg, 0.0};
      break;
    default:
      throw std::invalid_argument("noise set " + std::to_string(set) + " does not exist: use 0 (none), 1, 2 or 3");
  }
  return n;
}

MeasuredSignals Sensors::measure(const TrueSignals& t) {
  MeasuredSignals m;
  m.rotor_speed_rad_s = t.rotor_speed_rad_s + p_.noise.rotor_speed_rad_s * noise_.next();
  m.generator_speed_rad_s = t.generator_speed_rad_s + p_.noise.generator_speed_rad_s * noise_.next();
  for (int i = 0; i < 3; ++i) m.pitch_rad[i] = t.pitch_rad[i] + p_.noise.pitch_rad * noise_.next();
  m.generator_torque_nm = t.generator_torque_nm + p_.noise.generator_torque_nm * noise_.next();
  m.wind_speed_m_s = t.hub_wind_m_s + p_.anemometer_offset_m_s + p_.noise.wind_m_s * noise_.next();
  m.electrical_power_w = p_.generator_efficiency * m.generator_speed_rad_s * m.generator_torque_nm;
  return m;
}

}  // namespace windpitch::plant
