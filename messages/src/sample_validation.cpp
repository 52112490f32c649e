#include "windpitch/messages/sample_validation.hpp"

#include <cmath>
#include <limits>

namespace windpitch::messages {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr turbine::ValueRange kFinite{-kInf, kInf};  // contains() is false for nan and +-inf
constexpr turbine::ValueRange kFraction{0.0, 1.0};

template <class Enum>
bool enum_within(Enum value, Enum last) {
  const auto v = static_cast<long long>(value);
  return v >= 0 && v <= static_cast<long long>(last);
}

}  // namespace

SampleCheck check_sample(const msg::Measurement& m, const turbine::PhysicalRanges& r) {
  SampleCheck c;
  check_measured_signals(c, "sim_time_s", m.sim_time_s, m, r)
      .within("wind_speed_m_s", m.wind_speed_m_s, r.wind_speed_m_s)
      .each_within("pitch_reference_applied_rad", m.pitch_reference_applied_rad.data(), 3, r.pitch_reference_rad);
  return c;
}

SampleCheck check_sample(const msg::PitchCommand& p, const turbine::PhysicalRanges& r) {
  SampleCheck c;
  c.within("sim_time_s", p.sim_time_s, r.time_s)
      .each_within("pitch_reference_rad", p.pitch_reference_rad.data(), 3, r.pitch_reference_rad)
      .require(enum_within(p.law, msg::ControlLaw::LAW_SCRIPTED), "law is not a ControlLaw")
      .require(enum_within(p.vendor, msg::DdsVendor::VENDOR_CYCLONEDDS), "vendor is not a DdsVendor");
  return c;
}

SampleCheck check_sample(const msg::PlantTruth& t, const turbine::PhysicalRanges& r) {
  SampleCheck c;
  c.within("sim_time_s", t.sim_time_s, r.time_s)
      .require(enum_within(t.mode, msg::PlantMode::PLANT_SAFE_FEATHERING), "mode is not a PlantMode")
      .within("rotor_speed_rad_s", t.rotor_speed_rad_s, r.rotor_speed_rad_s)
      .within("rotor_acceleration_rad_s2", t.rotor_acceleration_rad_s2, r.rotor_acceleration_rad_s2)
      .within("generator_speed_rad_s", t.generator_speed_rad_s, r.generator_speed_rad_s)
      .within("torsion_angle_rad", t.torsion_angle_rad, kFinite)
      .each_within("pitch_rad", t.pitch_rad.data(), 3, r.pitch_rad)
      .each_within("pitch_rate_rad_s", t.pitch_rate_rad_s.data(), 3, r.pitch_rate_rad_s)
      .each_within("pitch_reference_applied_rad", t.pitch_reference_applied_rad.data(), 3, r.pitch_reference_rad)
      .within("generator_torque_nm", t.generator_torque_nm, r.generator_torque_nm)
      .within("aerodynamic_torque_nm", t.aerodynamic_torque_nm, kFinite)
      .within("electrical_power_w", t.electrical_power_w, r.electrical_power_w)
      .within("hub_wind_m_s", t.hub_wind_m_s, r.wind_speed_m_s)
      .each_within("blade_wind_m_s", t.blade_wind_m_s.data(), 3, r.wind_speed_m_s)
      .each_within("pitch_bias_rad", t.pitch_bias_rad.data(), 3, r.pitch_reference_rad)
      .each_within("pitch_effectiveness", t.pitch_effectiveness.data(), 3, kFraction)
      .each_within("pitch_alpha_f1", t.pitch_alpha_f1.data(), 3, kFraction)
      .each_within("pitch_alpha_f2", t.pitch_alpha_f2.data(), 3, kFraction)
      .within("aero_torque_scale", t.aero_torque_scale, kFraction)
      .within("drivetrain_efficiency", t.drivetrain_efficiency, kFraction)
      .within("last_command_latency_s", t.last_command_latency_s, {0.0, kInf})
      .within("round_trip_p50_s", t.round_trip_p50_s, {0.0, kInf})
      .within("round_trip_p90_s", t.round_trip_p90_s, {0.0, kInf})
      .within("round_trip_p99_s", t.round_trip_p99_s, {0.0, kInf})
      .within("round_trip_p999_s", t.round_trip_p999_s, {0.0, kInf})
      .within("round_trip_max_s", t.round_trip_max_s, {0.0, kInf});
  return c;
}

SampleCheck check_sample(const msg::ControllerState& s, const turbine::PhysicalRanges& r) {
  SampleCheck c;
  c.within("sim_time_s", s.sim_time_s, r.time_s)
      .require(enum_within(s.law, msg::ControlLaw::LAW_SCRIPTED), "law is not a ControlLaw")
      .require(enum_within(s.law_status, msg::LawStatus::LAW_STATUS_SILENT), "law_status is not a LawStatus")
      .within("e1_upper_rad_s", s.e1_upper_rad_s, kFinite)
      .within("e1_lower_rad_s", s.e1_lower_rad_s, kFinite)
      .within("e2_upper_rad_s2", s.e2_upper_rad_s2, kFinite)
      .within("e2_lower_rad_s2", s.e2_lower_rad_s2, kFinite)
      .within("alpha1_rad_s2", s.alpha1_rad_s2, kFinite)
      .each_within("pitch_reference_rad", s.pitch_reference_rad.data(), 3, r.pitch_reference_rad)
      .require(!s.has_constraints || (s.e1_lower_rad_s < s.e1_upper_rad_s && s.e2_lower_rad_s2 < s.e2_upper_rad_s2),
               "a constraint's lower bound is not below its upper bound");
  return c;
}

SampleCheck check_sample(const msg::FaultCommand& f) {
  SampleCheck c;
  c.require(enum_within(f.kind, msg::FaultKind::FAULT_DRIVETRAIN_EFFICIENCY), "kind is not a FaultKind")
      .require(f.blade_mask <= 7, "blade_mask must be 0 to 7 (bits for blades 0, 1, 2)")
      .within("duration_s", f.duration_s, {0.0, 1e9})
      .within("pitch_bias_rad", f.pitch_bias_rad, kFinite)
      .within("pitch_effectiveness", f.pitch_effectiveness, kFinite)
      .within("alpha_f1", f.alpha_f1, kFinite)
      .within("alpha_f2", f.alpha_f2, kFinite)
      .within("aero_torque_scale", f.aero_torque_scale, kFinite)
      .within("drivetrain_efficiency", f.drivetrain_efficiency, kFinite);
  return c;
}

SampleCheck check_sample(const msg::AlarmAck& a) {
  SampleCheck c;
  c.require(enum_within(a.kind, msg::AlarmKind::ALARM_CONTROLLER_STATE_MISSING), "kind is not an alarm of a turbine");
  return c;
}

}  // namespace windpitch::messages
