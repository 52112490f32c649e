#pragma once
// The physical ranges of a turbine's signals, from its file. A value outside
// its range (or not finite) is not a reading to judge but a broken or hostile
// sender: the sample is rejected before a law, a plant state or a statistic
// sees it. The ranges are wide on purpose: any turbine state the plant can
// reach, faults and noise included, is inside them.

#include <cmath>

#include "windpitch/turbine/parameters.hpp"

namespace windpitch::turbine {

struct ValueRange {
  double low = 0, high = 0;
  bool contains(double x) const { return std::isfinite(x) && x >= low && x <= high; }
};

struct PhysicalRanges {
  ValueRange time_s;                 // simulation time [s]
  ValueRange rotor_speed_rad_s;      // a rotor turning back a little, up to 3x nominal
  ValueRange generator_speed_rad_s;  // the same through the gear
  ValueRange rotor_acceleration_rad_s2;
  ValueRange pitch_rad;              // the blade's range and 10 deg either side (sensor noise, faults)
  ValueRange pitch_rate_rad_s;
  ValueRange pitch_reference_rad;    // a command: any angle a blade could be asked for
  ValueRange generator_torque_nm;    // -1 to 3x nominal
  ValueRange electrical_power_w;     // -1 to 3x rated
  ValueRange wind_speed_m_s;         // calm to far past any survival wind
};

PhysicalRanges physical_ranges(const TurbineConstants& turbine);

}  // namespace windpitch::turbine
