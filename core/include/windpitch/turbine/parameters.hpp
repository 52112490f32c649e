#pragma once
// The 4.8 MW benchmark turbine (Odgaard, Stoustrup and Kinnaert), in SI units.
// Defaults are the benchmark's published values (its parameter script
// FDIBenchMarkData.m; docs/plant.md).
// The plant simulates them; a law and the monitor are told them
// (TurbineConstants).

#include <memory>

#include "windpitch/turbine/aero_table.hpp"

namespace windpitch::turbine {

struct DriveTrainParameters {
  double rotor_inertia_kg_m2 = 55e6;              // J_r
  double generator_inertia_kg_m2 = 390.0;         // J_g
  double torsion_stiffness_nm_per_rad = 2.7e9;    // K_dt
  double torsion_damping_nm_s_per_rad = 775.49;   // B_dt
  double rotor_friction_nm_s_per_rad = 7.11;      // B_r
  double generator_friction_nm_s_per_rad = 45.6;  // B_g
  double gear_ratio = 95.0;                       // N_g [-]
  double efficiency = 0.97;                       // eta_dt [-]
};

struct RotorParameters {
  double radius_m = 57.5;          // R
  double air_density_kg_m3 = 1.225;  // rho
  int blade_count = 3;
};

struct GeneratorParameters {
  double bandwidth_rad_s = 50.0;   // alpha_gc: T_g / T_g,ref = alpha_gc / (s + alpha_gc)
  double efficiency = 0.98;        // eta_g [-]
  double rated_power_w = 4.8e6;    // P_r
  double nominal_speed_rad_s = 162.0;  // omega_g,N
};

// Derived nominal values (benchmark.md).
inline double nominal_rotor_speed_rad_s(const DriveTrainParameters& d, const GeneratorParameters& g) {
  return g.nominal_speed_rad_s / d.gear_ratio;
}
inline double nominal_generator_torque_nm(const GeneratorParameters& g) {
  return g.rated_power_w / (g.efficiency * g.nominal_speed_rad_s);
}

// The drive train at rest at rotor speed w_r with T_g held, from
// benchmark.md's equations with every derivative zero: w_g = N w_r, the
// torsion angle and the aerodynamic torque that hold it there.
struct SteadyDriveTrain {
  double generator_speed_rad_s = 0;
  double torsion_angle_rad = 0;
  double aerodynamic_torque_nm = 0;
};
inline SteadyDriveTrain steady_drivetrain(const DriveTrainParameters& p, double efficiency, double rotor_speed_rad_s,
                                          double generator_torque_nm) {
  SteadyDriveTrain s;
  s.generator_speed_rad_s = p.gear_ratio * rotor_speed_rad_s;
  // Generator equation at rest: eta K th / N = B_g w_g + T_g.
  s.torsion_angle_rad = p.gear_ratio * (p.generator_friction_nm_s_per_rad * s.generator_speed_rad_s + generator_torque_nm) /
                        (efficiency * p.torsion_stiffness_nm_per_rad);
  // Rotor equation at rest: T_a = K th + B_r w_r.
  s.aerodynamic_torque_nm =
      p.torsion_stiffness_nm_per_rad * s.torsion_angle_rad + p.rotor_friction_nm_s_per_rad * rotor_speed_rad_s;
  return s;
}

// What a pitch law is told of the turbine it controls, from the turbine file
// (plant::turbine_constants gives them for a plant's set-up). The plant knows
// more (fault models, wind field, sensors), which a law must not.
struct TurbineConstants {
  DriveTrainParameters drivetrain;
  RotorParameters rotor;
  GeneratorParameters generator;
  // The healthy pitch actuator (eq. 4) and its range: from the turbine file,
  // no defaults here (0 until set).
  double actuator_natural_frequency_rad_s = 0;
  double actuator_damping_ratio = 0;
  double max_pitch_rate_rad_s = 0;  // <= 0: no limit
  double min_pitch_rad = 0, max_pitch_rad = 0;
  double sample_time_s = 0;                   // of the measurements and commands
  std::shared_ptr<const AeroTable> aero;      // C_q(lambda, beta); the gain-scheduled PI designs with it
};

}  // namespace windpitch::turbine
