#include "windpitch/monitor/alarm.hpp"

#include <cstdio>

namespace windpitch::monitor {

const char* to_string(AlarmKind k) {
  switch (k) {
    case AlarmKind::e1_constraint: return "e1_constraint";
    case AlarmKind::e2_constraint: return "e2_constraint";
    case AlarmKind::rotor_speed_limit: return "rotor_speed_limit";
    case AlarmKind::rotor_acceleration_limit: return "rotor_acceleration_limit";
    case AlarmKind::power_band: return "power_band";
    case AlarmKind::measurement_stale: return "measurement_stale";
    case AlarmKind::command_stale: return "command_stale";
    case AlarmKind::plant_lost: return "plant_lost";
    case AlarmKind::controller_lost: return "controller_lost";
    case AlarmKind::controller_changed: return "controller_changed";
    case AlarmKind::value_invalid: return "value_invalid";
    case AlarmKind::pitch_at_limit: return "pitch_at_limit";
    case AlarmKind::plant_safe_mode: return "plant_safe_mode";
    case AlarmKind::controller_state_missing: return "controller_state_missing";
  }
  return "?";
}

namespace {

const char* message_format(AlarmKind k) {
  switch (k) {
    case AlarmKind::e1_constraint: return "e1 %.4g rad/s outside its constraint %.4g rad/s (eq. 40)";
    case AlarmKind::e2_constraint: return "e2 %.4g rad/s^2 outside its constraint %.4g rad/s^2 (eq. 40)";
    case AlarmKind::rotor_speed_limit: return "rotor speed %.4f rad/s above its limit %.4f rad/s";
    case AlarmKind::rotor_acceleration_limit: return "rotor acceleration %.4g rad/s^2 beyond its limit %.4g rad/s^2";
    case AlarmKind::power_band: return "generated power %.4f MW outside its band, limit %.4f MW";
    case AlarmKind::measurement_stale: return "no Measurement within its deadline";
    case AlarmKind::command_stale: return "no PitchCommand within its deadline";
    case AlarmKind::plant_lost: return "the plant is gone (liveliness lost)";
    case AlarmKind::controller_lost: return "the controller is gone (liveliness lost)";
    case AlarmKind::controller_changed: return "another controller is in command";
    case AlarmKind::value_invalid: return "a value of the plant is not finite or out of its physical range";
    case AlarmKind::pitch_at_limit: return "pitch command at the actuator's limit";
    case AlarmKind::plant_safe_mode: return "the plant is feathering: commands lost";
    case AlarmKind::controller_state_missing: return "samples judged without the controller's state: e1, e2 unchecked";
  }
  return "an alarm of unknown kind";
}

}  // namespace

void format_alarm_message(AlarmKind k, double value, double limit, char* out, std::size_t size) {
  const double to_shown = k == AlarmKind::power_band ? 1e-6 : 1.0;  // power for people in MW, as the console's charts
  std::snprintf(out, size, message_format(k), value * to_shown, limit * to_shown);
}

const char* to_string(Severity s) {
  switch (s) {
    case Severity::info: return "info";
    case Severity::warning: return "warning";
    case Severity::major: return "major";
    case Severity::critical: return "critical";
  }
  return "?";
}

const char* to_string(AlarmState s) {
  switch (s) {
    case AlarmState::normal: return "cleared";
    case AlarmState::active_unacked: return "active_unacked";
    case AlarmState::active_acked: return "active_acked";
    case AlarmState::returned_unacked: return "returned_unacked";
  }
  return "?";
}

AlarmTransition AlarmTracker::move_to(AlarmState to, double time_s) {
  AlarmTransition t{state_, to, occurrence_, value_, limit_, time_s};
  state_ = to;
  changed_s_ = time_s;
  return t;
}

AlarmTransition AlarmTracker::observe(const Observation& o, double time_s, std::uint64_t& next_occurrence) {
  const bool breached = !(o.margin > 0);  // a NaN margin is a breach
  if (breached) {
    if (breach_since_s_ < 0) breach_since_s_ = time_s;
    value_ = o.value;
    limit_ = o.limit;
    const bool held = time_s - breach_since_s_ >= rule_.on_delay_s - 1e-9;
    if (held && state_ == AlarmState::normal) {
      occurrence_ = next_occurrence++;
      raised_s_ = time_s;
      return move_to(AlarmState::active_unacked, time_s);
    }
    if (held && state_ == AlarmState::returned_unacked) return move_to(AlarmState::active_unacked, time_s);
    return {state_, state_, occurrence_, value_, limit_, time_s};
  }
  breach_since_s_ = -1;
  if (o.margin > rule_.deadband) {
    if (state_ == AlarmState::active_unacked) return move_to(AlarmState::returned_unacked, time_s);
    if (state_ == AlarmState::active_acked) return move_to(AlarmState::normal, time_s);
  }
  return {state_, state_, occurrence_, value_, limit_, time_s};
}

AlarmTransition AlarmTracker::acknowledge(std::uint64_t occurrence, double time_s) {
  if (occurrence == occurrence_) {
    if (state_ == AlarmState::active_unacked) return move_to(AlarmState::active_acked, time_s);
    if (state_ == AlarmState::returned_unacked) return move_to(AlarmState::normal, time_s);
  }
  return {state_, state_, occurrence_, value_, limit_, time_s};
}

void AlarmTracker::restore(AlarmState state, std::uint64_t occurrence, double raised_s, double changed_s,
                           double value, double limit) {
  if (state == AlarmState::normal) return;
  state_ = state;
  occurrence_ = occurrence;
  raised_s_ = raised_s;
  changed_s_ = changed_s;
  value_ = value;
  limit_ = limit;
  breach_since_s_ = -1;  // a breach still there is seen again by the next sample
}

}  // namespace windpitch::monitor
