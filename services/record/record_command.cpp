// windpitch record: a distributed run's signals on disk, as `windpitch sim`
// writes its own. Subscribes to PlantTruth and ControllerState, joins them
// sample by sample (turbine and sequence) and writes, per turbine,
// OUT/turbine_ID/timeseries.csv and summary.json in the sim's layout, so that
// --plot, tools/analysis and anything reading a sim run read this run too.
//
// What a recording cannot know: the law's alpha_1 at the true e1 (the
// theorem's e2) needs the law itself, so its column, and the summary's
// constraint_violation_samples, take the law's published alpha_1 (the sim's
// violation_samples_with_laws_alpha1).

#include <algorithm>
#include <chrono>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "../common/bus_options.hpp"
#include "../common/log.hpp"
#include "windpitch/messages/controller_messages.hpp"
#include "windpitch/messages/plant_messages.hpp"
#include "windpitch/messages/sample_validation.hpp"
#include "../common/shutdown.hpp"
#include "../common/subcommands.hpp"
#include "../common/plot_run.hpp"
#include "windpitch/study/run_files.hpp"
#include "windpitch/bus/participant.hpp"
#include "windpitch/config_path.hpp"
#include "windpitch/msg/enum_names.hpp"
#include "windpitch/power_metric.hpp"

namespace windpitch::services {
using study::write_timeseries_header;
using study::write_timeseries_row;
using study::run_summary_json;
using messages::check_sample;
using messages::controller_output_of;
using messages::plant_mode_of;
using messages::turbine_truth_of;
namespace {

using Clock = std::chrono::steady_clock;

struct RecordOptions {
  BusOptions bus;
  std::string out_dir;
  std::string turbine_file = "turbine/benchmark_4p8mw.yaml";
  double duration_s = 0;        // wall clock; 0: until the plant has gone (or Ctrl-C)
  double state_wait_s = 1.0;    // a truth without its ControllerState is written without it after this
  bool plot = false;
  study::RunLimits limits;
};

constexpr std::size_t kRing = 2048;  // samples of one turbine waiting for their other half (20 s at 100 Hz)
// The reference steps kept for the summary's median, reserved for a run of
// the paper's length (1000 s at 100 Hz); a longer recording grows them.
constexpr std::uint64_t kReservedSamples = 100000;



// The law's name as windpitch sim gives it ("mnacc" for LAW_MNACC).
std::string law_name(msg::ControlLaw law) {
  std::string name = msg::enum_name(law);
  if (name.rfind("LAW_", 0) == 0) name.erase(0, 4);
  for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return name;
}


// One turbine's recording: its samples joined in sequence order.
class TurbineRecording {
 public:
  TurbineRecording(std::uint32_t id, const std::string& dir, const RecordOptions& o, const plant::TurbineSetup& turbine)
      : id_(id), dir_(dir), turbine_(turbine), ring_(kRing),
        statistics_(o.limits, turbine::nominal_rotor_speed_rad_s(turbine.turbine.drivetrain, turbine.turbine.generator),
                    turbine.turbine.generator.rated_power_w, kReservedSamples) {
    std::filesystem::create_directories(dir_);
    csv_ = std::fopen((dir_ + "/timeseries.csv").c_str(), "w");
    if (csv_ == nullptr) throw std::runtime_error("cannot write " + dir_ + "/timeseries.csv");
    std::setvbuf(csv_, nullptr, _IOFBF, 1 << 16);
    write_timeseries_header(csv_);
  }
  TurbineRecording(const TurbineRecording&) = delete;
  TurbineRecording& operator=(const TurbineRecording&) = delete;
  ~TurbineRecording() {
    if (csv_ != nullptr) std::fclose(csv_);
  }

  void add_truth(const msg::PlantTruth& t, Clock::time_point now) {
    if (!started_) {
      next_ = t.sample_sequence;
      started_ = true;
    }
    if (t.sample_sequence < next_) return;  // a repeat, or one written without waiting
    while (t.sample_sequence >= next_ + kRing) write_next();  // full: the oldest goes without its state
    last_truth_ = std::max(last_truth_, t.sample_sequence + 1);
    Slot& s = ring_[t.sample_sequence % kRing];
    if (s.has_state && s.state.measurement_sequence != t.sample_sequence) s.has_state = false;
    s.truth = t;
    s.has_truth = true;
    s.came = now;
  }

  void add_state(const msg::ControllerState& c) {
    if (started_ && c.measurement_sequence < next_) return;
    if (started_ && c.measurement_sequence >= next_ + kRing) return;
    Slot& s = ring_[c.measurement_sequence % kRing];
    if (s.has_truth && s.truth.sample_sequence != c.measurement_sequence) return;
    s.state = c;
    s.has_state = true;
  }

