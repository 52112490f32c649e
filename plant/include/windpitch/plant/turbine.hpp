#pragma once
// The benchmark turbine: drive train, generator/converter, three pitch
// actuators, per-blade aerodynamics and wind, faults. step() advances one
// sample period with the pitch reference held (zero-order hold), in
// `substeps` RK4 steps, finer where a blade meets a limit (docs/plant.md says
// why). No allocation, no I/O in step().

#include <array>
#include <memory>

#include "windpitch/turbine/aero_table.hpp"
#include "windpitch/plant/drivetrain.hpp"
#include "windpitch/plant/faults.hpp"
#include "windpitch/turbine/parameters.hpp"
#include "windpitch/plant/pitch_actuator.hpp"
#include "windpitch/plant/wind.hpp"
#include "windpitch/units.hpp"

namespace windpitch::plant {

enum class GeneratorTorqueMode : std::uint8_t {
  constant_nominal,  // T_g,ref = T_g,N: the paper's full-load operation
  constant_power,    // T_g,ref = P_r / (eta_g omega_g): the benchmark's own controller
};

// The benchmark's region switch (benchmark.md): partial load, T_g,ref =
// K_opt omega_g^2, when omega_g falls below omega_g,N - hysteresis; back to
// full load when P_g >= P_r or omega_g >= omega_g,N. Without it a stalled
// rotor would be braked to standstill and beyond by rated torque.
struct RegionSwitch {
  bool enabled = true;
  double hysteresis_rad_s = 15.0;  // Omega_delta
  double k_opt_nm_s2 = 1.2171;     // 0.5 rho pi R^5 C_p,max eta_dt / N_g^3 / lambda_opt^3 [N m s^2/rad^2]
};

struct TurbineConfig {
  turbine::DriveTrainParameters drivetrain;
  turbine::RotorParameters rotor;
  turbine::GeneratorParameters generator;
  PitchActuatorParameters actuator;
  RotorWindParameters wind_geometry;
  GeneratorTorqueMode torque_mode = GeneratorTorqueMode::constant_nominal;
  RegionSwitch region_switch;
  double sample_time_s = 0.01;
  int substeps = 2;             // RK4 steps per sample
  int substeps_at_limits = 5;   // finer steps for a sub-step in which a blade reaches or leaves a limit
};

// The generator's torque reference [N m] at generator speed [rad/s] and
// electrical power [W], as the turbine's converter sets it (torque mode and
// region switch); `partial_load` is the switch's state, updated. The DISCON
// library demands the same torque of a host that asks it (VSContrl = 5).
double generator_torque_reference_nm(const TurbineConfig& config, double generator_speed_rad_s,
                                     double electrical_power_w, bool& partial_load);

// The paper's x(0) = [omega_r, omega_g, beta, T_g] (Section 8.1).
struct InitialCondition {
  double rotor_speed_rad_s = 1.7355;
  double generator_speed_rad_s = 164.87;
  double pitch_rad = deg_to_rad(3.0);
  double generator_torque_nm = 32107.0;
};

struct TurbineTruth {
  double time_s = 0;
  DriveTrainState drivetrain;
  double rotor_acceleration_rad_s2 = 0;
  double azimuth_rad = 0;
  std::array<ActuatorState, 3> blades{};
  std::array<double, 3> pitch_reference_rad{};  // the reference of the last step
  double generator_torque_nm = 0;
  double aerodynamic_torque_nm = 0;
  double electrical_power_w = 0;
  bool partial_load = false;     // the generator follows K_opt omega_g^2
  double hub_wind_m_s = 0;
  std::array<double, 3> blade_wind_m_s{};
  FaultState faults;
};

class Turbine {
 public:
  Turbine(TurbineConfig config, std::shared_ptr<const turbine::AeroTable> aero, std::shared_ptr<const WindSeries> wind,
          FaultSchedule faults, const InitialCondition& initial);

  void step(const std::array<double, 3>& pitch_reference_rad);

  const TurbineTruth& truth() const { return truth_; }
  const TurbineConfig& config() const { return config_; }
  FaultSchedule& faults() { return faults_; }

 private:
  static constexpr std::size_t kStates = 11;  // w_r, w_g, th, T_g, psi, (beta, beta') x 3
  using Vector = State<kStates>;
  Vector derivative(double time_s, const Vector& x, const std::array<double, 3>& reference,
                    const std::array<ActuatorDynamics, 3>& dynamics, double torque_reference_nm) const;
  double aerodynamic_torque(const Vector& x, double hub_wind_m_s, std::array<double, 3>* blade_wind) const;
  void update_truth(const std::array<double, 3>& reference);
  int limits_binding(const Vector& x) const;
  bool limits_change(const Vector& from, const Vector& to) const;
  void hold_limits(Vector& x) const;
  double torque_reference_nm();

  TurbineConfig config_;
  std::shared_ptr<const turbine::AeroTable> aero_;
  std::shared_ptr<const WindSeries> wind_;
  RotorWind rotor_wind_;
  FaultSchedule faults_;
  FaultState active_;
  Vector x_{};
  TurbineTruth truth_;
};

}  // namespace windpitch::plant
