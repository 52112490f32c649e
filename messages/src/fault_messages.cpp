#include "windpitch/messages/fault_messages.hpp"

#include <limits>

namespace windpitch::messages {

plant::FaultKind to_fault_kind(msg::FaultKind kind) {
  switch (kind) {
    case msg::FaultKind::FAULT_PITCH_BIAS: return plant::FaultKind::pitch_bias;
    case msg::FaultKind::FAULT_PITCH_EFFECTIVENESS: return plant::FaultKind::pitch_effectiveness;
    case msg::FaultKind::FAULT_PITCH_DYNAMICS: return plant::FaultKind::pitch_dynamics;
    case msg::FaultKind::FAULT_BLADE_AERO_PROFILE: return plant::FaultKind::blade_aero_profile;
    case msg::FaultKind::FAULT_DRIVETRAIN_EFFICIENCY: return plant::FaultKind::drivetrain_efficiency;
  }
  return plant::FaultKind::pitch_bias;
}

plant::Fault to_fault(const msg::FaultCommand& c) {
  plant::Fault f;
  f.kind = to_fault_kind(c.kind);
  f.start_s = 0;
  f.end_s = c.duration_s > 0 ? c.duration_s : std::numeric_limits<double>::infinity();
  f.blade_mask = c.blade_mask;
  switch (f.kind) {
    case plant::FaultKind::pitch_bias: f.value = c.pitch_bias_rad; break;
    case plant::FaultKind::pitch_effectiveness: f.value = c.pitch_effectiveness; break;
    case plant::FaultKind::pitch_dynamics:
      f.value = c.alpha_f1;
      f.value2 = c.alpha_f2;
      break;
    case plant::FaultKind::blade_aero_profile: f.value = c.aero_torque_scale; break;
    case plant::FaultKind::drivetrain_efficiency: f.value = c.drivetrain_efficiency; break;
  }
  return f;
}

msg::FaultKind to_msg(plant::FaultKind kind) {
  switch (kind) {
    case plant::FaultKind::pitch_bias: return msg::FaultKind::FAULT_PITCH_BIAS;
    case plant::FaultKind::pitch_effectiveness: return msg::FaultKind::FAULT_PITCH_EFFECTIVENESS;
    case plant::FaultKind::pitch_dynamics: return msg::FaultKind::FAULT_PITCH_DYNAMICS;
    case plant::FaultKind::blade_aero_profile: return msg::FaultKind::FAULT_BLADE_AERO_PROFILE;
    case plant::FaultKind::drivetrain_efficiency: return msg::FaultKind::FAULT_DRIVETRAIN_EFFICIENCY;
  }
  return msg::FaultKind::FAULT_PITCH_BIAS;
}

msg::FaultCommand fault_command(std::uint32_t turbine_id, msg::FaultKind kind, bool clear) {
  msg::FaultCommand c{};
  c.turbine_id = turbine_id;
  c.kind = kind;
  c.clear = clear;
  c.pitch_effectiveness = 1;
  c.aero_torque_scale = 1;
  c.drivetrain_efficiency = 1;
  return c;
}

}  // namespace windpitch::messages
