#pragma once
// One alarm's life cycle, as in industrial alarm management (ISA-18.2):
//
//   normal --breach held for the on-delay--> active, unacknowledged
//   active, unacknowledged --ack--> active, acknowledged
//   active, unacknowledged --back inside by the deadband--> returned, unacknowledged
//   active, acknowledged --back inside by the deadband--> cleared (normal)
//   returned, unacknowledged --ack--> cleared (normal)
//   returned, unacknowledged --breach again--> active, unacknowledged (same occurrence)
//
// The on-delay keeps one noisy sample from raising an alarm; the deadband
// keeps a value hovering at its limit from raising and clearing it in turn.
// Pure: time is the caller's (simulation time), nothing is allocated.

#include <cstddef>
#include <cstdint>

namespace windpitch::monitor {

// In the order of the IDL's AlarmKind (the monitor service checks it).
enum class AlarmKind {
  e1_constraint,
  e2_constraint,
  rotor_speed_limit,
  rotor_acceleration_limit,
  power_band,
  measurement_stale,
  command_stale,
  plant_lost,
  controller_lost,
  controller_changed,
  value_invalid,
  pitch_at_limit,
  plant_safe_mode,
  controller_state_missing,
};
inline constexpr int kAlarmKindCount = 14;
const char* to_string(AlarmKind k);
// What an operator reads of an alarm of kind k: a printf format taking the
// transition's value and limit (in that order, as doubles; kinds without
// them ignore both). Writes at most `size` bytes with the NUL.
void format_alarm_message(AlarmKind k, double value, double limit, char* out, std::size_t size);

enum class Severity { info, warning, major, critical };
enum class AlarmState { normal, active_unacked, active_acked, returned_unacked };
const char* to_string(Severity s);
const char* to_string(AlarmState s);

struct AlarmRule {
  Severity severity = Severity::major;
  double on_delay_s = 0.0;   // the breach must last this long before the alarm is raised [s]
  // Back to normal only once the value is inside its limit by this much (in
  // the unit of Observation::margin).
  double deadband = 0.0;
};

// What a check says about one sample: how far inside its limit the value is
// (margin > 0: inside; <= 0: breached), and the value and limit to report.
struct Observation {
  double margin = 1.0;
  double value = 0.0;
  double limit = 0.0;
};

struct AlarmTransition {
  AlarmState from = AlarmState::normal, to = AlarmState::normal;
  std::uint64_t occurrence = 0;  // the alarm id, new each time it is raised from normal
  double value = 0, limit = 0;
  double time_s = 0;
  bool changed() const { return from != to; }
};

class AlarmTracker {
 public:
  AlarmTracker() = default;
  explicit AlarmTracker(const AlarmRule& rule) : rule_(rule) {}

  // One sample at time_s; `next_occurrence` supplies the id when the alarm is
  // raised from normal. Returns the transition (changed() false if none).
  AlarmTransition observe(const Observation& o, double time_s, std::uint64_t& next_occurrence);
  // An operator's acknowledgement of `occurrence`; ignored for another one.
  AlarmTransition acknowledge(std::uint64_t occurrence, double time_s);
  // Takes up an alarm a previous monitor left in `state` (from its journal):
  // the same occurrence goes on, acknowledged or not, and returns or clears
  // as if this tracker had raised it. Ignored for `normal`.
  void restore(AlarmState state, std::uint64_t occurrence, double raised_s, double changed_s, double value,
               double limit);

  AlarmState state() const { return state_; }
  bool active() const { return state_ == AlarmState::active_unacked || state_ == AlarmState::active_acked; }
  std::uint64_t occurrence() const { return occurrence_; }
  double raised_time_s() const { return raised_s_; }
  double changed_time_s() const { return changed_s_; }
  double value() const { return value_; }
  double limit() const { return limit_; }
  const AlarmRule& rule() const { return rule_; }

 private:
  AlarmTransition move_to(AlarmState to, double time_s);

  AlarmRule rule_;
  AlarmState state_ = AlarmState::normal;
  std::uint64_t occurrence_ = 0;
  double breach_since_s_ = -1;  // < 0: not breached
  double raised_s_ = 0, changed_s_ = 0;
  double value_ = 0, limit_ = 0;
};

}  // namespace windpitch::monitor
