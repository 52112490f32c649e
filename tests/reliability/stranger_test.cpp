// A stranger on the bus, in its own process (this test), sends what a broken
// or hostile participant would: Measurements, PlantTruths and
// ControllerStates whose values are NaN, infinite or 1e300 or whose sequence
// numbers go backwards or jump far forward, and PitchCommands that are no
// pitch. The loop (plant, controller and monitor, each its own process and
// participant, in lockstep) uses none of it: every sample's true state equals
// the in-process closed loop's bit for bit, the monitor's PM statistics are
// the in-process ones, and the monitor raises value_invalid, naming what was
// refused, for the controller's, the plant's and its own refusals.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "../common/child_process.hpp"
#include "../common/plausible_measurement.hpp"
#include "common/test_domains.hpp"
#include "windpitch/bus/participant.hpp"
#include "windpitch/control/law_config.hpp"
#include "windpitch/study/closed_loop.hpp"

namespace {

using namespace windpitch;
using namespace std::chrono_literals;

constexpr std::uint64_t kSamples = 6000;  // 60 s of the single-fault scenario
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

using State = std::array<double, 6>;
State state_of(const plant::TurbineTruth& t) {
  return {t.drivetrain.rotor_speed_rad_s, t.drivetrain.generator_speed_rad_s, t.blades[0].pitch_rad,
          t.generator_torque_nm,          t.electrical_power_w,             t.pitch_reference_rad[0]};
}
State state_of(const msg::PlantTruth& t) {
  return {t.rotor_speed_rad_s,   t.generator_speed_rad_s, t.pitch_rad[0],
          t.generator_torque_nm, t.electrical_power_w,    t.pitch_reference_applied_rad[0]};
}

struct InProcess {
  std::vector<State> states;
  study::RunSummary summary;
};

InProcess in_process() {
  const plant::Scenario s = plant::load_scenario(WINDPITCH_CONFIG_DIR "/scenarios/single_fault.yaml");
  plant::PlantRuntime p(s, plant::make_wind(s, 0.01), s.noise_seed);
  auto law = control::make_law("mnacc", WINDPITCH_CONFIG_DIR "/controller/mnacc.yaml", plant::turbine_constants(s.turbine));
  InProcess out;
  out.summary = study::run_closed_loop(p, *law, kSamples, {1.736, 10.0},
                                       [&](const study::SampleRecord& x) { out.states.push_back(state_of(*x.truth)); });
  return out;
}

// What the stranger sends, in turn, on every tenth sample of the plant.
class Stranger {
 public:
  explicit Stranger(bus::Participant& p)
      : measurements_(p.create_writer<msg::Measurement>()),
        truths_(p.create_writer<msg::PlantTruth>()),
        states_(p.create_writer<msg::ControllerState>()),
        commands_(p.create_writer<msg::PitchCommand>()) {}

  // One bad sample about the plant's present sample `k`.
  void send(std::uint64_t k) {
    msg::Measurement m = test::plausible_measurement(1, k);
    msg::PlantTruth t{};
    t.turbine_id = 1;
    t.sample_sequence = k;
    t.sim_time_s = static_cast<double>(k) * 0.01;
    msg::ControllerState s{};
    s.turbine_id = 1;
    s.measurement_sequence = k;
    s.controller_name.assign("stranger");
    msg::PitchCommand c{};
    c.turbine_id = 1;
    c.measurement_sequence = k;
    switch (turn_++ % 10) {
      case 0: m.rotor_speed_rad_s = m.generator_speed_rad_s = kNaN; m.pitch_rad = {kNaN, kNaN, kNaN}; break;
      case 1: m.generator_torque_nm = kInf; break;
      case 2: m.electrical_power_w = 1e300; break;
      case 3: m.sample_sequence = 0; break;           // backwards
      case 4: m.sample_sequence = k + 1000000; break;  // far forward
      case 5: t.rotor_speed_rad_s = kNaN; break;
      case 6: t = {}; t.turbine_id = 1; t.rotor_speed_rad_s = 1.7; t.pitch_effectiveness = {1, 1, 1};
              t.aero_torque_scale = t.drivetrain_efficiency = 1; break;  // plausible, from another writer
      case 7: s.has_constraints = true; s.e1_upper_rad_s = kNaN; break;
      case 8: c.pitch_reference_rad = {1e300, 1e300, 1e300}; break;
      case 9: c.pitch_reference_rad = {kNaN, 0, 0}; break;
    }
    const int kind = (turn_ - 1) % 10;
    if (kind <= 4) measurements_.write(m);
    if (kind == 5 || kind == 6) { truths_.write(t); ++truths_sent; }
    if (kind == 7) { states_.write(s); ++states_sent; }
    if (kind >= 8) commands_.write(c);
  }
  int truths_sent = 0, states_sent = 0;

