#pragma once
// What MNACC knows of the plant: the constants of eqs. 3, 4 and 10.

#include "windpitch/units.hpp"

namespace windpitch::control {

// The plant constants of eq. 3 and eq. 10, from the turbine's parameters.
struct MnaccPlantConstants {
  double c1 = 0, c2 = 0, c3 = 0, c4 = 0, a3 = 0;
  double drivetrain_inertia_kg_m2 = 0;       // J_r + N_g^2 J_g: the drive train as one mass, rotor side
  double torque_pitch_bound_nm_per_rad = 0;  // L: |T_a,beta| <= L
  double actuator_natural_frequency_rad_s = 11.11;
  double actuator_damping_ratio = 0.6;
  double gear_ratio = 95;
  double drivetrain_efficiency = 0.97;
  double max_generator_torque_nm = 0;
  double max_pitch_rate_rad_s = deg_to_rad(8);  // <= 0: none
  double min_pitch_rad = deg_to_rad(-2), max_pitch_rad = deg_to_rad(90);  // the blade's range
};

// c1..c4 and a3 from the drive train's parameters (the paper's definitions
// below eq. 3).
MnaccPlantConstants mnacc_plant_constants(double rotor_inertia_kg_m2, double generator_inertia_kg_m2,
                                          double torsion_damping_nm_s_per_rad, double rotor_friction_nm_s_per_rad,
                                          double generator_friction_nm_s_per_rad, double gear_ratio,
                                          double drivetrain_efficiency);

}  // namespace windpitch::control
