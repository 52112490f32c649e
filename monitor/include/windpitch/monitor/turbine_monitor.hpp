#pragma once
// Every check of one turbine, without DDS: the monitor service feeds it the
// plant's true state and the controller's signals sample by sample, and the
// state of the links (stale data, lost writers) a few times a second; it
// returns the alarm transitions and keeps the PM statistics. Nothing is
// allocated after construction.

#include <array>
#include <cstdint>

#include "windpitch/monitor/alarm.hpp"
#include "windpitch/monitor/statistics.hpp"
#include "windpitch/turbine/physical_ranges.hpp"
#include "windpitch/units.hpp"

namespace windpitch::monitor {

// The benchmark's physical ranges (the default; a monitor's file names its turbine).
inline turbine::PhysicalRanges benchmark_physical_ranges() {
  turbine::TurbineConstants t;
  t.min_pitch_rad = deg_to_rad(-2.0);
  t.max_pitch_rad = deg_to_rad(90.0);
  return turbine::physical_ranges(t);
}

struct MonitorLimits {
  double rotor_speed_reference_rad_s = 162.0 / 95.0;  // omega_r,d (e1 = omega_r - omega_r,d)
  double rotor_speed_limit_rad_s = 1.736;             // delta_omega_r
  double rotor_acceleration_limit_rad_s2 = 0.07;      // delta_domega_r
  double rated_power_w = 4.8e6;                       // P_g,N
  // The power band the speed limit implies at the constant full-load torque:
  // P_g,N (1 +- (delta_omega_r / omega_r,d - 1)).
  double power_band_fraction() const { return rotor_speed_limit_rad_s / rotor_speed_reference_rad_s - 1; }
  double min_pitch_rad = deg_to_rad(-2.0);  // the actuator's range
  double max_pitch_rad = deg_to_rad(90.0);
  double pitch_limit_tolerance_rad = 1e-4;
  // Outside them a value is invalid: not judged, alarmed (value_invalid).
  turbine::PhysicalRanges ranges = benchmark_physical_ranges();
  double window_s = 10.0;     // the sliding window of the PM statistics
  // The whole-run PM statistics from this simulation time on [s] (the
  // paper's x(0) gives PM(0) = 8.07 %, which would be every run's maximum;
  // windpitch sim and montecarlo start theirs there too).
  double pm_statistics_from_s = 0.0;
  double sample_time_s = 0.01;
};

// A sample of the plant's true state (from PlantTruth).
struct PlantSample {
  double time_s = 0;                       // simulation time [s]
  double rotor_speed_rad_s = 0;
  double rotor_acceleration_rad_s2 = 0;
  double generator_speed_rad_s = 0;
  double electrical_power_w = 0;
  std::array<double, 3> pitch_rad{};
  bool safe_mode = false;                  // the plant is feathering: commands lost
  std::uint64_t commands_late = 0;
};

// The controller's latest signals (from ControllerState and PitchCommand).
struct ControllerSample {
  bool present = false;                    // a controller has answered at all
  // The controller's state of this very sample arrived; without it the
  // sample's e1 and e2 cannot be checked, which is itself an alarm.
  bool state_of_this_sample = false;
  bool has_constraints = false;            // the law has e1, e2 bounds (MNACC)
  double e1_upper_rad_s = 0, e1_lower_rad_s = 0;
  double e2_upper_rad_s2 = 0, e2_lower_rad_s2 = 0;
  double alpha1_rad_s2 = 0;
  std::array<double, 3> pitch_reference_rad{};
};

// The links, as the DDS layer reports them.
struct LinkSample {
  bool measurement_stale = false;          // Measurement's deadline missed
  bool command_stale = false;              // PitchCommand's deadline missed
  bool plant_alive = true;                 // a plant's writer is alive
  bool controller_alive = true;
  bool controller_changed = false;         // another controller is now in command
};

// What the DDS layer and the arrival times say of one turbine's streams:
// links_from decides from it what is stale and what is lost.
struct StreamObservation {
  double deadline_s = 0.1;             // of the 100 Hz streams
  double since_measurement_s = 1e9;    // wall time since this turbine's last Measurement
  double since_command_s = 1e9;        // since its last PitchCommand
  bool command_seen = false;           // a PitchCommand for it has ever come
  int plant_writers_alive = 0;         // alive Measurement writers
  int controller_writers_alive = 0;    // alive PitchCommand writers
  bool plant_ever_alive = false;       // a Measurement writer was ever alive
  bool controller_ever_alive = false;
  bool controller_changed = false;     // another controller answered since the last look
};

// Measurements are stale when a plant is alive but silent past the deadline;
// commands only when measurements flow and a controller that has answered
// is alive but silent (a stopped plant is not the controller's fault); a
// plant or controller is lost once it was alive and no writer is.
LinkSample links_from(const StreamObservation& o);

struct AlarmEvent {
  AlarmKind kind = AlarmKind::e1_constraint;
  AlarmTransition transition;
};

// Up to one transition per kind from one call.
struct AlarmEvents {
  std::array<AlarmEvent, kAlarmKindCount> events{};
  int count = 0;
};

struct TurbineReport {
  double time_s = 0;
  std::uint64_t samples = 0;               // samples judged
  // whole_run: from MonitorLimits::pm_statistics_from_s on.
  double pm_percent = 0;
  Summary whole_run, window;
  std::uint64_t violation_samples = 0;     // samples with e1, e2, the speed or the acceleration limit breached
  std::uint64_t constraint_checked_samples = 0;  // samples whose e1 and e2 were checked
  std::uint64_t samples_without_controller_state = 0;
  double last_sample_without_controller_state_s = -1;  // its simulation time; -1: none
  std::uint64_t invalid_inputs = 0;        // samples refused as invalid, here or before (note_invalid)
  double time_in_violation_s = 0;
  int active_alarms = 0;
};

class TurbineMonitor {
 public:
  // `next_occurrence` is the id the next alarm raised takes (shared by the turbines of one
  // monitor, so that an alarm id is unique in its run); not owned.
  TurbineMonitor(const MonitorLimits& limits, const std::array<AlarmRule, kAlarmKindCount>& rules,
                 std::uint64_t* next_occurrence);

