// windpitch monitor: the constraint and PM monitor as a DDS participant. It
// reads every turbine's PlantTruth, ControllerState, Measurement and
// PitchCommand, checks each (input_gate.hpp: an invalid one raises
// value_invalid and is not used), runs monitor::TurbineMonitor on each sample, raises alarms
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

#include "../common/log.hpp"
#include "../common/allocation_watch.hpp"
#include "../common/bus_options.hpp"
#include "../common/realtime.hpp"
#include "../common/per_turbine.hpp"
#include "../common/periodic.hpp"
#include "../common/seconds.hpp"
#include "../common/service_status.hpp"
#include "../common/shutdown.hpp"
#include "../common/subcommands.hpp"
#include "../common/wall_clock.hpp"
#include "windpitch/messages/sample_validation.hpp"
#include "alarm_log.hpp"
#include "input_gate.hpp"
#include "windpitch/messages/monitor_messages.hpp"
#include "windpitch/bus/qos.hpp"
#include "windpitch/config_path.hpp"
#include "windpitch/monitor/monitor_config.hpp"
#include "windpitch/monitor/sample_join.hpp"

namespace windpitch::services {
using messages::check_sample;
using messages::state_of;
using messages::truth_of;
using messages::fill_alarm;
using messages::restore_alarm;
using messages::fill_report;
using messages::turbine_run_report;
namespace {

using Clock = std::chrono::steady_clock;
using monitor::AlarmKind;

struct MonitorOptions {
  BusOptions bus;
  RealtimeOptions realtime;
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
  // outruns the repair of the states sent before (monitor::SampleJoin).
  std::int32_t state_writers = 0;
  double wait_for_peers_s = 30.0;
  bool recover = true;  // take up the alarms the journal leaves unresolved
  // The plant runs in lockstep: a truth waits for its ControllerState at the
  // plant's pace (monitor::Pacing::plant), never judged without it by a
  // wall-clock wait.
  bool lockstep = false;
};

// How long a restarted monitor gives the streams of the turbines it takes up
// to come back before it calls them stale: discovery, several seconds across
// vendors (a turbine first heard of is judged only from its first sample on).
constexpr std::chrono::seconds kRediscovery{10};

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct WatchedTurbine {
  WatchedTurbine(std::uint32_t id, const monitor::MonitorConfig& c, std::uint64_t* next_alarm_id, monitor::Pacing pacing)
      : turbine_id(id), monitor(c.limits, c.rules, next_alarm_id), gate(c.limits.ranges), join(pacing) {}
  std::uint32_t turbine_id;
  monitor::TurbineMonitor monitor;
  InputGate gate;
  monitor::SampleJoin join;                  // truths waiting for their ControllerState
  bool controller_seen = false;
  msg::FixedString<15> controller_name;   // in command, as the plant says
  std::uint64_t controller_changes = 0;   // as the plant counts them
  bool controller_changed = false;
  Clock::time_point last_measurement{}, last_command{};
  double last_sim_time_s = 0;   // of the last sample judged
  double heard_sim_time_s = 0;  // of the last PlantTruth taken (it waits to be judged)
  // A monitor restarted mid-run: its predecessor judged every sample written
  // before its journal's last transition (CLOCK_REALTIME [ns]), and
  // PlantTruth's history replays them: they are not judged again.
  std::int64_t judged_until_wall_ns = 0;
  std::array<double, monitor::kAlarmKindCount> raised_sim_s{};
  std::array<std::int64_t, monitor::kAlarmKindCount> raised_wall_ns{};
  std::array<std::uint64_t, monitor::kAlarmKindCount> raised_count{};
  monitor::LoopTiming loop;  // the plant's latest figures of its loop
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
        journal_(o.journal, [this](const msg::Alarm& a) { alarms_.write(a); }),
        status_(*participant_, o.name, msg::ServiceRole::ROLE_MONITOR, msg::ControlLaw::LAW_NONE),
        stream_deadline_(bus::topic_qos(msg::TopicTraits<msg::Measurement>::descriptor()).deadline) {
    turbines_.reserve(o.max_turbines);
  }

  int run() {
    log::info("%s domain %d, journal %s", bus::to_string(participant_->vendor()),
                 participant_->domain_id(), options_.journal.c_str());
    if (options_.recover) recover_alarms();
    if (options_.state_writers > 0 &&
        !states_.wait_for_writers(options_.state_writers, from_seconds(options_.wait_for_peers_s))) {
      log::warn("fewer than %d ControllerState writer(s) after %.0f s; reading",
                   options_.state_writers, options_.wait_for_peers_s);
    }
    truths_.emplace(participant_->create_reader<msg::PlantTruth>());
    started_ = Clock::now();
    PeriodicSchedule tick(std::chrono::milliseconds(10));
    int cycle = 0;
    // After start-up (2 s: every turbine and stream seen, the ring buffers
    // warm), the loop allocates nothing (tests/alloc counts).
    constexpr int kStartUpCycles = 200;
    AllocationWatch allocations;
    while (!stop_requested() && (options_.duration_s <= 0 || seconds_since(started_) < options_.duration_s)) {
      take_inputs();
      process_pending();
      if (cycle % 10 == 0) {
        check_links_and_report();
        check_journal();
      }
      status_.tick(samples_, tick.overruns(), turbines_.size());
      ++cycle;
      if (cycle == kStartUpCycles) allocations.start(samples_);
      tick.wait_for_next_cycle();
    }
    allocations.report("windpitch monitor", samples_);
    // What has arrived is judged before the report: a lockstep run's last
    // samples are not lost to the wait for their ControllerState.
    take_inputs();
    for (WatchedTurbine& t : turbines_) judge_all_waiting(t);
    if (!journal_.drain(std::chrono::seconds(5))) {
      log::warn("the alarm journal did not take every transition in 5 s");
    }
    write_run_report();
    alarms_.wait_for_acknowledgments(std::chrono::seconds(2));
    if (journal_.write_failures() > 0) {
      log::warn("%llu alarm transition(s) were not written to %s",
                   static_cast<unsigned long long>(journal_.write_failures()), options_.journal.c_str());
      return 1;
    }
    return 0;
  }

 private:
  WatchedTurbine* turbine(std::uint32_t id) {
    return entry_of_turbine(turbines_, options_.max_turbines, id, [&] {
      log::info("watching turbine %u", id);
      WatchedTurbine t(id, config_, &next_alarm_id_, options_.lockstep ? monitor::Pacing::plant : monitor::Pacing::real_time);
      if (const auto judged = judged_until_wall_ns_.find(id); judged != judged_until_wall_ns_.end()) {
        t.judged_until_wall_ns = judged->second;
      }
      if (state_writer_matched_at_) t.join.state_writer_matched(*state_writer_matched_at_);
      return t;
    });
  }

  void take_inputs() {
    const Clock::time_point now = Clock::now();
    while (measurements_.take(measurement_)) {
      if (WatchedTurbine* t = turbine(measurement_.turbine_id)) t->last_measurement = now;
    }
    // With hot standby every controller answers: only the one in command
    // (as the plant says, PlantTruth.controller_in_command) is judged.
    while (commands_.take(command_)) {
      WatchedTurbine* t = turbine(command_.turbine_id);
      if (t == nullptr) continue;
      t->last_command = now;
      t->controller_seen = true;
      if (in_command(*t, command_.controller_name)) t->join.note_command(command_.pitch_reference_rad);
    }
    while (states_.take(state_)) {
      WatchedTurbine* t = turbine(state_.turbine_id);
      if (t == nullptr) continue;
      if (alarm_if_refused(*t, t->gate.check_state(state_))) continue;
      alarm_if_refused(*t, t->gate.controller_refusals(state_));
      t->join.add_state(state_of(state_));  // every controller's: the truth says whose was applied
    }
    while (truths_->take(truth_, &info_)) {
      WatchedTurbine* t = turbine(truth_.turbine_id);
      if (t == nullptr) continue;
      if (alarm_if_refused(*t, t->gate.check_truth(truth_, info_.writer, now))) continue;
      alarm_if_refused(*t, t->gate.plant_refusals(truth_));
      if (info_.source_timestamp_ns <= t->judged_until_wall_ns) continue;
      if (truth_.controller_changes > t->controller_changes) t->controller_changed = true;
      t->controller_changes = truth_.controller_changes;
      if (!truth_.controller_in_command.empty()) t->controller_name = truth_.controller_in_command;
      t->heard_sim_time_s = truth_.sim_time_s;
      const monitor::TruthOfSample truth = truth_of(truth_);
      while (!t->join.add_truth(truth, now)) judge_oldest(*t);  // full: judge the oldest without waiting
    }
    while (acks_.take(ack_)) {
      if (check_sample(ack_).ok()) acknowledge(ack_);
    }
  }

  // A monitor restarted mid-run carries on with every alarm its journal
  // leaves active or unacknowledged: the same ids, published again (a
  // console started since sees them), returning or clearing as usual.
  void recover_alarms() {
    const JournalRecovery r = read_alarm_journal(options_.journal);
    next_alarm_id_ = std::max(next_alarm_id_, r.next_alarm_id);
    judged_until_wall_ns_ = r.judged_until_wall_ns;
    std::size_t taken_up = 0;
    for (const msg::Alarm& a : r.unresolved) {
      WatchedTurbine* t = a.turbine_id == 0 ? nullptr : turbine(a.turbine_id);
      if (t == nullptr || !restore_alarm(a, t->monitor)) continue;  // a previous run's journal_failed: its own
      const int k = static_cast<int>(a.kind);
      t->raised_sim_s[k] = a.raised_sim_time_s;
      t->raised_wall_ns[k] = a.raised_wall_time_ns;
      // Not stale before discovery could bring the streams back.
      t->last_measurement = t->last_command = Clock::now() + kRediscovery;
      t->last_sim_time_s = std::max(t->last_sim_time_s, a.changed_sim_time_s);
      alarms_.write(a);
      ++taken_up;
    }
    if (r.unreadable_lines > 0) {
      log::warn("%zu of %zu journal line(s) unreadable (a write cut short?), skipped",
                   r.unreadable_lines, r.lines);
    }
    if (taken_up > 0) log::info("took up %zu unresolved alarm(s) from the journal", taken_up);
  }

  // The journal's first write failure raises journal_failed (the monitor's
  // own alarm, turbine_id 0), once.
  void check_journal() {
    if (journal_failed_raised_ || journal_.write_failures() == 0) return;
    journal_failed_raised_ = true;
    msg::Alarm a{};
    a.turbine_id = 0;
    a.kind = msg::AlarmKind::ALARM_JOURNAL_FAILED;
    a.alarm_id = next_alarm_id_++;
    a.severity = msg::AlarmSeverity::SEVERITY_CRITICAL;
    a.state = msg::AlarmState::ALARM_ACTIVE_UNACKED;
    a.value = static_cast<double>(journal_.write_failures());
    a.raised_wall_time_ns = wall_time_ns();
    a.message.assign("the alarm journal cannot be written: alarms are not kept on disk");
    journal_.push(a);
  }

  // Whether `name` is the controller in command of the turbine (any, until
  // the plant has said).
  static bool in_command(const WatchedTurbine& t, const msg::FixedString<15>& name) {
    return t.controller_name.empty() || t.controller_name == name;
  }

  // Raises value_invalid when there is a reason; true if there was.
  bool alarm_if_refused(WatchedTurbine& t, const char* reason) {
    if (reason == nullptr) return false;
    publish(t, t.monitor.note_invalid(reason, t.last_sim_time_s));
    return true;
  }

  // A truth is judged with the ControllerState of its own sample once that
  // has come, or without it when the join says the wait is over.
  void process_pending() {
    const Clock::time_point now = Clock::now();
    if (!state_writer_matched_at_ && states_.status().matched_writers > 0) {
      state_writer_matched_at_ = now;
      for (WatchedTurbine& t : turbines_) t.join.state_writer_matched(now);
    }
    for (WatchedTurbine& t : turbines_) {
      while (t.join.take_ready(now, joined_)) judge(t, joined_);
    }
  }

  void judge_oldest(WatchedTurbine& t) {
    if (t.join.take_oldest(joined_)) judge(t, joined_);
  }

  void judge_all_waiting(WatchedTurbine& t) {
    while (t.join.take_oldest(joined_)) judge(t, joined_);
  }

  void judge(WatchedTurbine& t, const monitor::JoinedSample& j) {
    publish(t, t.monitor.check_sample(j.truth.plant, j.controller));
    t.last_sim_time_s = j.truth.plant.time_s;
    t.loop = j.truth.loop;
    ++samples_;
  }

  void check_links_and_report() {
    const Clock::time_point now = Clock::now();
    const bus::ReaderStatus plant = measurements_.status(), controller = commands_.status();
    if (plant.alive_writers > 0) plant_seen_ = true;
    if (controller.alive_writers > 0) controller_seen_ = true;
    for (WatchedTurbine& t : turbines_) {
      monitor::StreamObservation o;
      o.deadline_s = std::chrono::duration<double>(stream_deadline_).count();
      o.since_measurement_s = std::chrono::duration<double>(now - t.last_measurement).count();
      o.since_command_s = std::chrono::duration<double>(now - t.last_command).count();
      o.command_seen = t.controller_seen;
      o.plant_writers_alive = plant.alive_writers;
      o.controller_writers_alive = controller.alive_writers;
      o.plant_ever_alive = plant_seen_;
      o.controller_ever_alive = controller_seen_;
      o.controller_changed = t.controller_changed;
      t.controller_changed = false;
      // The links are judged now: their transitions carry the time of the
      // latest truth heard, not of the last judged (which waits a sample).
      publish(t, t.monitor.check_streams(o, seconds_since(started_)), std::max(t.last_sim_time_s, t.heard_sim_time_s));
      publish_report(t);
    }
  }

  void acknowledge(const msg::AlarmAck& a) {
    const int kind = static_cast<int>(a.kind);
    if (kind < 0 || kind >= monitor::kAlarmKindCount) return;
    for (WatchedTurbine& t : turbines_) {
      if (t.turbine_id == a.turbine_id) publish(t, t.monitor.acknowledge(static_cast<AlarmKind>(kind), a.alarm_id, 0));
    }
  }

  void publish(WatchedTurbine& t, const monitor::AlarmEvents& events) { publish(t, events, t.last_sim_time_s); }

  // Journals and publishes each transition, at simulation time sim_time_s.
  void publish(WatchedTurbine& t, const monitor::AlarmEvents& events, double sim_time_s) {
    for (int i = 0; i < events.count; ++i) {
      const monitor::AlarmEvent& e = events.events[i];
      const int k = static_cast<int>(e.kind);
      const monitor::AlarmTracker& tracker = t.monitor.alarm(e.kind);
      if (e.transition.from == monitor::AlarmState::normal) {
        t.raised_sim_s[k] = sim_time_s;
        t.raised_wall_ns[k] = wall_time_ns();
        ++t.raised_count[k];
      }
      fill_alarm(t.turbine_id, e, tracker.rule().severity, t.raised_sim_s[k], sim_time_s, t.raised_wall_ns[k],
                 alarm_);
      if (e.kind == AlarmKind::value_invalid) alarm_.message.assign(t.monitor.invalid_reason());
      journal_.push(alarm_);
    }
  }

  void publish_report(WatchedTurbine& t) {
    fill_report(t.turbine_id, t.monitor, t.loop, report_);
    reports_.write(report_);
  }

  void write_run_report() {
    nlohmann::json turbines = nlohmann::json::array();
    for (const WatchedTurbine& t : turbines_) turbines.push_back(turbine_run_report(t.turbine_id, t.monitor, t.raised_count));
    const nlohmann::json report = {{"monitor", options_.name},
                                   {"vendor", bus::to_string(participant_->vendor())},
                                   {"wall_time_s", seconds_since(started_)},
                                   {"samples_checked", samples_},
                                   {"alarm_journal", options_.journal},
                                   {"alarm_transitions_journaled", journal_.written()},
                                   {"alarm_transitions_dropped", journal_.dropped()},
                                   {"alarm_journal_write_failures", journal_.write_failures()},
                                   {"turbines", turbines}};
    std::ofstream f(options_.report);
    f << report.dump(2) << "\n";
    if (!f.flush()) log::error("cannot write %s", options_.report.c_str());
    log::info("checked %llu samples of %zu turbine(s); report %s",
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
  std::vector<WatchedTurbine> turbines_;
  std::uint64_t next_alarm_id_ = 1;
  std::map<std::uint32_t, std::int64_t> judged_until_wall_ns_;  // from the journal, per turbine
  bool journal_failed_raised_ = false;
  std::uint64_t samples_ = 0;
  bool plant_seen_ = false, controller_seen_ = false;
  std::optional<Clock::time_point> state_writer_matched_at_;  // the first ControllerState writer's, ever
  monitor::JoinedSample joined_{};
  msg::MonitorReport report_{};
  Clock::time_point started_;
  msg::PlantTruth truth_{};
  bus::SampleInfo info_{};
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
  cmd->add_flag("--lockstep", o->lockstep,
                "The plant runs in lockstep: wait for each sample's ControllerState at the plant's pace, with no "
                "wall-clock limit (a real-time monitor judges a sample without it after 200 ms)");
  cmd->add_flag("!--no-recover", o->recover,
                "Start with no alarm: do not take up those the journal leaves active or unacknowledged");
  o->bus.add_to(*cmd);
  o->realtime.add_to(*cmd);
  cmd->callback([o, &exit_code] {
    o->realtime.apply();  // before the participant: its threads inherit it
    exit_code = MonitorService(*o).run();
  });
}

}  // namespace windpitch::services
