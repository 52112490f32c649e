// windpitch plant: the benchmark turbine(s) as a DDS participant.
//
// Each sample, for every turbine: publish Measurement and PlantTruth, take the
// PitchCommands that answer it, apply the one of the controller in command
// (plant::CommandArbiter: hot standby), step. Real time: paced by absolute deadlines
// on the monotonic clock (--speed scales them); commands are taken as they
// arrive, so that each one's round trip is measured then, and applied at the
// cycle's end (so a real-time run without late commands is the lockstep run).
// Lockstep: wait for the answer to every turbine's measurement before
// stepping, so the closed loop is deterministic and as fast as the round trip.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "../common/log.hpp"
#include "../common/allocation_watch.hpp"
#include "../common/bus_options.hpp"
#include "../common/realtime.hpp"
#include "../common/run_report.hpp"
#include "windpitch/messages/fault_messages.hpp"
#include "../common/per_turbine.hpp"
#include "../common/periodic.hpp"
#include "windpitch/messages/sample_validation.hpp"
#include "../common/seconds.hpp"
#include "../common/service_status.hpp"
#include "../common/shutdown.hpp"
#include "../common/subcommands.hpp"
#include "windpitch/messages/plant_messages.hpp"
#include "windpitch/config_path.hpp"
#include "windpitch/latency_histogram.hpp"
#include "windpitch/plant/command_arbiter.hpp"
#include "windpitch/plant/setup.hpp"
#include "windpitch/units.hpp"
#include <nlohmann/json.hpp>

namespace windpitch::services {
using messages::check_sample;
using messages::to_fault_kind;
using messages::to_fault;
using messages::fill_measurement;
using messages::CommandCounters;
using messages::fill_truth;
namespace {

using Clock = std::chrono::steady_clock;

struct PlantOptions {
  BusOptions bus;
  RealtimeOptions realtime;
  std::string scenario = "scenarios/fault_free.yaml";
  std::string name = "plant";
  std::uint32_t turbines = 1;
  std::uint32_t first_turbine_id = 1;
  std::int64_t seed = -1;            // noise seed of the first turbine; -1: the scenario's
  plant::ScenarioOverrides overrides;
  bool lockstep = false;
  bool await_controllers = false;    // real time: start when the controllers have matched
  double command_timeout_s = 1.0;    // lockstep: longest wait for an answer
  double speed = 1.0;                // real time: this many times faster
  double duration_s = 0;             // 0: the scenario's
  std::string report;                // the run report (JSON) written at the end; empty: none
  double wait_for_peers_s = 30.0;    // lockstep: how long to wait for a controller at start
  std::int32_t truth_readers = 0;    // lockstep: also wait for this many PlantTruth readers (a monitor)
  std::int32_t controllers = 1;      // lockstep: wait for this many PitchCommand writers (hot standby: 2)
  double failback_after_s = 1.0;     // a stronger controller takes command back after answering this long; 0: never
  double takeover_after_s = 0.03;    // another controller takes command after the owner is silent this long
  double failback_agreement_deg = 0.5;  // a returning controller's answers this close to the owner's; 0: any
};

// One turbine served by this process.
struct Served {
  std::uint32_t id;
  std::unique_ptr<plant::PlantRuntime> runtime;
  plant::CommandArbiter arbiter;
  CommandCounters counters;
  Clock::time_point measured_at;
  Clock::time_point measured_before;     // when the sample before was written (a late answer's latency)
  LatencyHistogram round_trip;           // of every command applied
  plant::MeasuredSignals last_measured;  // what was published for the present sample
  // The owner's answer came (lockstep waits for it); while no controller is
  // in command yet, the answers of all `controllers` (so that the strongest
  // is in command from the first sample on).
  bool answered(int controllers = 1) const {
    return arbiter.owner_answered() || (arbiter.owner() == 0 && arbiter.offers() >= std::max(1, controllers));
  }
};

class PlantService {
 public:
  explicit PlantService(const PlantOptions& o)
      : options_(o),
        scenario_(load(o)),
        // Batched (--batch-writes): each cycle's burst leaves in a few datagrams.
        participant_(bus::Participant::create(o.bus.participant(o.name))),
        measurements_(participant_->create_writer<msg::Measurement>()),
        truths_(participant_->create_writer<msg::PlantTruth>(truth_writer(o))),
        commands_(participant_->create_reader<msg::PitchCommand>()),
        faults_(participant_->create_reader<msg::FaultCommand>()),
        status_(*participant_, o.name, msg::ServiceRole::ROLE_PLANT, msg::ControlLaw::LAW_NONE),
        ranges_(turbine::physical_ranges(plant::turbine_constants(scenario_.turbine))) {
    const auto wind = plant::make_wind(scenario_, scenario_.turbine.turbine.sample_time_s);
    const std::uint64_t seed = o.seed >= 0 ? static_cast<std::uint64_t>(o.seed) : scenario_.noise_seed;
    const double dt = scenario_.turbine.turbine.sample_time_s;
    const plant::ArbiterRules rules{std::max(1, static_cast<int>(std::llround(o.takeover_after_s / dt))),
                                    static_cast<int>(std::llround(o.failback_after_s / dt)),
                                    deg_to_rad(o.failback_agreement_deg)};
    for (std::uint32_t i = 0; i < o.turbines; ++i) {
      served_.push_back({o.first_turbine_id + i, std::make_unique<plant::PlantRuntime>(scenario_, wind, seed + i),
                         plant::CommandArbiter(rules), {}, {}, {}, {}, {}});
    }
  }

