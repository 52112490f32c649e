// windpitch controller: a pitch law as a DDS participant. Each Measurement is
// answered with a PitchCommand (and a ControllerState with the law's signals)
// for the same turbine and sample. One law instance per turbine key, made
// when the turbine is first heard of; nothing allocates per sample after that.
//
// Every Measurement is checked before the law sees it (docs/reliability.md):
// its values against the turbine's physical ranges, its writer (one plant per
// turbine is followed; another writer of the same key is not) and its
// sequence number (forward only). A rejected sample of the followed plant is
// answered with the last output, held (control::GuardedLaw); any rejection is
// counted and named in the ControllerState, which the monitor alarms.

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../common/log.hpp"
#include "../common/allocation_watch.hpp"
#include "../common/bus_options.hpp"
#include "../common/realtime.hpp"
#include "../common/run_report.hpp"
#include "../common/per_turbine.hpp"
#include "../common/seconds.hpp"
#include "../common/service_status.hpp"
#include "../common/shutdown.hpp"
#include "../common/subcommands.hpp"
#include "windpitch/messages/sample_validation.hpp"
#include "windpitch/messages/controller_messages.hpp"
#include "windpitch/config_path.hpp"
#include "windpitch/latency_histogram.hpp"
#include "windpitch/control/guarded_law.hpp"
#include "windpitch/control/law_config.hpp"
#include "windpitch/plant/setup.hpp"

namespace windpitch::services {
using messages::check_sample;
using messages::to_msg;
using messages::fill_state;
namespace {

using Clock = std::chrono::steady_clock;

struct ControllerOptions {
  BusOptions bus;
  RealtimeOptions realtime;
  std::string law = "mnacc";
  std::string law_config;
  std::string turbine = "turbine/benchmark_4p8mw.yaml";
  std::string name = "controller";
  std::string report;  // the run report (JSON) written at the end; empty: none
  std::int32_t strength = 100;      // hot standby: the plant follows the strongest controller in command
  std::uint32_t max_turbines = 64;  // law instances made at most (each made once)
  // Turbines first_turbine_id .. + turbines - 1 get their law instance at
  // start instead of at their first sample: a farm's first cycle is then
  // answered in time (a hundred laws made in it are not).
  std::uint32_t turbines = 0;
  std::uint32_t first_turbine_id = 1;
  double duration_s = 0;            // wall time to run; 0: until stopped
  // Offer commands (create the PitchCommand writer a plant waits for) only
  // once this many ControllerState readers (monitors) are matched, waiting
  // at most wait_for_peers_s: a lockstep plant starts when it sees a
  // controller and then runs as fast as the answers, and a monitor that
  // matched the controller after the plant's start would judge the first
  // samples without the states of theirs.
  std::int32_t state_readers = 0;
  double wait_for_peers_s = 30.0;
};

msg::ControlLaw law_id(const std::string& law) {
  if (law == "mnacc") return msg::ControlLaw::LAW_MNACC;
  if (law == "mnacc_as_printed") return msg::ControlLaw::LAW_MNACC_AS_PRINTED;
  if (law == "pi") return msg::ControlLaw::LAW_PI;
  return msg::ControlLaw::LAW_GSPI;
}

struct Instance {
  Instance(std::uint32_t id, std::unique_ptr<control::PitchLaw> l, const turbine::PhysicalRanges& ranges,
           double sample_time_s)
      : turbine_id(id), law(std::move(l)), guard(*law, ranges, sample_time_s), plant(kFollowedPlantSilence) {}
  std::uint32_t turbine_id;
  std::unique_ptr<control::PitchLaw> law;  // on the heap: the guard refers to it
  control::GuardedLaw guard;
  WriterFollower plant;                    // the Measurement writer followed
  SequenceTracker sequence;                // of the followed writer's samples
  msg::PitchCommand last_command{};
  bool answered_last = false;              // last_command answers the latest sample
  std::uint64_t rejected = 0;              // Measurements refused, for any reason
  char last_rejection[112] = "";
};

class ControllerService {
 public:
  explicit ControllerService(const ControllerOptions& o)
      : options_(o),
        turbine_(plant::turbine_constants(plant::load_turbine(config_file(o.turbine)))),
        ranges_(turbine::physical_ranges(turbine_)),
        law_file_(config_file(o.law_config.empty() ? control::default_law_file(o.law) : o.law_config)),
        // Batched (--batch-writes): the answers to a burst leave together.
        participant_(bus::Participant::create(o.bus.participant(o.name))),
        measurements_(participant_->create_reader<msg::Measurement>()),
        states_(participant_->create_writer<msg::ControllerState>(state_writer(o))),
        status_(*participant_, o.name, msg::ServiceRole::ROLE_CONTROLLER, law_id(o.law)) {
    make_law_ = control::law_factory(o.law, law_file_, turbine_);  // fails at start, not at the first sample
    instances_.reserve(o.max_turbines);
    for (std::uint32_t i = 0; i < o.turbines; ++i) instance_for(o.first_turbine_id + i);
    command_.law = state_.law = law_id(o.law);
    command_.vendor = state_.vendor = to_msg(participant_->vendor());
    command_.controller_name.assign(o.name);
    command_.ownership_strength = state_.ownership_strength = o.strength;
    state_.controller_name.assign(o.name);
  }