  // Writes every sample that is complete, or whose state has waited long enough.
  void write_ready(Clock::time_point now, std::chrono::duration<double> state_wait, bool all) {
    while (started_) {
      const Slot& s = ring_[next_ % kRing];
      if (!s.has_truth || s.truth.sample_sequence != next_) {
        if (!all || next_ >= last_truth_) return;
        ++next_;  // a truth that never came (at the end only)
        continue;
      }
      const bool complete = s.has_state && s.state.measurement_sequence == next_;
      if (!complete && !all && now - s.came < state_wait) return;
      write_next();
    }
  }

  // summary.json; the turbine's sample count.
  std::uint64_t finish(const RecordOptions& o, const bus::Participant& p) {
    std::fflush(csv_);
    study::RunSummary s = statistics_.finish();
    nlohmann::json summary = run_summary_json(s, o.limits, turbine_);
    summary.update({{"turbine_id", id_}, {"law", law_}, {"recorded_from", {{"dds", bus::to_string(p.vendor())}, {"domain", p.domain_id()}}},
                    {"samples_without_controller_state", without_state_}, {"first_sequence", first_},
                    {"constraint_violation_samples_note",
                     "a recording takes the law's published alpha_1: the law's alpha_1 at the true e1 is not on the bus"}});
    std::ofstream(dir_ + "/summary.json") << summary.dump(2) << "\n";
    return s.samples;
  }

 private:
  struct Slot {
    bool has_truth = false, has_state = false;
    msg::PlantTruth truth{};
    msg::ControllerState state{};
    Clock::time_point came{};
  };

  void write_next() {
    Slot& s = ring_[next_ % kRing];
    const bool has_truth = s.has_truth && s.truth.sample_sequence == next_;
    if (has_truth) {
      const bool complete = s.has_state && s.state.measurement_sequence == next_;
      if (!complete) ++without_state_;
      if (written_ == 0) first_ = next_;
      if (complete && law_.empty()) law_ = law_name(s.state.law);
      const plant::TurbineTruth truth = turbine_truth_of(s.truth);
      const control::ControllerOutput out = controller_output_of(complete ? &s.state : nullptr);
      const double pm = power_metric_percent(truth.electrical_power_w, turbine_.turbine.generator.rated_power_w);
      const study::SampleRecord r{written_, truth.time_s, &truth, nullptr, &out, plant_mode_of(s.truth.mode), pm,
                                  out.signals.has_constraints ? out.signals.alpha1_rad_s2 : 0.0};
      write_timeseries_row(csv_, r);
      statistics_.add(r, complete, complete && s.state.law_status != msg::LawStatus::LAW_STATUS_OK);
      ++written_;
    }
    s.has_truth = s.has_state = false;
    ++next_;
  }

  std::uint32_t id_;
  std::string dir_;
  plant::TurbineSetup turbine_;
  std::vector<Slot> ring_;
  study::RunStatistics statistics_;
  std::FILE* csv_ = nullptr;
  bool started_ = false;
  std::uint64_t next_ = 0, last_truth_ = 0;  // the next sequence to write; past the latest truth taken
  std::uint64_t written_ = 0, without_state_ = 0, first_ = 0;
  std::string law_;
};

// OUT with strftime's %-fields of the start (UTC): a directory per start.
std::string out_dir_at_start(const std::string& pattern) {
  if (pattern.find('%') == std::string::npos) return pattern;
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char dir[4096];
  if (std::strftime(dir, sizeof dir, pattern.c_str(), &utc) == 0) throw CLI::ValidationError("--out", "too long: " + pattern);
  return dir;
}

// Every turbine's recording, made at its first truth; states that come
// before it wait for it.
class Recordings {
 public:
  Recordings(const RecordOptions& o, const plant::TurbineSetup& turbine) : options_(o), turbine_(turbine) {}

  void add_state(const msg::ControllerState& state) {
    if (auto t = turbines_.find(state.turbine_id); t != turbines_.end()) {
      t->second->add_state(state);
    } else if (early_states_[state.turbine_id].size() < kRing) {
      early_states_[state.turbine_id].push_back(state);
    }
  }
  void add_truth(const msg::PlantTruth& truth, Clock::time_point now) {
    TurbineRecording& t = turbine_of(truth.turbine_id);
    t.add_truth(truth, now);
    if (auto early = early_states_.find(truth.turbine_id); early != early_states_.end()) {
      for (const auto& s : early->second) t.add_state(s);
      early_states_.erase(early);
    }
  }
  // A state that came last, for a turbine already recorded.
  void add_last_state(const msg::ControllerState& state) {
    if (auto t = turbines_.find(state.turbine_id); t != turbines_.end()) t->second->add_state(state);
  }
  void write_ready(Clock::time_point now, bool at_end) {
    for (auto& [id, t] : turbines_) t->write_ready(now, std::chrono::duration<double>(options_.state_wait_s), at_end);
  }
  // Writes what is left and each turbine's summary; the samples written.
  std::uint64_t finish(bus::Participant& participant) {
    std::uint64_t samples = 0;
    for (auto& [id, t] : turbines_) {
      t->write_ready(Clock::now(), std::chrono::duration<double>(options_.state_wait_s), true);
      samples += t->finish(options_, participant);
    }
    return samples;
  }
  std::size_t size() const { return turbines_.size(); }
  int plot() const {
    int status = 0;
    for (const auto& [id, t] : turbines_) status |= plot_run(options_.out_dir + "/turbine_" + std::to_string(id), "");
    return status;
  }

