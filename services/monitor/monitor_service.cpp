// windpitch monitor: the constraint and PM monitor as a DDS participant. It
// reads every turbine's PlantTruth, ControllerState, Measurement and
// PitchCommand, runs monitor::TurbineMonitor on each sample, raises alarms
// (journaled, then published: alarm_log.hpp), takes AlarmAck, publishes a
// MonitorReport per turbine ten times a second and writes a run report on
// exit.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../common/bus_options.hpp"
#include "../common/per_turbine.hpp"
#include "../common/periodic.hpp"
#include "../common/seconds.hpp"
#include "../common/service_status.hpp"
#include "../common/shutdown.hpp"
#include "../common/subcommands.hpp"
#include "../common/wall_clock.hpp"
#include "alarm_log.hpp"
#include "windpitch/bus/qos.hpp"
#include "windpitch/config_path.hpp"
#include "windpitch/monitor/monitor_config.hpp"

namespace windpitch::services {
namespace {

using Clock = std::chrono::steady_clock;
using monitor::AlarmKind;

static_assert(static_cast<int>(msg::AlarmKind::ALARM_CONTROLLER_STATE_MISSING) == monitor::kAlarmKindCount - 1,
              "monitor::AlarmKind follows the IDL's AlarmKind");

struct MonitorOptions {
  BusOptions bus;
  std::string config = "monitor/monitor.yaml";
  std::string journal = "monitor-alarms.jsonl";
  std::string report = "monitor-report.json";
  std::string name = "monitor";
  std::uint32_t max_turbines = 64;
  double duration_s = 0;
  // Read PlantTruth (be a reader a lockstep plant waits for) only once this
  // many ControllerState writers (controllers) are matched, waiting at most
  // wait_for_peers_s. Discovery is not symmetric: a controller that has
  // matched this monitor may not be matched by it yet, and a lockstep plant
  // outruns the repair of the states sent before (see process_pending).
  std::int32_t state_writers = 0;
  double wait_for_peers_s = 30.0;
};

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

msg::AlarmState to_msg(monitor::AlarmState s) {
  switch (s) {
    case monitor::AlarmState::active_unacked: return msg::AlarmState::ALARM_ACTIVE_UNACKED;
    case monitor::AlarmState::active_acked: return msg::AlarmState::ALARM_ACTIVE_ACKED;
    case monitor::AlarmState::returned_unacked: return msg::AlarmState::ALARM_RETURNED_UNACKED;
    case monitor::AlarmState::normal: return msg::AlarmState::ALARM_CLEARED;
  }
  return msg::AlarmState::ALARM_CLEARED;
}

// What an operator reads for each kind, with the value and the limit.
const char* message_format(AlarmKind k) {
  switch (k) {
    case AlarmKind::e1_constraint: return "e1 %.4g rad/s outside its constraint %.4g rad/s (eq. 40)";
    case AlarmKind::e2_constraint: return "e2 %.4g rad/s^2 outside its constraint %.4g rad/s^2 (eq. 40)";
    case AlarmKind::rotor_speed_limit: return "rotor speed %.4f rad/s above its limit %.4f rad/s";
    case AlarmKind::rotor_acceleration_limit: return "rotor acceleration %.4g rad/s^2 beyond its limit %.4g rad/s^2";
    case AlarmKind::power_band: return "generated power %.0f W outside its band, limit %.0f W";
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
  return "";
}

struct Turbine {
  Turbine(std::uint32_t id, const monitor::MonitorConfig& c, std::uint64_t* occurrences)
      : turbine_id(id), monitor(c.limits, c.rules, occurrences) {}
  std::uint32_t turbine_id;
  monitor::TurbineMonitor monitor;
  static constexpr std::size_t kPending = 512;
  std::array<msg::PlantTruth, kPending> pending{};       // truths waiting for their ControllerState
  std::array<Clock::time_point, kPending> pending_since{};
  std::size_t pending_head = 0, pending_count = 0;
  std::array<msg::ControllerState, kPending> states{};   // by measurement_sequence % kPending
  bool controller_seen = false;
  monitor::ControllerSample controller;                  // the latest, for samples without their own
  msg::FixedString<15> controller_name;
  bool controller_changed = false;
  Clock::time_point last_measurement{}, last_command{};
  double last_sim_time_s = 0;
  std::array<std::int64_t, monitor::kAlarmKindCount> raised_wall_ns{};
  std::array<std::uint64_t, monitor::kAlarmKindCount> raised_count{};
  monitor::WindowStatistics latency{1000};             // the latest command latencies [s]
  std::uint64_t late_commands = 0;
};

class MonitorService {
 public:
  explicit MonitorService(const MonitorOptions& o)
      : options_(o),
        config_(monitor::load_monitor_config(config_file(o.config))),
        participant_(bus::Participant::create(o.bus.participant(o.name))),
        states_(participant_->create_reader<msg::ControllerState>()),
        measurements_(participant_->create_reader<msg::Measurement>()),
        commands_(participant_->create_reader<msg::PitchCommand>()),
        acks_(participant_->create_reader<msg::AlarmAck>()),
        alarms_(participant_->create_writer<msg::Alarm>()),
        reports_(participant_->create_writer<msg::MonitorReport>()),
        journal_(o.journal, alarms_),
        status_(*participant_, o.name, msg::ServiceRole::ROLE_MONITOR, msg::ControlLaw::LAW_NONE),
        stream_deadline_(bus::topic_qos(msg::TopicTraits<msg::Measurement>::descriptor()).deadline) {
    turbines_.reserve(o.max_turbines);
  }

  int run() {
    std::fprintf(stderr, "windpitch monitor: %s domain %d, journal %s\n", bus::to_string(participant_->vendor()),
                 participant_->domain_id(), options_.journal.c_str());
    if (options_.state_writers > 0 &&
        !states_.wait_for_writers(options_.state_writers, from_seconds(options_.wait_for_peers_s))) {
      std::fprintf(stderr, "windpitch monitor: fewer than %d ControllerState writer(s) after %.0f s; reading\n",
                   options_.state_writers, options_.wait_for_peers_s);
    }
    truths_.emplace(participant_->create_reader<msg::PlantTruth>());
    started_ = Clock::now();
    PeriodicSchedule tick(std::chrono::milliseconds(10));
    int cycle = 0;
    while (!stop_requested() && (options_.duration_s <= 0 || seconds_since(started_) < options_.duration_s)) {
      take_inputs();
      process_pending();
      if (cycle % 10 == 0) check_links_and_report();
      status_.tick(samples_, tick.overruns(), turbines_.size());
      ++cycle;
      tick.wait_for_next_cycle();
    }
    // What has arrived is judged before the report: a lockstep run's last
    // samples are not lost to the wait for their ControllerState.
    take_inputs();
    for (Turbine& t : turbines_) {
      while (t.pending_count > 0) process_one(t);
    }
    if (!journal_.drain(std::chrono::seconds(5))) {
      std::fprintf(stderr, "windpitch monitor: the alarm journal did not take every transition in 5 s\n");
    }
    write_run_report();
    alarms_.wait_for_acknowledgments(std::chrono::seconds(2));
    return 0;
  }

 private:
  Turbine* turbine(std::uint32_t id) {
    return entry_of_turbine(turbines_, options_.max_turbines, id, [&] {
      std::fprintf(stderr, "windpitch monitor: watching turbine %u\n", id);
      return Turbine(id, config_, &occurrences_);
    });
  }

  void take_inputs() {
    const Clock::time_point now = Clock::now();
    while (measurements_.take(measurement_)) {
      if (Turbine* t = turbine(measurement_.turbine_id)) t->last_measurement = now;
    }
    while (commands_.take(command_)) {
      Turbine* t = turbine(command_.turbine_id);
      if (t == nullptr) continue;
      t->last_command = now;
      if (t->controller_seen && t->controller_name.view() != command_.controller_name.view()) {
        t->controller_changed = true;
      }
      t->controller_seen = true;
      t->controller_name = command_.controller_name;
      t->controller.pitch_reference_rad = command_.pitch_reference_rad;
    }
    while (states_.take(state_)) {
      if (Turbine* t = turbine(state_.turbine_id)) t->states[state_.measurement_sequence % Turbine::kPending] = state_;
    }
    while (truths_->take(truth_)) {
      Turbine* t = turbine(truth_.turbine_id);
      if (t == nullptr) continue;
      if (t->pending_count == Turbine::kPending) process_one(*t);  // full: judge the oldest without waiting
      const std::size_t slot = (t->pending_head + t->pending_count) % Turbine::kPending;
      t->pending[slot] = truth_;
      t->pending_since[slot] = now;
      ++t->pending_count;
    }
    while (acks_.take(ack_)) acknowledge(ack_);
  }

  // A truth is judged with the ControllerState of its own sample once that
  // has come, or without it at judge_without_state_at.
  void process_pending() {
    const Clock::time_point now = Clock::now();
    if (!state_writer_matched_ && states_.status().matched_writers > 0) {
      state_writer_matched_ = true;
      state_writer_matched_at_ = now;
    }
    for (Turbine& t : turbines_) {
      while (t.pending_count > 0) {
        const msg::PlantTruth& p = t.pending[t.pending_head];
        const msg::ControllerState& s = t.states[p.sample_sequence % Turbine::kPending];
        const bool has_state = s.measurement_sequence == p.sample_sequence && s.turbine_id == p.turbine_id;
        if (!has_state && now < judge_without_state_at(t.pending_since[t.pending_head])) break;
        process_one(t);
      }
    }
  }

  // 200 ms after the truth came (no controller, or one that lost it: judged,
  // and alarmed, on time). Discovery is not symmetric: a monitor that has
  // matched the plant may match a controller a moment later, and the
  // controller's transient-local history then repairs the states its reader
  // missed before it knew the writer. So until the first ControllerState
  // writer is matched, 2 s after the truth came; and never before 1 s after
  // that match.
  Clock::time_point judge_without_state_at(Clock::time_point came) const {
    if (!state_writer_matched_) return came + kStateWaitBeforeDiscovery;
    return std::max(came + kStateWait, state_writer_matched_at_ + kHistoryRepair);
  }

  void process_one(Turbine& t) {
    const msg::PlantTruth& p = t.pending[t.pending_head];
    const msg::ControllerState& s = t.states[p.sample_sequence % Turbine::kPending];
    monitor::ControllerSample& c = t.controller;
    c.present = t.controller_seen;
    c.state_of_this_sample = s.measurement_sequence == p.sample_sequence && s.turbine_id == p.turbine_id;
    if (c.state_of_this_sample) {
      c.present = true;
      c.has_constraints = s.e1_upper_rad_s != 0 || s.e1_lower_rad_s != 0;
      c.e1_upper_rad_s = s.e1_upper_rad_s;
      c.e1_lower_rad_s = s.e1_lower_rad_s;
      c.e2_upper_rad_s2 = s.e2_upper_rad_s2;
      c.e2_lower_rad_s2 = s.e2_lower_rad_s2;
      c.alpha1_rad_s2 = s.alpha1_rad_s2;
      c.pitch_reference_rad = s.pitch_reference_rad;
    } else {
      c.has_constraints = false;  // no signals for this sample: judge the limits only
    }
    monitor::PlantSample sample;
    sample.time_s = p.sim_time_s;
    sample.rotor_speed_rad_s = p.rotor_speed_rad_s;
    sample.rotor_acceleration_rad_s2 = p.rotor_acceleration_rad_s2;
    sample.generator_speed_rad_s = p.generator_speed_rad_s;
    sample.electrical_power_w = p.electrical_power_w;
    sample.pitch_rad = p.pitch_rad;
    sample.safe_mode = p.mode == msg::PlantMode::PLANT_SAFE_FEATHERING;
    sample.commands_late = p.commands_late;
    publish(t, t.monitor.check_sample(sample, c));
    t.last_sim_time_s = p.sim_time_s;
    t.late_commands = p.commands_late;
    if (p.commands_applied + p.commands_clamped > 0) t.latency.add(p.last_command_latency_s);
    t.pending_head = (t.pending_head + 1) % Turbine::kPending;
    --t.pending_count;
    ++samples_;
  }

  void check_links_and_report() {
    const Clock::time_point now = Clock::now();
    const bus::ReaderStatus plant = measurements_.status(), controller = commands_.status();
    if (plant.alive_writers > 0) plant_seen_ = true;
    if (controller.alive_writers > 0) controller_seen_ = true;
    for (Turbine& t : turbines_) {
      monitor::LinkSample l;
      const bool measurements_flow = now - t.last_measurement <= stream_deadline_;
      l.measurement_stale = plant.alive_writers > 0 && !measurements_flow;
      l.command_stale = t.controller_seen && controller.alive_writers > 0 && measurements_flow &&
                        now - t.last_command > stream_deadline_;
      l.plant_alive = !plant_seen_ || plant.alive_writers > 0;
      l.controller_alive = !controller_seen_ || controller.alive_writers > 0;
      l.controller_changed = t.controller_changed;
      t.controller_changed = false;
      publish(t, t.monitor.check_links(l, seconds_since(started_)));
      publish_report(t);
    }
  }

  void acknowledge(const msg::AlarmAck& a) {
    const int kind = static_cast<int>(a.kind);
    if (kind < 0 || kind >= monitor::kAlarmKindCount) return;
    for (Turbine& t : turbines_) {
      if (t.turbine_id == a.turbine_id) publish(t, t.monitor.acknowledge(static_cast<AlarmKind>(kind), a.alarm_id, 0));
    }
  }

  void publish(Turbine& t, const monitor::AlarmEvents& events) {
    for (int i = 0; i < events.count; ++i) {
      const monitor::AlarmEvent& e = events.events[i];
      const int k = static_cast<int>(e.kind);
      const monitor::AlarmTracker& tracker = t.monitor.alarm(e.kind);
      if (e.transition.from == monitor::AlarmState::normal) {
        t.raised_wall_ns[k] = wall_time_ns();
        ++t.raised_count[k];
      }
      alarm_.turbine_id = t.turbine_id;
      alarm_.kind = static_cast<msg::AlarmKind>(k);
      alarm_.alarm_id = e.transition.occurrence;
      alarm_.severity = static_cast<msg::AlarmSeverity>(static_cast<int>(tracker.rule().severity));
      alarm_.state = to_msg(e.transition.to);
      alarm_.value = e.transition.value;
      alarm_.limit = e.transition.limit;
      alarm_.raised_sim_time_s = t.last_sim_time_s;
      alarm_.changed_sim_time_s = t.last_sim_time_s;
      alarm_.raised_wall_time_ns = t.raised_wall_ns[k];
      char text[128];
      std::snprintf(text, sizeof text, message_format(e.kind), e.transition.value, e.transition.limit);
      alarm_.message.assign(text);
      journal_.push(alarm_);
    }
  }

  void publish_report(Turbine& t) {
    const monitor::TurbineReport r = t.monitor.report();
    msg::MonitorReport m{};
    m.turbine_id = t.turbine_id;
    m.sim_time_s = r.time_s;
    m.samples = r.samples;
    m.pm_percent = r.pm_percent;
    m.pm_max_percent = r.whole_run.max;
    m.pm_min_percent = r.whole_run.min;
    m.pm_mean_percent = r.whole_run.mean;
    m.pm_std_percent = r.whole_run.std_dev;
    m.window_s = t.monitor.limits().window_s;
    m.pm_window_max_percent = r.window.max;
    m.pm_window_min_percent = r.window.min;
    m.pm_window_mean_percent = r.window.mean;
    m.pm_window_std_percent = r.window.std_dev;
    m.constraint_violation_samples = r.violation_samples;
    m.time_in_violation_s = r.time_in_violation_s;
    m.active_alarms = static_cast<std::uint32_t>(r.active_alarms);
    m.late_commands = t.late_commands;
    m.loop_latency_p50_s = t.latency.percentile(0.5);
    m.loop_latency_p99_s = t.latency.percentile(0.99);
    reports_.write(m);
  }

  void write_run_report() {
    nlohmann::json turbines = nlohmann::json::array();
    for (Turbine& t : turbines_) {
      const monitor::TurbineReport r = t.monitor.report();
      nlohmann::json raised;
      for (int k = 0; k < monitor::kAlarmKindCount; ++k) {
        raised[monitor::to_string(static_cast<AlarmKind>(k))] = t.raised_count[k];
      }
      turbines.push_back({{"turbine_id", t.turbine_id},
                          {"samples", r.samples},
                          {"last_sim_time_s", r.time_s},
                          {"pm_percent", {{"from_s", t.monitor.limits().pm_statistics_from_s},
                                          {"samples", r.whole_run.count},
                                          {"max", r.whole_run.max}, {"min", r.whole_run.min},
                                          {"mean", r.whole_run.mean}, {"std", r.whole_run.std_dev}}},
                          {"constraint_violation_samples", r.violation_samples},
                          {"constraint_checked_samples", r.constraint_checked_samples},
                          {"samples_without_controller_state", r.samples_without_controller_state},
                          {"last_sample_without_controller_state_s", r.last_sample_without_controller_state_s},
                          {"time_in_violation_s", r.time_in_violation_s},
                          {"alarms_raised", raised},
                          {"alarms_active_at_exit", r.active_alarms}});
    }
    const nlohmann::json report = {{"monitor", options_.name},
                                   {"vendor", bus::to_string(participant_->vendor())},
                                   {"wall_time_s", seconds_since(started_)},
                                   {"samples_checked", samples_},
                                   {"alarm_journal", options_.journal},
                                   {"alarm_transitions_journaled", journal_.written()},
                                   {"alarm_transitions_dropped", journal_.dropped()},
                                   {"turbines", turbines}};
    std::ofstream f(options_.report);
    f << report.dump(2) << "\n";
    if (!f.flush()) std::fprintf(stderr, "windpitch monitor: cannot write %s\n", options_.report.c_str());
    std::fprintf(stderr, "windpitch monitor: checked %llu samples of %zu turbine(s); report %s\n",
                 static_cast<unsigned long long>(samples_), turbines_.size(), options_.report.c_str());
  }

  MonitorOptions options_;
  monitor::MonitorConfig config_;
  std::unique_ptr<bus::Participant> participant_;
  std::optional<bus::Reader<msg::PlantTruth>> truths_;  // from run() on
  bus::Reader<msg::ControllerState> states_;
  bus::Reader<msg::Measurement> measurements_;
  bus::Reader<msg::PitchCommand> commands_;
  bus::Reader<msg::AlarmAck> acks_;
  bus::Writer<msg::Alarm> alarms_;
  bus::Writer<msg::MonitorReport> reports_;
  AlarmJournal journal_;
  StatusAnnouncer status_;
  std::chrono::nanoseconds stream_deadline_;
  std::vector<Turbine> turbines_;
  std::uint64_t occurrences_ = 1;
  std::uint64_t samples_ = 0;
  bool plant_seen_ = false, controller_seen_ = false;
  static constexpr std::chrono::milliseconds kStateWait{200}, kStateWaitBeforeDiscovery{2000}, kHistoryRepair{1000};
  bool state_writer_matched_ = false;  // once, ever
  Clock::time_point state_writer_matched_at_{};
  Clock::time_point started_;
  msg::PlantTruth truth_{};
  msg::ControllerState state_{};
  msg::Measurement measurement_{};
  msg::PitchCommand command_{};
  msg::AlarmAck ack_{};
  msg::Alarm alarm_{};
};

}  // namespace

void add_monitor_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<MonitorOptions>();
  CLI::App* cmd = app.add_subcommand("monitor", "Check every turbine's constraints, limits and links; raise alarms");
  cmd->add_option("--config", o->config, "Limits and alarm rules (a path, or relative to config/)")
      ->capture_default_str();
  cmd->add_option("--journal", o->journal, "JSON-lines file every alarm transition is appended to")
      ->capture_default_str();
  cmd->add_option("--report", o->report, "Run report written on exit (JSON)")->capture_default_str();
  cmd->add_option("--max-turbines", o->max_turbines, "Most turbines watched")->capture_default_str();
  cmd->add_option("--duration", o->duration_s, "Wall-clock seconds to run (0: until Ctrl-C)");
  cmd->add_option("--name", o->name, "Service name (unique on the domain)")->capture_default_str();
  cmd->add_option("--wait-for-state-writers", o->state_writers,
                  "Read PlantTruth only once this many ControllerState writers (controllers) are matched (lockstep runs)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--wait-for-peers", o->wait_for_peers_s, "How long to wait for them [s]")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  o->bus.add_to(*cmd);
  cmd->callback([o, &exit_code] { exit_code = MonitorService(*o).run(); });
}

}  // namespace windpitch::services
