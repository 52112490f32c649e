#include "windpitch/plant/drivetrain.hpp"

namespace windpitch::plant {

DriveTrainRates drivetrain_rates(const turbine::DriveTrainParameters& p, double efficiency, const DriveTrainState& x,
                                 double aerodynamic_torque_nm, double generator_torque_nm) {
  const double n = p.gear_ratio, k = p.torsion_stiffness_nm_per_rad, b = p.torsion_damping_nm_s_per_rad;
  const double wr = x.rotor_speed_rad_s, wg = x.generator_speed_rad_s, th = x.torsion_angle_rad;
  DriveTrainRates r;
  r.rotor_acceleration_rad_s2 =
      (aerodynamic_torque_nm - k * th - (b + p.rotor_friction_nm_s_per_rad) * wr + b / n * wg) / p.rotor_inertia_kg_m2;
  r.generator_acceleration_rad_s2 = (efficiency * k / n * th + efficiency * b / n * wr -
                                     (efficiency * b / (n * n) + p.generator_friction_nm_s_per_rad) * wg -
                                     generator_torque_nm) /
                                    p.generator_inertia_kg_m2;
  r.torsion_rate_rad_s = wr - wg / n;
  return r;
}

DriveTrainEquilibrium drivetrain_equilibrium(const turbine::DriveTrainParameters& p, double efficiency,
                                             double rotor_speed_rad_s, double generator_torque_nm) {
  const turbine::SteadyDriveTrain s = turbine::steady_drivetrain(p, efficiency, rotor_speed_rad_s, generator_torque_nm);
  DriveTrainEquilibrium e;
  e.state = {rotor_speed_rad_s, s.generator_speed_rad_s, s.torsion_angle_rad};
  e.aerodynamic_torque_nm = s.aerodynamic_torque_nm;
  return e;
}

double drivetrain_energy_j(const turbine::DriveTrainParameters& p, double efficiency, const DriveTrainState& x) {
  return 0.5 * p.rotor_inertia_kg_m2 * x.rotor_speed_rad_s * x.rotor_speed_rad_s +
         0.5 * p.generator_inertia_kg_m2 / efficiency * x.generator_speed_rad_s * x.generator_speed_rad_s +
         0.5 * p.torsion_stiffness_nm_per_rad * x.torsion_angle_rad * x.torsion_angle_rad;
}

double drivetrain_power_balance_w(const turbine::DriveTrainParameters& p, double efficiency, const DriveTrainState& x,
                                  double aerodynamic_torque_nm, double generator_torque_nm) {
  const double wr = x.rotor_speed_rad_s, wg = x.generator_speed_rad_s;
  const double slip = wr - wg / p.gear_ratio;
  return aerodynamic_torque_nm * wr - generator_torque_nm * wg / efficiency -
         p.torsion_damping_nm_s_per_rad * slip * slip - p.rotor_friction_nm_s_per_rad * wr * wr -
         p.generator_friction_nm_s_per_rad / efficiency * wg * wg;
}

}  // namespace windpitch::plant