  // One sample of the plant (sim time); the controller's signals of it.
  AlarmEvents check_sample(const PlantSample& plant, const ControllerSample& controller);
  // The links at wall time `now_s` (their on-delays count in wall time: a
  // lost plant stops simulation time).
  AlarmEvents check_links(const LinkSample& links, double now_s);
  AlarmEvents check_streams(const StreamObservation& o, double now_s) { return check_links(links_from(o), now_s); }
  AlarmEvents acknowledge(AlarmKind kind, std::uint64_t occurrence, double time_s);
  // An input of this turbine was refused before it reached the monitor (by
  // the service's own checks, by the controller or by the plant): raises
  // value_invalid at once, with `reason` (copied) as its message; the next
  // valid sample returns it to normal.
  AlarmEvents note_invalid(const char* reason, double time_s);
  // Takes up an alarm a previous monitor left active or unacknowledged
  // (AlarmTracker::restore); `message` (copied) is value_invalid's reason.
  void restore(AlarmKind kind, AlarmState state, std::uint64_t occurrence, double raised_s, double changed_s,
               double value, double limit, const char* message);
  // Why value_invalid was last raised ("" if never).
  const char* invalid_reason() const { return invalid_reason_; }

  const AlarmTracker& alarm(AlarmKind kind) const { return trackers_[static_cast<int>(kind)]; }
  TurbineReport report() const;
  const MonitorLimits& limits() const { return limits_; }

 private:
  void observe(AlarmKind kind, const Observation& o, double time_s, AlarmEvents& out);

  MonitorLimits limits_;
  std::array<AlarmTracker, kAlarmKindCount> trackers_;
  std::uint64_t* next_occurrence_;
  RunningStatistics pm_;
  WindowStatistics pm_window_;
  double last_time_s_ = 0, last_pm_ = 0;
  std::uint64_t violation_samples_ = 0;
  std::uint64_t samples_ = 0, constraint_checked_samples_ = 0, samples_without_controller_state_ = 0;
  double last_sample_without_controller_state_s_ = -1;
  std::uint64_t invalid_inputs_ = 0;
  char invalid_reason_[120] = "";
};

}  // namespace windpitch::monitor