  // Real time keeps at most 10,000 PlantTruth samples over all turbines
  // (per_turbine_history): ten seconds of a 200-turbine farm cost a
  // gigabyte and the loop's deadlines. Lockstep keeps the topic's whole
  // history, to which it paces itself.
  static bus::WriterOptions truth_writer(const PlantOptions& o) {
    bus::WriterOptions w;
    if (!o.lockstep) w.history_depth = per_turbine_history(o.turbines);
    return w;
  }

  static plant::Scenario load(const PlantOptions& o) {
    plant::Scenario s = plant::load_scenario(config_file(o.scenario));
    plant::apply_overrides(o.overrides, s);
    return s;
  }

  int run() {
    const double dt = scenario_.turbine.turbine.sample_time_s;
    const double duration = options_.duration_s > 0 ? options_.duration_s : scenario_.duration_s;
    const auto samples = static_cast<std::uint64_t>(std::llround(duration / dt));
    log::info("%s, noise set %d, %u turbine(s) from id %u, %.0f s, %s on %s domain %d",
                 scenario_.name.c_str(), scenario_.noise_set, options_.turbines, options_.first_turbine_id, duration,
                 options_.lockstep ? "lockstep" : "real time", bus::to_string(participant_->vendor()),
                 participant_->domain_id());
    if (options_.lockstep || options_.await_controllers) wait_for_controller();
    // Real time: a reliable reader matched an instant ago may still miss a
    // first write while discovery completes on its side.
    if (!options_.lockstep && options_.await_controllers) std::this_thread::sleep_for(std::chrono::milliseconds(300));
    PeriodicSchedule schedule(from_seconds(dt / options_.speed));  // from now: no catching up on the wait
    const Clock::time_point loop_started = Clock::now();
    std::uint64_t k = 0;
    AllocationWatch allocations;  // from the 200th sample on: none (tests/alloc)
    for (; k < samples && !stop_requested(); ++k) {
      if (k == 200) allocations.start(k);
      publish_sample();
      if (options_.lockstep) {
        // The first answer is the handshake: discovery may still be one-sided
        // for a moment after both ends match locally, so wait for it as long
        // as for the controller itself.
        // It is also when every controller matched is heard, so that the
        // strongest is in command from the first sample on.
        await_answers(k == 0 ? options_.wait_for_peers_s : options_.command_timeout_s, k == 0);
        // Paced to its truth readers too: a monitor that falls a history
        // (1000 samples) behind would lose samples, and lockstep is for runs
        // that must be exact. Every 250 samples, wait until they have them.
        if (options_.truth_readers > 0 && k % 250 == 249) {
          truths_.wait_for_acknowledgments(from_seconds(options_.command_timeout_s));
        }
      } else {
        take_commands_until_deadline(schedule);
      }
      apply_answers();
      take_fault_commands();
      for (Served& s : served_) s.runtime->step();
      status_.tick(k + 1, schedule.overruns(), served_.size());
    }
    allocations.report("windpitch plant", k);
    const double loop_s = std::chrono::duration<double>(Clock::now() - loop_started).count();
    log::info("%llu samples in %.3f s of loop (%.0f samples/s)",
                 static_cast<unsigned long long>(k), loop_s, static_cast<double>(k) / std::max(loop_s, 1e-9));
    report(k, schedule.overruns());
    if (!options_.report.empty()) write_report(k, schedule.overruns(), loop_s);
    // Let reliable readers (a monitor, a recorder) receive the last samples.
    measurements_.wait_for_acknowledgments(std::chrono::seconds(2));
    truths_.wait_for_acknowledgments(std::chrono::seconds(2));
    return 0;
  }

