#pragma once
// The 4.8 MW benchmark turbine (Odgaard, Stoustrup and Kinnaert), in SI units.
// Defaults are the benchmark's published values (shared/reference/benchmark.md).

namespace windpitch::plant {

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

}  // namespace windpitch::plant