 private:
  bus::Writer<msg::Measurement> measurements_;
  bus::Writer<msg::PlantTruth> truths_;
  bus::Writer<msg::ControllerState> states_;
  bus::Writer<msg::PitchCommand> commands_;
  int turn_ = 0;
};

using Vendors = std::tuple<bus::Vendor, bus::Vendor>;  // plant and monitor; controller and stranger: the other
class AStranger : public ::testing::TestWithParam<Vendors> {};

TEST_P(AStranger, NeverChangesTheLoopAndIsAlarmed) {
  const auto [plant_vendor, controller_vendor] = GetParam();
  const int domain = test::take_domain();
  const std::string dir = ::testing::TempDir() + "/stranger_" + std::to_string(domain);
  std::filesystem::remove_all(dir);  // no journal of an earlier run for the monitor to take up
  std::filesystem::create_directories(dir);
  const InProcess expected = in_process();
  ASSERT_EQ(expected.summary.samples, kSamples);

  auto participant = bus::Participant::create({controller_vendor, domain, "stranger", {}});
  auto truths = participant->create_reader<msg::PlantTruth>();
  auto states = participant->create_reader<msg::ControllerState>();
  std::optional<Stranger> stranger;  // made after the first sample: the plant waits for every writer's answer to it
  const std::string d = std::to_string(domain);
  test::ChildProcess controller({WINDPITCH_PATH, "controller", "--law", "mnacc", "--duration", "200",
                                 "--wait-for-state-readers", "1", "--dds", bus::to_string(controller_vendor),
                                 "--domain", d});
  test::ChildProcess monitor({WINDPITCH_PATH, "monitor", "--lockstep", "--wait-for-state-writers", "1", "--dds",
                              bus::to_string(plant_vendor), "--domain", d, "--journal", dir + "/alarms.jsonl",
                              "--report", dir + "/report.json"});
  test::ChildProcess plant({WINDPITCH_PATH, "plant", "--lockstep", "--wait-for-truth-readers", "2", "--scenario",
                            "scenarios/single_fault.yaml", "--duration", "60", "--dds", bus::to_string(plant_vendor),
                            "--domain", d});

  std::vector<State> over_dds(kSamples);
  std::vector<bool> seen(kSamples, false);
  std::uint64_t received = 0, plant_writer = 0, next_bad = 1000;  // discovery of the stranger's writers first
  msg::PlantTruth t{}, last{};
  msg::ControllerState s{}, last_state{};
  bus::SampleInfo info;
  const auto until = std::chrono::steady_clock::now() + 200s;
  while (received < kSamples && std::chrono::steady_clock::now() < until) {
    truths.wait(20ms);
    while (truths.take(t, &info)) {
      if (plant_writer == 0) {
        plant_writer = info.writer;  // the plant's, heard before the stranger speaks
        stranger.emplace(*participant);
      }
      if (info.writer != plant_writer || t.sample_sequence >= kSamples || seen[t.sample_sequence]) continue;
      seen[t.sample_sequence] = true;
      last = t;
      over_dds[t.sample_sequence] = state_of(t);
      ++received;
      if (t.sample_sequence >= next_bad) {
        stranger->send(t.sample_sequence + 1);  // about the sample being answered now
        next_bad = t.sample_sequence + 10;
      }
    }
    while (states.take(s)) {
      if (s.controller_name.view() == "controller") last_state = s;
    }
  }
  EXPECT_EQ(plant.wait(30s), 0);
  ASSERT_EQ(received, kSamples) << "PlantTruth samples were lost";
  for (std::uint64_t k = 0; k < kSamples; ++k) {
    ASSERT_EQ(over_dds[k], expected.states[k]) << "sample " << k << ": the stranger changed the loop";
  }
  while (states.take(s)) {
    if (s.controller_name.view() == "controller") last_state = s;
  }
  // The controller refused the stranger's Measurements it took, and said why.
  EXPECT_GE(last_state.inputs_rejected, 10u);
  EXPECT_FALSE(last_state.last_rejection.empty());
  // The last truth (published before its own answer): every sample before
  // it answered once by the controller, and the stranger's commands refused.
  EXPECT_EQ(last.commands_applied + last.commands_clamped, kSamples - 1);
  EXPECT_GE(last.commands_rejected, 1u);

  monitor.terminate();
  ASSERT_EQ(monitor.wait(10s), 0);
  const nlohmann::json report = nlohmann::json::parse(std::ifstream(dir + "/report.json"));
  const nlohmann::json& turbine = report.at("turbines").at(0);
  EXPECT_EQ(turbine.at("samples").get<std::uint64_t>(), kSamples);
  EXPECT_EQ(turbine.at("pm_percent").at("max").get<double>(), expected.summary.pm_max_percent);
  EXPECT_EQ(turbine.at("pm_percent").at("min").get<double>(), expected.summary.pm_min_percent);
  // Every bad truth and state (reliable, deep histories: none is replaced) was refused.
  ASSERT_TRUE(stranger.has_value());
  EXPECT_GE(turbine.at("invalid_inputs").get<int>(), stranger->truths_sent + stranger->states_sent);
  std::set<std::string> said;
  std::ifstream journal(dir + "/alarms.jsonl");
  for (std::string line; std::getline(journal, line);) {
    const nlohmann::json a = nlohmann::json::parse(line);
    if (a.at("kind") == "ALARM_VALUE_INVALID") said.insert(a.at("message").get<std::string>());
  }
  const auto said_that = [&](const std::string& part) {
    for (const std::string& m : said) {
      if (m.find(part) != std::string::npos) return true;
    }
    return false;
  };
  EXPECT_TRUE(said_that("controller refused Measurement")) << "the controller's refusals were not alarmed";
  EXPECT_TRUE(said_that("PlantTruth: rotor_speed_rad_s = nan")) << "the monitor's own refusal was not alarmed";
  EXPECT_TRUE(said_that("PlantTruth from a writer that is not the turbine's plant"));
  EXPECT_TRUE(said_that("ControllerState: e1_upper_rad_s = nan"));
  EXPECT_TRUE(said_that("the plant refused")) << "the plant's refusals were not alarmed";
}

// Hot standby in lockstep: a primary (MNACC, strength 100) and a weaker
// standby that runs another law (PI, strength 50, the other vendor) answer
// every sample. Not one of the standby's commands is applied: the loop equals
// the in-process MNACC loop bit for bit (one PI command would change it), the
// plant never changed controller, and the monitor judged the primary's states.
TEST(AWeakerStandby, NeverHasACommandApplied) {
  const int domain = test::take_domain();
  const std::string dir = ::testing::TempDir() + "/standby_lockstep";
  std::filesystem::remove_all(dir);  // no journal of an earlier run for the monitor to take up
  std::filesystem::create_directories(dir);
  const InProcess expected = in_process();
  auto participant = bus::Participant::create({bus::Vendor::cyclonedds, domain, "standby_test", {}});
  auto truths = participant->create_reader<msg::PlantTruth>();
  const std::string d = std::to_string(domain);
  test::ChildProcess primary({WINDPITCH_PATH, "controller", "--law", "mnacc", "--name", "primary", "--strength", "100",
                              "--duration", "200", "--wait-for-state-readers", "1", "--dds", "fastdds", "--domain", d});
  test::ChildProcess standby({WINDPITCH_PATH, "controller", "--law", "pi", "--name", "standby", "--strength", "50",
                              "--duration", "200", "--wait-for-state-readers", "1", "--dds", "cyclonedds", "--domain",
                              d});
  test::ChildProcess monitor({WINDPITCH_PATH, "monitor", "--lockstep", "--wait-for-state-writers", "2", "--dds", "fastdds",
                              "--domain", d, "--journal", dir + "/alarms.jsonl", "--report", dir + "/report.json"});
  // Both controllers matched before the first sample: the plant waits for
  // two PitchCommand writers' answers to it.
  ASSERT_TRUE(participant->create_reader<msg::PitchCommand>().wait_for_writers(2, 30s));
  test::ChildProcess plant({WINDPITCH_PATH, "plant", "--lockstep", "--wait-for-truth-readers", "2",
                            "--wait-for-controllers", "2", "--scenario", "scenarios/single_fault.yaml", "--duration",
                            "60", "--dds", "cyclonedds", "--domain", d});
  std::vector<State> over_dds(kSamples);
  std::vector<bool> seen(kSamples, false);
  std::uint64_t received = 0;
  msg::PlantTruth t{}, last{};
  const auto until = std::chrono::steady_clock::now() + 200s;
  while (received < kSamples && std::chrono::steady_clock::now() < until) {
    if (!truths.wait(100ms)) continue;
    while (truths.take(t)) {
      if (t.sample_sequence >= kSamples || seen[t.sample_sequence]) continue;
      seen[t.sample_sequence] = true;
      over_dds[t.sample_sequence] = state_of(t);
      last = t;
      ++received;
    }
  }
  EXPECT_EQ(plant.wait(30s), 0);
  ASSERT_EQ(received, kSamples);
  for (std::uint64_t k = 0; k < kSamples; ++k) {
    ASSERT_EQ(over_dds[k], expected.states[k]) << "sample " << k << ": a standby command was applied";
  }
  EXPECT_EQ(last.controller_in_command.view(), "primary");
  EXPECT_EQ(last.controller_changes, 0u);
  monitor.terminate();
  ASSERT_EQ(monitor.wait(10s), 0);
  const nlohmann::json report = nlohmann::json::parse(std::ifstream(dir + "/report.json"));
  const nlohmann::json& turbine = report.at("turbines").at(0);
  EXPECT_EQ(turbine.at("alarms_raised").at("controller_changed").get<std::uint64_t>(), 0u);
  EXPECT_EQ(turbine.at("pm_percent").at("max").get<double>(), expected.summary.pm_max_percent);
  // Judged with the primary's states: all but at most samples 0 and 1, which
  // may be judged before the plant has named the controller in command
  // (PlantTruth k + 1 names the owner of sample k), with the first state that
  // came (the standby's PI has no constraints to check).
  EXPECT_GE(turbine.at("constraint_checked_samples").get<std::uint64_t>(), kSamples - 2)
      << turbine.at("samples_without_controller_state") << " without a state, the last at "
      << turbine.at("last_sample_without_controller_state_s") << " s";
}

INSTANTIATE_TEST_SUITE_P(BothWays, AStranger,
                         ::testing::Values(Vendors{bus::Vendor::cyclonedds, bus::Vendor::fastdds},
                                           Vendors{bus::Vendor::fastdds, bus::Vendor::cyclonedds}),
                         [](const auto& p) {
                           return std::string("plant_") + bus::to_string(std::get<0>(p.param)) + "_controller_" +
                                  bus::to_string(std::get<1>(p.param));
                         });

}  // namespace
