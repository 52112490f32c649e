#include "windpitch/turbine/physical_ranges.hpp"

#include "windpitch/units.hpp"

namespace windpitch::turbine {
namespace {

constexpr double kOverspeedFactor = 3.0;      // of the nominal speeds, torque and power
constexpr double kPitchMarginRad = deg_to_rad(10.0);

}  // namespace

PhysicalRanges physical_ranges(const TurbineConstants& t) {
  const double rotor = nominal_rotor_speed_rad_s(t.drivetrain, t.generator);
  const double generator = t.generator.nominal_speed_rad_s;
  const double torque = nominal_generator_torque_nm(t.generator);
  const double power = t.generator.rated_power_w;
  PhysicalRanges r;
  r.time_s = {0.0, 1e9};
  r.rotor_speed_rad_s = {-0.1 * rotor, kOverspeedFactor * rotor};
  r.generator_speed_rad_s = {-0.1 * generator, kOverspeedFactor * generator};
  r.rotor_acceleration_rad_s2 = {-rotor, rotor};  // the whole speed range in a second
  r.pitch_rad = {t.min_pitch_rad - kPitchMarginRad, t.max_pitch_rad + kPitchMarginRad};
  r.pitch_rate_rad_s = {-kPi, kPi};
  r.pitch_reference_rad = {-kPi, kPi};
  r.generator_torque_nm = {-torque, kOverspeedFactor * torque};
  r.electrical_power_w = {-power, kOverspeedFactor * power};
  r.wind_speed_m_s = {0.0, 100.0};
  return r;
}

}  // namespace windpitch::turbine