  // At most 10,000 ControllerState samples over the turbines it may serve,
  // as the plant's PlantTruth in real time; the topic's whole history when
  // monitors are waited for (lockstep runs, paced by the plant).
  static bus::WriterOptions state_writer(const ControllerOptions& o) {
    bus::WriterOptions w;
    if (o.state_readers == 0) w.history_depth = per_turbine_history(o.max_turbines);
    return w;
  }

  int run() {
    log::info("law %s (%s), strength %d, on %s domain %d", options_.law.c_str(),
                 law_file_.c_str(), options_.strength, bus::to_string(participant_->vendor()),
                 participant_->domain_id());
    const auto until = Clock::now() + from_seconds(options_.duration_s);
    if (options_.state_readers > 0 &&
        !states_.wait_for_readers(options_.state_readers, from_seconds(options_.wait_for_peers_s))) {
      log::warn("fewer than %d ControllerState reader(s) after %.0f s; answering",
                   options_.state_readers, options_.wait_for_peers_s);
    }
    commands_.emplace(participant_->create_writer<msg::PitchCommand>());
    bool watching = false;
    AllocationWatch allocations;  // from the 200th answer on: none (tests/alloc)
    while (!stop_requested() && (options_.duration_s <= 0 || Clock::now() < until)) {
      if (answered_ >= 200 && !watching) {
        allocations.start(answered_);
        watching = true;
      }
      status_.tick(answered_, 0, instances_.size());
      if (!measurements_.wait(std::chrono::milliseconds(100))) continue;
      while (measurements_.take(measurement_, &info_)) answer(measurement_, info_);
      commands_->flush();
      states_.flush();
      pace_to_state_readers();
    }
    allocations.report("windpitch controller", answered_);
    commands_->wait_for_acknowledgments(std::chrono::seconds(2));
    states_.wait_for_acknowledgments(std::chrono::seconds(2));
    log::info("answered %llu measurements of %zu turbine(s)",
                 static_cast<unsigned long long>(answered_), instances_.size());
    const LatencyPercentiles c = compute_time_.percentiles();
    log::info("compute time of %llu steps [us]: p50 %.2f, p99 %.2f, max %.2f",
                 static_cast<unsigned long long>(c.count), c.p50_s * 1e6, c.p99_s * 1e6, c.max_s * 1e6);
    if (!options_.report.empty()) {
      write_run_report(options_.report, {{"service", options_.name}, {"law", options_.law}, {"answered", answered_},
                                         {"turbines", instances_.size()}, {"compute_us", percentiles_us(c)}});
    }
    return 0;
  }

 private:
  // Lockstep (monitors waited for): every kPacingSamples answers, wait until
  // the monitors have every state sent, as the plant waits for its truth
  // readers. A lockstep monitor waits for each state at the plant's pace
  // (monitor::Pacing::plant); this bounds how far behind the states can be.
  void pace_to_state_readers() {
    constexpr std::uint64_t kPacingSamples = 250;
    if (options_.state_readers == 0 || answered_ < paced_at_ + kPacingSamples) return;
    paced_at_ = answered_;
    states_.wait_for_acknowledgments(std::chrono::seconds(1));
  }

  Instance* instance_for(std::uint32_t turbine_id) {
    return entry_of_turbine(instances_, options_.max_turbines, turbine_id, [&] {
      log::info("serving turbine %u", turbine_id);
      return Instance(turbine_id, make_law_(), ranges_, turbine_.sample_time_s);
    });
  }

  // Counts a refused Measurement and keeps why, for the ControllerState.
  static void refuse(Instance& in, const char* what, const SampleCheck& check) {
    ++in.rejected;
    char reason[96];
    std::snprintf(in.last_rejection, sizeof in.last_rejection, "%s%s", what, check.describe(reason, sizeof reason));
  }