 private:
  TurbineRecording& turbine_of(std::uint32_t id) {
    auto& t = turbines_[id];
    if (!t) {
      t = std::make_unique<TurbineRecording>(id, options_.out_dir + "/turbine_" + std::to_string(id), options_, turbine_);
      log::info("recording turbine %u", id);
    }
    return *t;
  }

  const RecordOptions& options_;
  const plant::TurbineSetup& turbine_;
  std::map<std::uint32_t, std::unique_ptr<TurbineRecording>> turbines_;
  std::map<std::uint32_t, std::vector<msg::ControllerState>> early_states_;  // before the turbine's first truth
};

int run(RecordOptions o) {
  o.out_dir = out_dir_at_start(o.out_dir);
  const plant::TurbineSetup turbine = plant::load_turbine(config_file(o.turbine_file));
  const turbine::PhysicalRanges ranges = turbine::physical_ranges(plant::turbine_constants(turbine));
  auto participant = bus::Participant::create(o.bus.participant("record"));
  auto truths = participant->create_reader<msg::PlantTruth>();
  auto states = participant->create_reader<msg::ControllerState>();
  std::filesystem::create_directories(o.out_dir);
  log::info("recording PlantTruth and ControllerState of %s domain %d into %s", bus::to_string(participant->vendor()),
            participant->domain_id(), o.out_dir.c_str());

  Recordings recordings(o, turbine);
  const Clock::time_point started = Clock::now();
  std::uint64_t refused = 0;
  bool plant_seen = false;
  msg::PlantTruth truth{};
  msg::ControllerState state{};
  char reason[160];
  const auto checked = [&](const auto& sample, const char* topic) {
    const SampleCheck c = check_sample(sample, ranges);
    if (!c.ok() && refused++ < 5) log::warn("%s refused: %s", topic, c.describe(reason, sizeof reason));
    return c.ok();
  };
  while (!stop_requested()) {
    const Clock::time_point now = Clock::now();
    if (o.duration_s > 0 && now - started > std::chrono::duration<double>(o.duration_s)) break;
    truths.wait(std::chrono::milliseconds(50));
    while (states.take(state)) {
      if (checked(state, "ControllerState")) recordings.add_state(state);
    }
    while (truths.take(truth)) {
      if (checked(truth, "PlantTruth")) recordings.add_truth(truth, now);
    }
    recordings.write_ready(now, false);
    const bus::ReaderStatus plant = truths.status();
    if (plant.alive_writers > 0) plant_seen = true;
    if (plant_seen && plant.matched_writers == 0) break;  // the plant has gone: its samples are all in
  }
  // What came last: the states of the last samples, then everything written.
  while (states.take(state)) {
    if (check_sample(state, ranges).ok()) recordings.add_last_state(state);
  }
  const std::uint64_t samples = recordings.finish(*participant);
  log::info("recorded %llu samples of %zu turbine(s) into %s%s", static_cast<unsigned long long>(samples),
            recordings.size(), o.out_dir.c_str(), refused > 0 ? " (samples refused: see above)" : "");
  return o.plot && recordings.plot() != 0 ? 1 : 0;
}

}  // namespace

void add_record_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<RecordOptions>();
  CLI::App* cmd = app.add_subcommand(
      "record", "Record a distributed run (PlantTruth, ControllerState) as windpitch sim writes its own, per turbine");
  cmd->add_option("--out", o->out_dir,
                  "Write OUT/turbine_ID/timeseries.csv and summary.json; %-fields are strftime's of the start, UTC "
                  "(a directory per start: --out recordings/%Y%m%dT%H%M%SZ)")
      ->required();
  cmd->add_option("--turbine-file", o->turbine_file, "The turbine's file (its rated power for PM, its limits)")
      ->capture_default_str();
  cmd->add_option("--duration", o->duration_s, "Wall-clock seconds to record (0: until the plant has gone)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--state-wait", o->state_wait_s,
                  "How long a sample waits for its ControllerState before it is written without it [s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--pm-from", o->limits.pm_statistics_from_s,
                  "PM statistics of the summary from this time on [s] (default: the whole run)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--plot", o->plot, "Also draw the paper's figures for each turbine");
  o->bus.add_to(*cmd);
  cmd->callback([o, &exit_code] { exit_code = run(*o); });
}

}  // namespace windpitch::services
