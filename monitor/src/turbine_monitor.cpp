#include "windpitch/monitor/turbine_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "windpitch/power_metric.hpp"
#include "windpitch/sample_check.hpp"

namespace windpitch::monitor {
namespace {

constexpr Observation kFine{1.0, 0.0, 0.0};
constexpr Observation kBreached{-1.0, 1.0, 0.0};

Observation flag(bool breached) { return breached ? kBreached : kFine; }

// How far e is inside [lower, upper], and the bound on its side.
Observation inside_band(double e, double lower, double upper) {
  const bool high = e >= 0;
  return {high ? upper - e : e - lower, e, high ? upper : lower};
}

}  // namespace

LinkSample links_from(const StreamObservation& o) {
  LinkSample l;
  const bool measurements_flow = o.since_measurement_s <= o.deadline_s;
  l.measurement_stale = o.plant_writers_alive > 0 && !measurements_flow;
  l.command_stale = o.command_seen && o.controller_writers_alive > 0 && measurements_flow &&
                    o.since_command_s > o.deadline_s;
  l.plant_alive = !o.plant_ever_alive || o.plant_writers_alive > 0;
  l.controller_alive = !o.controller_ever_alive || o.controller_writers_alive > 0;
  l.controller_changed = o.controller_changed;
  return l;
}

TurbineMonitor::TurbineMonitor(const MonitorLimits& limits, const std::array<AlarmRule, kAlarmKindCount>& rules,
                               std::uint64_t* next_occurrence)
    : limits_(limits),
      next_occurrence_(next_occurrence),
      pm_window_(static_cast<std::size_t>(std::max(1.0, std::round(limits.window_s / limits.sample_time_s)))) {
  for (int k = 0; k < kAlarmKindCount; ++k) trackers_[k] = AlarmTracker(rules[k]);
}

void TurbineMonitor::observe(AlarmKind kind, const Observation& o, double time_s, AlarmEvents& out) {
  const AlarmTransition t = trackers_[static_cast<int>(kind)].observe(o, time_s, *next_occurrence_);
  if (t.changed()) out.events[out.count++] = {kind, t};
}

AlarmEvents TurbineMonitor::check_sample(const PlantSample& p, const ControllerSample& c) {
  AlarmEvents out;
  const MonitorLimits& l = limits_;
  const double t = p.time_s;

  SampleCheck check;
  check.within("rotor_speed_rad_s", p.rotor_speed_rad_s, l.ranges.rotor_speed_rad_s)
      .within("rotor_acceleration_rad_s2", p.rotor_acceleration_rad_s2, l.ranges.rotor_acceleration_rad_s2)
      .within("generator_speed_rad_s", p.generator_speed_rad_s, l.ranges.generator_speed_rad_s)
      .within("electrical_power_w", p.electrical_power_w, l.ranges.electrical_power_w)
      .each_within("pitch_rad", p.pitch_rad.data(), 3, l.ranges.pitch_rad);
  if (!check.ok()) {
    char why[96];
    std::snprintf(invalid_reason_, sizeof invalid_reason_, "PlantTruth: %s", check.describe(why, sizeof why));
    ++invalid_inputs_;
  }
  observe(AlarmKind::value_invalid, flag(!check.ok()), t, out);
  if (!check.ok()) return out;  // nothing else can be judged on this sample

  const double e1 = p.rotor_speed_rad_s - l.rotor_speed_reference_rad_s;
  bool violated = false;
  observe(AlarmKind::controller_state_missing, flag(!c.state_of_this_sample), t, out);
  if (!c.state_of_this_sample) {
    ++samples_without_controller_state_;
    last_sample_without_controller_state_s_ = t;
  }
  if (c.state_of_this_sample && c.has_constraints) {
    ++constraint_checked_samples_;
    const Observation o1 = inside_band(e1, c.e1_lower_rad_s, c.e1_upper_rad_s);
    const Observation o2 = inside_band(p.rotor_acceleration_rad_s2 - c.alpha1_rad_s2, c.e2_lower_rad_s2, c.e2_upper_rad_s2);
    observe(AlarmKind::e1_constraint, o1, t, out);
    observe(AlarmKind::e2_constraint, o2, t, out);
    violated = !(o1.margin > 0) || !(o2.margin > 0);
  }
  const Observation speed{l.rotor_speed_limit_rad_s - p.rotor_speed_rad_s, p.rotor_speed_rad_s, l.rotor_speed_limit_rad_s};
  const double a = p.rotor_acceleration_rad_s2;
  const Observation acceleration{l.rotor_acceleration_limit_rad_s2 - std::abs(a), a,
                                 std::copysign(l.rotor_acceleration_limit_rad_s2, a)};
  observe(AlarmKind::rotor_speed_limit, speed, t, out);
  observe(AlarmKind::rotor_acceleration_limit, acceleration, t, out);
  violated = violated || !(speed.margin > 0) || !(acceleration.margin > 0);

  const double band = l.power_band_fraction() * l.rated_power_w;
  const double dp = p.electrical_power_w - l.rated_power_w;
  observe(AlarmKind::power_band, {band - std::abs(dp), p.electrical_power_w, l.rated_power_w + std::copysign(band, dp)},
          t, out);

  bool at_limit = false;
  for (double r : c.pitch_reference_rad) {
    at_limit = at_limit || r <= l.min_pitch_rad + l.pitch_limit_tolerance_rad ||
               r >= l.max_pitch_rad - l.pitch_limit_tolerance_rad;
  }
  observe(AlarmKind::pitch_at_limit, flag(c.present && at_limit), t, out);
  observe(AlarmKind::plant_safe_mode, flag(p.safe_mode), t, out);

  last_pm_ = power_metric_percent(p.electrical_power_w, l.rated_power_w);
  if (t >= l.pm_statistics_from_s - 1e-9) pm_.add(last_pm_);
  ++samples_;
  pm_window_.add(last_pm_);
  last_time_s_ = t;
  if (violated) ++violation_samples_;
  return out;
}

AlarmEvents TurbineMonitor::check_links(const LinkSample& links, double now_s) {
  AlarmEvents out;
  observe(AlarmKind::measurement_stale, flag(links.measurement_stale), now_s, out);
  observe(AlarmKind::command_stale, flag(links.command_stale), now_s, out);
  observe(AlarmKind::plant_lost, flag(!links.plant_alive), now_s, out);
  observe(AlarmKind::controller_lost, flag(!links.controller_alive), now_s, out);
  observe(AlarmKind::controller_changed, flag(links.controller_changed), now_s, out);
  return out;
}

AlarmEvents TurbineMonitor::note_invalid(const char* reason, double time_s) {
  std::snprintf(invalid_reason_, sizeof invalid_reason_, "%s", reason);
  ++invalid_inputs_;
  AlarmEvents out;
  observe(AlarmKind::value_invalid, kBreached, time_s, out);
  return out;
}

void TurbineMonitor::restore(AlarmKind kind, AlarmState state, std::uint64_t occurrence, double raised_s,
                             double changed_s, double value, double limit, const char* message) {
  trackers_[static_cast<int>(kind)].restore(state, occurrence, raised_s, changed_s, value, limit);
  if (kind == AlarmKind::value_invalid) std::snprintf(invalid_reason_, sizeof invalid_reason_, "%s", message);
}

AlarmEvents TurbineMonitor::acknowledge(AlarmKind kind, std::uint64_t occurrence, double time_s) {
  AlarmEvents out;
  const AlarmTransition t = trackers_[static_cast<int>(kind)].acknowledge(occurrence, time_s);
  if (t.changed()) out.events[out.count++] = {kind, t};
  return out;
}

TurbineReport TurbineMonitor::report() const {
  TurbineReport r;
  r.time_s = last_time_s_;
  r.samples = samples_;
  r.pm_percent = last_pm_;
  r.whole_run = pm_.summary();
  r.window = pm_window_.summary();
  r.violation_samples = violation_samples_;
  r.constraint_checked_samples = constraint_checked_samples_;
  r.samples_without_controller_state = samples_without_controller_state_;
  r.last_sample_without_controller_state_s = last_sample_without_controller_state_s_;
  r.invalid_inputs = invalid_inputs_;
  r.time_in_violation_s = static_cast<double>(violation_samples_) * limits_.sample_time_s;
  for (const AlarmTracker& a : trackers_) r.active_alarms += a.active() ? 1 : 0;
  return r;
}

}  // namespace windpitch::monitor