  void answer(const msg::Measurement& m, const bus::SampleInfo& info) {
    Instance* in = instance_for(m.turbine_id);
    if (in == nullptr) return;
    const auto now = Clock::now();
    // The whole sample, wind included, with the field named for the alarm;
    // GuardedLaw checks the law's inputs again, as it must for any caller
    // (the in-process loop has no Measurement): a dozen comparisons.
    SampleCheck check = check_sample(m, ranges_);
    if (!in->plant.follows(info.writer, now)) {
      // Another writer of this turbine's Measurements: never answered, never
      // stepped; counted and named in the next ControllerState.
      refuse(*in, check.ok() ? "from a writer that is not the turbine's plant" : "from another writer: ", check);
      return;
    }
    if (check.ok() && in->plant.observe(info.writer, now) == FollowVerdict::adopted) {
      in->sequence.reset();  // a new plant (or a restarted one) numbers from its own start
      in->guard.restart();
      in->answered_last = false;
    }
    if (check.ok()) {
      const SequenceVerdict order = in->sequence.observe(m.sample_sequence);
      // A repeat of the last measurement (a lockstep plant that did not hear
      // the answer) is answered again without stepping the law.
      if (order == SequenceVerdict::repeat) {
        if (in->answered_last) commands_->write(in->last_command);
        return;
      }
      check.require(order != SequenceVerdict::backwards, "sample_sequence went backwards")
          .require(order != SequenceVerdict::unconfirmed_jump,
                   "sample_sequence jumped far forward (held until the next sample continues from it)");
    }
    const auto started = Clock::now();
    if (check.ok()) {
      in->guard.step({m.sim_time_s, m.rotor_speed_rad_s, m.generator_speed_rad_s, m.pitch_rad, m.generator_torque_nm,
                      m.electrical_power_w, true, m.pitch_reference_applied_rad, m.wind_speed_m_s});
    } else {
      refuse(*in, "", check);
      in->guard.reject(in->last_rejection, m.sim_time_s);
    }
    if (in->guard.status() == control::LawStatus::held_law_failed) refuse(*in, in->guard.last_rejection(), {});
    const auto compute_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - started).count();
    compute_time_.add(static_cast<double>(compute_ns) * 1e-9);

    in->answered_last = in->guard.answer();
    if (in->answered_last) {
      command_.turbine_id = m.turbine_id;
      command_.measurement_sequence = m.sample_sequence;
      command_.sim_time_s = m.sim_time_s;
      command_.pitch_reference_rad = in->guard.output().pitch_reference_rad;
      commands_->write(command_);
      in->last_command = command_;
      ++answered_;
    }
    publish_state(*in, m, compute_ns);
  }

  void publish_state(const Instance& in, const msg::Measurement& m, std::int64_t compute_ns) {
    fill_state(m, in.guard.output(), compute_ns, state_);
    state_.law_status = to_msg(in.guard.status());
    state_.inputs_rejected = in.rejected;
    state_.last_rejection.assign(in.last_rejection);
    states_.write(state_);
  }

  ControllerOptions options_;
  turbine::TurbineConstants turbine_;  // what the laws are told of the turbine
  turbine::PhysicalRanges ranges_;     // every Measurement is checked against them
  std::string law_file_;
  control::LawFactory make_law_;  // the law file read once, for every turbine's instance
  std::unique_ptr<bus::Participant> participant_;
  bus::Reader<msg::Measurement> measurements_;
  std::optional<bus::Writer<msg::PitchCommand>> commands_;  // from run() on
  bus::Writer<msg::ControllerState> states_;
  StatusAnnouncer status_;
  std::vector<Instance> instances_;
  msg::Measurement measurement_{};
  bus::SampleInfo info_{};
  msg::PitchCommand command_{};
  msg::ControllerState state_{};
  std::uint64_t answered_ = 0;
  std::uint64_t paced_at_ = 0;     // answers when the state readers last had every state
  LatencyHistogram compute_time_;  // of the guarded law's steps [s]
};

}  // namespace

void add_controller_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ControllerOptions>();
  CLI::App* cmd = app.add_subcommand("controller", "Answer every Measurement with a PitchCommand from a pitch law");
  cmd->add_option("--law", o->law, "Pitch law")
      ->check(CLI::IsMember(control::law_names()))
      ->capture_default_str();
  cmd->add_option("--law-config", o->law_config, "The law's parameter file (default: controller/LAW.yaml)");
  cmd->add_option("--turbine", o->turbine, "Turbine file the law's plant constants come from")->capture_default_str();
  cmd->add_option("--max-turbines", o->max_turbines, "Most turbines served (a law instance each)")->capture_default_str();
  cmd->add_option("--turbines", o->turbines,
                  "Make the laws of this many turbines at start, from --first-turbine-id on (others at their first "
                  "sample)")
      ->capture_default_str();
  cmd->add_option("--first-turbine-id", o->first_turbine_id, "The first of --turbines")->capture_default_str();
  cmd->add_option("--duration", o->duration_s, "Wall-clock seconds to run (0: until Ctrl-C)");
  cmd->add_option("--name", o->name, "Service name (unique on the domain)")->capture_default_str();
  cmd->add_option("--report", o->report, "Write the run's figures (answers, the law's compute time) here as JSON at the end");
  cmd->add_option("--strength", o->strength,
                  "Hot standby: ownership strength; the plant applies the strongest controller that answers")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--wait-for-state-readers", o->state_readers,
                  "Offer commands only once this many ControllerState readers (monitors) are matched (lockstep runs)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--wait-for-peers", o->wait_for_peers_s, "How long to wait for them [s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  o->bus.add_to(*cmd);
  o->realtime.add_to(*cmd);
  o->bus.add_batch_writes_to(*cmd);
  cmd->callback([o, &exit_code] {
    if (o->turbines > o->max_turbines) {
      throw CLI::ValidationError("--turbines", std::to_string(o->turbines) + " is more than --max-turbines " +
                                                   std::to_string(o->max_turbines));
    }
    o->realtime.apply();  // before the participant: its threads inherit it
    exit_code = ControllerService(*o).run();
  });
}

}  // namespace windpitch::services
