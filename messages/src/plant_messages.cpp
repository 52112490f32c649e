#include "windpitch/messages/plant_messages.hpp"


namespace windpitch::messages {

// PlantTruth.active_faults carries the library's fault bits as they are.
#define WINDPITCH_SAME_FAULT(lib, idl) \
  static_assert(static_cast<int>(plant::FaultKind::lib) == static_cast<int>(msg::FaultKind::idl), #lib)
WINDPITCH_SAME_FAULT(pitch_bias, FAULT_PITCH_BIAS);
WINDPITCH_SAME_FAULT(pitch_effectiveness, FAULT_PITCH_EFFECTIVENESS);
WINDPITCH_SAME_FAULT(pitch_dynamics, FAULT_PITCH_DYNAMICS);
WINDPITCH_SAME_FAULT(blade_aero_profile, FAULT_BLADE_AERO_PROFILE);
WINDPITCH_SAME_FAULT(drivetrain_efficiency, FAULT_DRIVETRAIN_EFFICIENCY);
#undef WINDPITCH_SAME_FAULT

void fill_measurement(const plant::PlantRuntime& p, const plant::MeasuredSignals& m, std::uint32_t turbine_id,
                      msg::Measurement& out) {
  out.turbine_id = turbine_id;
  out.sample_sequence = p.sample();
  out.sim_time_s = p.time_s();
  out.rotor_speed_rad_s = m.rotor_speed_rad_s;
  out.generator_speed_rad_s = m.generator_speed_rad_s;
  out.pitch_rad = m.pitch_rad;
  out.generator_torque_nm = m.generator_torque_nm;
  out.electrical_power_w = m.electrical_power_w;
  out.wind_speed_m_s = m.wind_speed_m_s;
  out.pitch_reference_applied_rad = m.pitch_reference_applied_rad;
}

void fill_truth(const plant::PlantRuntime& p, std::uint32_t turbine_id, const CommandCounters& counters,
                msg::PlantTruth& out) {
  const plant::TurbineTruth& t = p.truth();
  out.turbine_id = turbine_id;
  out.sample_sequence = p.sample();
  out.sim_time_s = t.time_s;
  out.mode = p.mode() == plant::PlantMode::normal    ? msg::PlantMode::PLANT_NORMAL
             : p.mode() == plant::PlantMode::holding ? msg::PlantMode::PLANT_HOLDING
                                                     : msg::PlantMode::PLANT_SAFE_FEATHERING;
  out.rotor_speed_rad_s = t.drivetrain.rotor_speed_rad_s;
  out.rotor_acceleration_rad_s2 = t.rotor_acceleration_rad_s2;
  out.generator_speed_rad_s = t.drivetrain.generator_speed_rad_s;
  out.torsion_angle_rad = t.drivetrain.torsion_angle_rad;
  for (int i = 0; i < 3; ++i) {
    out.pitch_rad[i] = t.blades[i].pitch_rad;
    out.pitch_rate_rad_s[i] = t.blades[i].rate_rad_s;
    out.pitch_bias_rad[i] = t.faults.actuator[i].bias_rad;
    out.pitch_effectiveness[i] = t.faults.actuator[i].effectiveness;
    out.pitch_alpha_f1[i] = t.faults.actuator[i].alpha_f1;
    out.pitch_alpha_f2[i] = t.faults.actuator[i].alpha_f2;
  }
  out.pitch_reference_applied_rad = t.pitch_reference_rad;
  out.generator_torque_nm = t.generator_torque_nm;
  out.aerodynamic_torque_nm = t.aerodynamic_torque_nm;
  out.electrical_power_w = t.electrical_power_w;
  out.hub_wind_m_s = t.hub_wind_m_s;
  out.blade_wind_m_s = t.blade_wind_m_s;
  out.active_faults = t.faults.active_mask;  // the library's kinds are numbered as the IDL's
  out.aero_torque_scale = t.faults.aero_torque_scale;
  out.drivetrain_efficiency = t.faults.drivetrain_efficiency;
  out.commands_applied = p.guard().applied();
  out.commands_clamped = p.guard().clamped();
  out.commands_rejected = p.guard().rejected() + counters.invalid;
  out.controller_in_command = counters.controller_in_command;
  out.controller_changes = counters.controller_changes;
  out.commands_stood_in = counters.stood_in;
  out.commands_late = counters.late;
  out.last_command_latency_s = counters.last_latency_s;
  fill_round_trip(counters.round_trip, out);
  out.samples_unanswered = p.missed_samples();
}

plant::PlantMode plant_mode_of(msg::PlantMode m) {
  switch (m) {
    case msg::PlantMode::PLANT_HOLDING: return plant::PlantMode::holding;
    case msg::PlantMode::PLANT_SAFE_FEATHERING: return plant::PlantMode::safe_feathering;
    default: return plant::PlantMode::normal;
  }
}

plant::TurbineTruth turbine_truth_of(const msg::PlantTruth& m) {
  plant::TurbineTruth t;
  t.time_s = m.sim_time_s;
  t.drivetrain.rotor_speed_rad_s = m.rotor_speed_rad_s;
  t.drivetrain.generator_speed_rad_s = m.generator_speed_rad_s;
  t.drivetrain.torsion_angle_rad = m.torsion_angle_rad;
  t.rotor_acceleration_rad_s2 = m.rotor_acceleration_rad_s2;
  for (int i = 0; i < 3; ++i) {
    t.blades[i].pitch_rad = m.pitch_rad[i];
    t.blades[i].rate_rad_s = m.pitch_rate_rad_s[i];
    t.pitch_reference_rad[i] = m.pitch_reference_applied_rad[i];
    t.blade_wind_m_s[i] = m.blade_wind_m_s[i];
  }
  t.generator_torque_nm = m.generator_torque_nm;
  t.aerodynamic_torque_nm = m.aerodynamic_torque_nm;
  t.electrical_power_w = m.electrical_power_w;
  t.hub_wind_m_s = m.hub_wind_m_s;
  t.faults.active_mask = m.active_faults;
  return t;
}

}  // namespace windpitch::messages
