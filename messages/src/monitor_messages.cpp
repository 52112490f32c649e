#include "windpitch/messages/monitor_messages.hpp"

#include "windpitch/messages/plant_messages.hpp"

namespace windpitch::messages {
namespace {

monitor::ControllerName name_of(const msg::FixedString<15>& name) {
  monitor::ControllerName out{};
  name.view().copy(out.data(), out.size() - 1);
  return out;
}

// monitor::AlarmKind follows the IDL's AlarmKind; after it, only the
// service's own ALARM_JOURNAL_FAILED.
static_assert(static_cast<int>(msg::AlarmKind::ALARM_CONTROLLER_STATE_MISSING) == monitor::kAlarmKindCount - 1,
              "monitor::AlarmKind follows the IDL's AlarmKind");
static_assert(static_cast<int>(msg::AlarmKind::ALARM_JOURNAL_FAILED) == monitor::kAlarmKindCount,
              "ALARM_JOURNAL_FAILED is the monitor service's own, after the turbines' alarms");

msg::AlarmState to_msg(monitor::AlarmState s) {
  switch (s) {
    case monitor::AlarmState::active_unacked: return msg::AlarmState::ALARM_ACTIVE_UNACKED;
    case monitor::AlarmState::active_acked: return msg::AlarmState::ALARM_ACTIVE_ACKED;
    case monitor::AlarmState::returned_unacked: return msg::AlarmState::ALARM_RETURNED_UNACKED;
    case monitor::AlarmState::normal: return msg::AlarmState::ALARM_CLEARED;
  }
  return msg::AlarmState::ALARM_CLEARED;
}

monitor::AlarmState from_msg(msg::AlarmState s) {
  switch (s) {
    case msg::AlarmState::ALARM_ACTIVE_UNACKED: return monitor::AlarmState::active_unacked;
    case msg::AlarmState::ALARM_ACTIVE_ACKED: return monitor::AlarmState::active_acked;
    case msg::AlarmState::ALARM_RETURNED_UNACKED: return monitor::AlarmState::returned_unacked;
    case msg::AlarmState::ALARM_CLEARED: return monitor::AlarmState::normal;
  }
  return monitor::AlarmState::normal;
}

}  // namespace

bool restore_alarm(const msg::Alarm& a, monitor::TurbineMonitor& m) {
  const int kind = static_cast<int>(a.kind);
  if (kind < 0 || kind >= monitor::kAlarmKindCount) return false;
  m.restore(static_cast<monitor::AlarmKind>(kind), from_msg(a.state), a.alarm_id, a.raised_sim_time_s,
            a.changed_sim_time_s, a.value, a.limit, a.message.c_str());
  return true;
}

monitor::StateOfSample state_of(const msg::ControllerState& s) {
  monitor::StateOfSample o;
  o.sequence = s.measurement_sequence;
  o.controller = name_of(s.controller_name);
  o.strength = s.ownership_strength;
  o.has_constraints = s.has_constraints;
  o.e1_upper_rad_s = s.e1_upper_rad_s;
  o.e1_lower_rad_s = s.e1_lower_rad_s;
  o.e2_upper_rad_s2 = s.e2_upper_rad_s2;
  o.e2_lower_rad_s2 = s.e2_lower_rad_s2;
  o.alpha1_rad_s2 = s.alpha1_rad_s2;
  o.pitch_reference_rad = s.pitch_reference_rad;
  return o;
}

monitor::TruthOfSample truth_of(const msg::PlantTruth& p) {
  monitor::TruthOfSample o;
  o.sequence = p.sample_sequence;
  o.plant.time_s = p.sim_time_s;
  o.plant.rotor_speed_rad_s = p.rotor_speed_rad_s;
  o.plant.rotor_acceleration_rad_s2 = p.rotor_acceleration_rad_s2;
  o.plant.generator_speed_rad_s = p.generator_speed_rad_s;
  o.plant.electrical_power_w = p.electrical_power_w;
  o.plant.pitch_rad = p.pitch_rad;
  o.plant.safe_mode = p.mode == msg::PlantMode::PLANT_SAFE_FEATHERING;
  o.plant.commands_late = p.commands_late;
  o.command_answered = p.commands_applied + p.commands_clamped > 0;
  o.applied_last = name_of(p.controller_in_command);
  o.loop.commands_late = p.commands_late;
  o.loop.samples_unanswered = p.samples_unanswered;
  o.loop.round_trip = {p.round_trip_p50_s, p.round_trip_p90_s, p.round_trip_p99_s, p.round_trip_p999_s,
                       p.round_trip_max_s, 0};
  return o;
}

void fill_alarm(std::uint32_t turbine_id, const monitor::AlarmEvent& e, monitor::Severity severity,
                double raised_sim_time_s, double sim_time_s, std::int64_t raised_wall_time_ns, msg::Alarm& out) {
  out.turbine_id = turbine_id;
  out.kind = static_cast<msg::AlarmKind>(static_cast<int>(e.kind));
  out.alarm_id = e.transition.occurrence;
  out.severity = static_cast<msg::AlarmSeverity>(static_cast<int>(severity));
  out.state = to_msg(e.transition.to);
  out.value = e.transition.value;
  out.limit = e.transition.limit;
  out.raised_sim_time_s = raised_sim_time_s;
  out.changed_sim_time_s = sim_time_s;
  out.raised_wall_time_ns = raised_wall_time_ns;
  char text[128];
  monitor::format_alarm_message(e.kind, e.transition.value, e.transition.limit, text, sizeof text);
  out.message.assign(text);
}

void fill_report(std::uint32_t turbine_id, const monitor::TurbineMonitor& monitor, const monitor::LoopTiming& loop,
                 msg::MonitorReport& m) {
  const monitor::TurbineReport r = monitor.report();
  m.turbine_id = turbine_id;
  m.sim_time_s = r.time_s;
  m.samples = r.samples;
  m.pm_percent = r.pm_percent;
  m.pm_max_percent = r.whole_run.max;
  m.pm_min_percent = r.whole_run.min;
  m.pm_mean_percent = r.whole_run.mean;
  m.pm_std_percent = r.whole_run.std_dev;
  m.window_s = monitor.limits().window_s;
  m.pm_window_max_percent = r.window.max;
  m.pm_window_min_percent = r.window.min;
  m.pm_window_mean_percent = r.window.mean;
  m.pm_window_std_percent = r.window.std_dev;
  m.constraint_violation_samples = r.violation_samples;
  m.time_in_violation_s = r.time_in_violation_s;
  m.active_alarms = static_cast<std::uint32_t>(r.active_alarms);
  m.late_commands = loop.commands_late;
  m.samples_unanswered = loop.samples_unanswered;
  fill_round_trip(loop.round_trip, m);
}

nlohmann::json turbine_run_report(std::uint32_t turbine_id, const monitor::TurbineMonitor& monitor,
                                  const std::array<std::uint64_t, monitor::kAlarmKindCount>& raised_count) {
  const monitor::TurbineReport r = monitor.report();
  nlohmann::json raised;
  for (int k = 0; k < monitor::kAlarmKindCount; ++k) {
    raised[monitor::to_string(static_cast<monitor::AlarmKind>(k))] = raised_count[k];
  }
  return {{"turbine_id", turbine_id},
          {"samples", r.samples},
          {"last_sim_time_s", r.time_s},
          {"pm_percent", {{"from_s", monitor.limits().pm_statistics_from_s},
                          {"samples", r.whole_run.count},
                          {"max", r.whole_run.max}, {"min", r.whole_run.min},
                          {"mean", r.whole_run.mean}, {"std", r.whole_run.std_dev}}},
          {"constraint_violation_samples", r.violation_samples},
          {"constraint_checked_samples", r.constraint_checked_samples},
          {"samples_without_controller_state", r.samples_without_controller_state},
          {"invalid_inputs", r.invalid_inputs},
          {"last_sample_without_controller_state_s", r.last_sample_without_controller_state_s},
          {"time_in_violation_s", r.time_in_violation_s},
          {"alarms_raised", raised},
          {"alarms_active_at_exit", r.active_alarms}};
}

}  // namespace windpitch::messages