 private:
  void wait_for_controller() {
    const auto until = Clock::now() + from_seconds(options_.wait_for_peers_s);
    while (!stop_requested() && Clock::now() < until &&
           (commands_.status().matched_writers < options_.controllers ||
            measurements_.status().matched_readers < options_.controllers ||
            truths_.status().matched_readers < options_.truth_readers)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

  // Real time: takes commands as they arrive until the end of the cycle.
  // How late the loop wakes after each deadline is its jitter (bench jitter).
  void take_commands_until_deadline(PeriodicSchedule& schedule) {
    if (schedule.advance()) {
      auto now = Clock::now();
      for (; now < schedule.deadline(); now = Clock::now()) {
        take_commands();
        commands_.wait(schedule.deadline() - now);
      }
      wakeup_lateness_.add(std::chrono::duration<double>(now - schedule.deadline()).count());
    }
    take_commands();
  }

  // Every turbine's Measurement first, sent as one burst, then the truths.
  void publish_sample() {
    for (Served& s : served_) {
      s.last_measured = s.runtime->measure();
      fill_measurement(*s.runtime, s.last_measured, s.id, measurement_);
      s.arbiter.begin_sample();
      s.measured_before = s.measured_at;
      s.measured_at = Clock::now();
      measurements_.write(measurement_);
    }
    measurements_.flush();
    for (Served& s : served_) {
      fill_truth(*s.runtime, s.id, s.counters, truth_);
      truths_.write(truth_);
    }
    truths_.flush();
  }

  // Offers every command taken to its turbine's arbiter; true when each
  // turbine has the answer it waits for.
  bool take_commands() {
    while (commands_.take(command_, &info_)) {
      // The turbines served are numbered from the first: no search.
      const std::uint32_t index = command_.turbine_id - options_.first_turbine_id;
      if (command_.turbine_id < options_.first_turbine_id || index >= served_.size()) continue;
      Served& s = served_[index];
      // A refused command is no answer: a valid one may still come.
      if (!check_sample(command_, ranges_).ok()) {
        ++s.counters.invalid;  // never applied, not even clamped
        continue;
      }
      if (command_.measurement_sequence != s.runtime->sample()) {
        ++s.counters.late;  // answers an older sample: applied only for want of an answer to this one
        if (command_.measurement_sequence + 1 == s.runtime->sample()) {
          s.arbiter.offer_late(offer_of(command_, s.measured_before));
        } else {
          s.arbiter.heard(info_.writer);  // older still: not applied, but its writer is alive
        }
        continue;
      }
      s.arbiter.offer(offer_of(command_, s.measured_at));
    }
    const int controllers = commands_.status().matched_writers;
    for (const Served& s : served_) {
      if (!s.answered(controllers)) return false;
    }
    return true;
  }

  plant::CommandOffer offer_of(const msg::PitchCommand& c, Clock::time_point measured_at) const {
    plant::CommandOffer offer{info_.writer, c.ownership_strength, c.pitch_reference_rad,
                              std::chrono::duration<double>(Clock::now() - measured_at).count(), {}};
    const std::string_view name = c.controller_name.view();
    name.copy(offer.name.data(), std::min(name.size(), offer.name.size() - 1));
    return offer;
  }

  // Applies, for each turbine, the answer of the controller in command (or
  // its late answer to the sample before, when no answer to this one came).
  void apply_answers() {
    for (Served& s : served_) {
      const std::uint64_t owner = s.arbiter.owner();
      const plant::CommandOffer* chosen = s.arbiter.choose();
      const bool untimely = chosen == nullptr || s.arbiter.late_applied() != s.counters.late_applied;
      if (untimely && !s.counters.first_untimely_sample) s.counters.first_untimely_sample = s.runtime->sample();
      s.counters.late_applied = s.arbiter.late_applied();
      s.counters.stood_in = s.arbiter.stood_in();
      if (chosen == nullptr) continue;  // the runtime counts the sample as missed
      if (s.runtime->command(chosen->pitch_reference_rad) == plant::CommandVerdict::rejected) continue;
      s.counters.last_latency_s = chosen->latency_s;
      s.round_trip.add(chosen->latency_s);
      all_round_trips_.add(chosen->latency_s);
      // A pass over the histogram's buckets: ten times a second at 100 Hz is
      // fresh enough for PlantTruth, and costs nothing in a 200-turbine farm.
      if (s.round_trip.count() % 10 == 1) s.counters.round_trip = s.round_trip.percentiles();
      s.counters.controller_in_command.assign(chosen->name.data());
      s.counters.controller_changes = s.arbiter.changes();
      if (owner != 0 && owner != s.arbiter.owner()) {
        log::info("turbine %u: %s in command from t = %.2f s", s.id, chosen->name.data(),
                     s.runtime->time_s());
      }
    }
  }

  // Lockstep: waits for every turbine's answer. A measurement still
  // unanswered after 100 ms is written again (same sequence number): a
  // reliable reader that matched an instant after the first write (at start
  // up) would otherwise never see it. Controllers answer a repeat again
  // without stepping.
  void await_answers(double timeout_s, bool from_every_controller) {
    auto until = Clock::now() + from_seconds(timeout_s);
    auto resend_at = Clock::now() + std::chrono::milliseconds(100);
    bool offered = false;
    while (!take_commands()) {
      const auto now = Clock::now();
      // At the first sample, not every controller matched has answered (a
      // standby, or a writer that is no controller): 2 s more after the first
      // answer. Later the owner is waited for up to the command timeout: a
      // lockstep run is exact only if a standby never takes over by speed.
      if (from_every_controller && !offered &&
          std::any_of(served_.begin(), served_.end(), [](const Served& s) { return s.arbiter.offers() > 0; })) {
        offered = true;
        until = std::min(until, now + std::chrono::seconds(2));
      }
      if (now >= until || stop_requested()) return;  // counted as missed by the runtime
      if (now >= resend_at) {
        resend_unanswered();
        resend_at = now + std::chrono::milliseconds(100);
      }
      commands_.wait(std::min<Clock::duration>(until - now, std::chrono::milliseconds(20)));
    }
  }

  void resend_unanswered() {
    for (Served& s : served_) {
      if (s.answered()) continue;
      fill_measurement(*s.runtime, s.last_measured, s.id, measurement_);
      measurements_.write(measurement_);
    }
    measurements_.flush();
  }

  void take_fault_commands() {
    while (faults_.take(fault_)) {
      const SampleCheck check = check_sample(fault_);
      if (!check.ok()) {
        char why[96];
        const std::string_view from = fault_.issued_by.view();
        log::warn("fault command %llu from %.*s refused: %s",
                     static_cast<unsigned long long>(fault_.command_id), static_cast<int>(from.size()), from.data(),
                     check.describe(why, sizeof why));
        continue;
      }
      for (Served& s : served_) {
        if (fault_.turbine_id != 0 && fault_.turbine_id != s.id) continue;
        try {
          if (fault_.clear) {
            s.runtime->clear(to_fault_kind(fault_.kind), fault_.blade_mask);
          } else {
            s.runtime->inject(to_fault(fault_));
          }
          log::info("turbine %u: %s %s at t = %.2f s (command %llu from %s)", s.id,
                       fault_.clear ? "cleared" : "injected", msg::enum_name(fault_.kind), s.runtime->time_s(),
                       static_cast<unsigned long long>(fault_.command_id), fault_.issued_by.c_str());
        } catch (const std::invalid_argument& e) {
          log::warn("turbine %u: fault command %llu refused: %s", s.id,
                       static_cast<unsigned long long>(fault_.command_id), e.what());
        }
      }
    }
  }

  void report(std::uint64_t samples, std::uint64_t overruns) const {
    for (const Served& s : served_) {
      const auto& g = s.runtime->guard();
      const std::string first_untimely =
          s.counters.first_untimely_sample ? std::to_string(*s.counters.first_untimely_sample) : "none";
      log::info(
                   "turbine %u: %llu samples to t = %.2f s, mode %s; commands applied %llu, "
                   "clamped %llu, rejected %llu, late %llu, late applied %llu; samples without an answer %llu; "
                   "first sample not answered in time %s",
                   s.id, static_cast<unsigned long long>(samples), s.runtime->time_s(),
                   plant::to_string(s.runtime->mode()), static_cast<unsigned long long>(g.applied()),
                   static_cast<unsigned long long>(g.clamped()),
                   static_cast<unsigned long long>(g.rejected() + s.counters.invalid),
                   static_cast<unsigned long long>(s.counters.late),
                   static_cast<unsigned long long>(s.counters.late_applied),
                   static_cast<unsigned long long>(s.runtime->missed_samples()), first_untimely.c_str());
      const LatencyPercentiles r = s.round_trip.percentiles();
      log::info(
                   "turbine %u: round trip of %llu commands applied [us]: p50 %.1f, p90 %.1f, "
                   "p99 %.1f, p99.9 %.1f, max %.1f",
                   s.id, static_cast<unsigned long long>(r.count), r.p50_s * 1e6, r.p90_s * 1e6, r.p99_s * 1e6,
                   r.p999_s * 1e6, r.max_s * 1e6);
    }
    const LatencyPercentiles all = all_round_trips_.percentiles();
    const auto [late, unanswered] = late_and_unanswered();
    log::info(
                 "all %zu turbine(s): round trip of %llu commands applied [us]: p50 %.1f, p90 %.1f, "
                 "p99 %.1f, p99.9 %.1f, max %.1f; late %llu, samples without an answer %llu",
                 served_.size(), static_cast<unsigned long long>(all.count), all.p50_s * 1e6, all.p90_s * 1e6,
                 all.p99_s * 1e6, all.p999_s * 1e6, all.max_s * 1e6, static_cast<unsigned long long>(late),
                 static_cast<unsigned long long>(unanswered));
    if (!options_.lockstep) {
      const LatencyPercentiles w = wakeup_lateness_.percentiles();
      log::info(
                   "woke after %llu deadlines by [us]: p50 %.1f, p90 %.1f, p99 %.1f, p99.9 %.1f, "
                   "max %.1f",
                   static_cast<unsigned long long>(w.count), w.p50_s * 1e6, w.p90_s * 1e6, w.p99_s * 1e6,
                   w.p999_s * 1e6, w.max_s * 1e6);
      (overruns > 0 ? log::warn : log::info)("%llu deadline overrun(s)", static_cast<unsigned long long>(overruns));
    }
  }


  // Over every turbine served: the commands late, the samples without an answer.
  std::pair<std::uint64_t, std::uint64_t> late_and_unanswered() const {
    std::uint64_t late = 0, unanswered = 0;
    for (const Served& s : served_) {
      late += s.counters.late;
      unanswered += s.runtime->missed_samples();
    }
    return {late, unanswered};
  }

  // What the log's last lines say, as one JSON object for the programs that
  // watch the plant (windpitch bench, the tests): nothing parses log lines.
  void write_report(std::uint64_t samples, std::uint64_t overruns, double loop_s) const {
    nlohmann::json turbines = nlohmann::json::array();
    for (const Served& s : served_) {
      const auto& g = s.runtime->guard();
      turbines.push_back(
          {{"turbine_id", s.id}, {"samples", samples}, {"time_s", s.runtime->time_s()},
           {"mode", plant::to_string(s.runtime->mode())}, {"commands_applied", g.applied()},
           {"commands_clamped", g.clamped()}, {"commands_rejected", g.rejected() + s.counters.invalid},
           {"late", s.counters.late}, {"late_applied", s.counters.late_applied},
           {"samples_without_answer", s.runtime->missed_samples()},
           {"first_untimely_sample", s.counters.first_untimely_sample ? nlohmann::json(*s.counters.first_untimely_sample)
                                                                      : nlohmann::json()},
           {"round_trip_us", percentiles_us(s.round_trip.percentiles())}});
    }
    const auto [late, unanswered] = late_and_unanswered();
    nlohmann::json report{{"service", options_.name}, {"lockstep", options_.lockstep}, {"samples", samples},
                          {"loop_s", loop_s}, {"turbines", turbines},
                          {"all", {{"round_trip_us", percentiles_us(all_round_trips_.percentiles())},
                                   {"late", late}, {"samples_without_answer", unanswered}}}};
    if (!options_.lockstep) {
      report["wakeup_lateness_us"] = percentiles_us(wakeup_lateness_.percentiles());
      report["deadline_overruns"] = overruns;
    }
    services::write_run_report(options_.report, report);
  }

  PlantOptions options_;
  plant::Scenario scenario_;
  std::unique_ptr<bus::Participant> participant_;
  bus::Writer<msg::Measurement> measurements_;
  bus::Writer<msg::PlantTruth> truths_;
  bus::Reader<msg::PitchCommand> commands_;
  bus::Reader<msg::FaultCommand> faults_;
  StatusAnnouncer status_;
  turbine::PhysicalRanges ranges_;  // every PitchCommand is checked against them
  std::vector<Served> served_;
  LatencyHistogram all_round_trips_;  // of every turbine's commands applied
  LatencyHistogram wakeup_lateness_;  // real time: from each deadline to the loop's wake-up
  msg::Measurement measurement_{};
  msg::PlantTruth truth_{};
  msg::PitchCommand command_{};
  bus::SampleInfo info_{};
  msg::FaultCommand fault_{};
};

}  // namespace

void add_plant_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<PlantOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plant", "Simulate the 4.8 MW benchmark turbine(s): publish Measurement and PlantTruth, apply PitchCommand");
  cmd->add_option("--scenario", o->scenario, "Scenario file (a path, or relative to config/)")->capture_default_str();
  cmd->add_option("--turbines", o->turbines, "Number of turbines served by this process")
      ->check(CLI::Range(1u, 1000u))
      ->capture_default_str();
  cmd->add_option("--first-turbine-id", o->first_turbine_id, "turbine_id of the first turbine")->capture_default_str();
  cmd->add_option("--seed", o->seed, "Noise seed of the first turbine (+1 for each next one); default: the scenario's");
  cmd->add_option("--noise-set", o->overrides.noise_set, "Sensor noise of the paper's Table 4: 0 (none), 1, 2 or 3; default: "
                                               "the scenario's")
      ->check(CLI::Range(0, 3));
  cmd->add_option("--actuator-fault-model", o->overrides.actuator_fault_model,
                  "paper (eqs. 6, 49 as printed) or benchmark (the benchmark's blend); default: the scenario's")
      ->check(CLI::IsMember({"paper", "benchmark"}));
  cmd->add_flag("--lockstep", o->lockstep, "Wait for the answer to each measurement before stepping (deterministic)");
  cmd->add_flag("--await-controllers", o->await_controllers,
                "Real time: start when the controllers (--wait-for-controllers) have matched, waiting at most "
                "--wait-for-controller s");
  cmd->add_option("--command-timeout", o->command_timeout_s, "Lockstep: longest wait for an answer [s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--speed", o->speed, "Real time: run this many times faster than real time")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--duration", o->duration_s, "Simulated seconds to run (default: the scenario's)");
  cmd->add_option("--wait-for-controller", o->wait_for_peers_s,
                  "Lockstep (and --await-controllers): how long to wait for a controller [s]")
      ->capture_default_str();
  cmd->add_option("--wait-for-truth-readers", o->truth_readers,
                  "Lockstep: also wait for this many PlantTruth readers (monitors) before the first sample, "
                  "and pace the run to them")
      ->capture_default_str();
  cmd->add_option("--wait-for-controllers", o->controllers,
                  "Lockstep (and --await-controllers): wait for this many controllers before the first sample (hot standby: 2)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--failback-after", o->failback_after_s,
                  "Hot standby: a stronger controller takes command back after answering this long [s]; 0: never")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--failback-agreement", o->failback_agreement_deg,
                  "Hot standby: for --failback-after, each of the returning controller's answers within this of the "
                  "owner's [deg]; 0: any answer")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--takeover-after", o->takeover_after_s,
                  "Hot standby: another controller takes command once the owner has given no answer (timely or "
                  "late) this long [s]; its answers stand in until then")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--name", o->name, "Service name (unique on the domain)")->capture_default_str();
  cmd->add_option("--report", o->report,
                  "Write the run's figures (per turbine: commands, late, unanswered, round trip) here as JSON at the end");
  o->bus.add_to(*cmd);
  o->realtime.add_to(*cmd);
  o->bus.add_batch_writes_to(*cmd);
  cmd->callback([o, &exit_code] {
    o->realtime.apply();  // before the participant: its threads inherit it
    exit_code = PlantService(*o).run();
  });
}

}  // namespace windpitch::services
