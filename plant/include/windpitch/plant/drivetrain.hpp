#pragma once
// The benchmark's two-mass drive train (benchmark.md):
//   J_r dw_r/dt = T_a - K th - (B_dt + B_r) w_r + (B_dt / N) w_g
//   J_g dw_g/dt = (eta K / N) th + (eta B_dt / N) w_r - (eta B_dt / N^2 + B_g) w_g - T_g
//   dth/dt      = w_r - w_g / N

#include "windpitch/turbine/parameters.hpp"
#include "windpitch/plant/rk4.hpp"

namespace windpitch::plant {

struct DriveTrainState {
  double rotor_speed_rad_s = 0;      // omega_r
  double generator_speed_rad_s = 0;  // omega_g
  double torsion_angle_rad = 0;      // theta_delta
};

struct DriveTrainRates {
  double rotor_acceleration_rad_s2 = 0;
  double generator_acceleration_rad_s2 = 0;
  double torsion_rate_rad_s = 0;
};

// The derivatives at a state, for aerodynamic torque T_a and generator torque
// T_g [N m], with drive-train efficiency `efficiency` (the efficiency fault
// changes it).
DriveTrainRates drivetrain_rates(const turbine::DriveTrainParameters& p, double efficiency, const DriveTrainState& x,
                                 double aerodynamic_torque_nm, double generator_torque_nm);

// The steady state at rotor speed w_r with T_g held: w_g = N w_r, and the
// torsion angle and aerodynamic torque that make every derivative zero.
struct DriveTrainEquilibrium {
  DriveTrainState state;
  double aerodynamic_torque_nm = 0;
};
DriveTrainEquilibrium drivetrain_equilibrium(const turbine::DriveTrainParameters& p, double efficiency,
                                             double rotor_speed_rad_s, double generator_torque_nm);

// Stored energy [J]: 1/2 J_r w_r^2 + 1/2 (J_g / eta) w_g^2 + 1/2 K th^2. Along a
// trajectory its rate equals drivetrain_power_balance_w (the energy balance).
double drivetrain_energy_j(const turbine::DriveTrainParameters& p, double efficiency, const DriveTrainState& x);
// T_a w_r - T_g w_g / eta - B_dt (w_r - w_g/N)^2 - B_r w_r^2 - (B_g / eta) w_g^2 [W].
double drivetrain_power_balance_w(const turbine::DriveTrainParameters& p, double efficiency, const DriveTrainState& x,
                                  double aerodynamic_torque_nm, double generator_torque_nm);

}  // namespace windpitch::plant
