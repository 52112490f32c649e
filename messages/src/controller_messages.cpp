#include "windpitch/messages/controller_messages.hpp"

#include <limits>

namespace windpitch::messages {

void fill_state(const msg::Measurement& m, const control::ControllerOutput& output, std::int64_t compute_time_ns,
                msg::ControllerState& out) {
  const control::ControllerSignals& s = output.signals;
  out.turbine_id = m.turbine_id;
  out.measurement_sequence = m.sample_sequence;
  out.sim_time_s = m.sim_time_s;
  out.has_constraints = s.has_constraints;
  out.e1_rad_s = s.e1_rad_s;
  out.e1_upper_rad_s = s.e1_upper_rad_s;
  out.e1_lower_rad_s = s.e1_lower_rad_s;
  out.e2_rad_s2 = s.e2_rad_s2;
  out.e2_upper_rad_s2 = s.e2_upper_rad_s2;
  out.e2_lower_rad_s2 = s.e2_lower_rad_s2;
  out.alpha1_rad_s2 = s.alpha1_rad_s2;
  out.alpha2_rad_s3 = s.alpha2_rad_s3;
  out.nussbaum_argument = s.nussbaum_argument;
  out.nussbaum_gain = s.nussbaum_gain;
  out.theta_f_estimate = s.theta_f_estimate;
  out.actuator_offset_estimate_rad = s.actuator_offset_estimate_rad;
  out.rotor_acceleration_estimate_rad_s2 = s.rotor_acceleration_estimate_rad_s2;
  out.integrator_state = s.integrator_state;
  out.pitch_reference_rad = output.pitch_reference_rad;
  out.output_saturated = s.output_saturated;
  out.compute_time_ns = compute_time_ns;
  out.deadline_overruns = 0;
}

msg::LawStatus to_msg(control::LawStatus status) {
  switch (status) {
    case control::LawStatus::ok: return msg::LawStatus::LAW_STATUS_OK;
    case control::LawStatus::held_invalid_input: return msg::LawStatus::LAW_STATUS_HELD_INVALID_INPUT;
    case control::LawStatus::held_law_failed: return msg::LawStatus::LAW_STATUS_HELD_LAW_FAILED;
    case control::LawStatus::restarted: return msg::LawStatus::LAW_STATUS_RESTARTED;
    case control::LawStatus::silent: return msg::LawStatus::LAW_STATUS_SILENT;
  }
  return msg::LawStatus::LAW_STATUS_OK;
}

// The law's output as its ControllerState says; NaN without one.
control::ControllerOutput controller_output_of(const msg::ControllerState* s) {
  control::ControllerOutput o;
  if (s == nullptr) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    o.pitch_reference_rad = {nan, nan, nan};
    control::ControllerSignals& c = o.signals;
    for (double* v : {&c.e1_rad_s, &c.e1_upper_rad_s, &c.e1_lower_rad_s, &c.e2_rad_s2, &c.e2_upper_rad_s2,
                      &c.e2_lower_rad_s2, &c.alpha1_rad_s2, &c.alpha2_rad_s3, &c.nussbaum_argument, &c.nussbaum_gain,
                      &c.theta_f_estimate, &c.rotor_acceleration_estimate_rad_s2, &c.actuator_offset_estimate_rad}) {
      *v = nan;
    }
    return o;
  }
  for (int i = 0; i < 3; ++i) o.pitch_reference_rad[i] = s->pitch_reference_rad[i];
  control::ControllerSignals& c = o.signals;
  c.has_constraints = s->has_constraints;
  c.e1_rad_s = s->e1_rad_s, c.e1_upper_rad_s = s->e1_upper_rad_s, c.e1_lower_rad_s = s->e1_lower_rad_s;
  c.e2_rad_s2 = s->e2_rad_s2, c.e2_upper_rad_s2 = s->e2_upper_rad_s2, c.e2_lower_rad_s2 = s->e2_lower_rad_s2;
  c.alpha1_rad_s2 = s->alpha1_rad_s2, c.alpha2_rad_s3 = s->alpha2_rad_s3;
  c.nussbaum_argument = s->nussbaum_argument, c.nussbaum_gain = s->nussbaum_gain;
  c.theta_f_estimate = s->theta_f_estimate;
  c.rotor_acceleration_estimate_rad_s2 = s->rotor_acceleration_estimate_rad_s2;
  c.actuator_offset_estimate_rad = s->actuator_offset_estimate_rad;
  c.output_saturated = s->output_saturated;
  return o;
}

}  // namespace windpitch::messages
