// The controller service answers the plant service over DDS, watched by the
// monitor service, for every assignment of the two vendors to the three
// (eight): in lockstep, over the whole single-fault scenario (1000 s, all five
// of Table 2's faults), every sample's true state equals the in-process
// closed loop (windpitch sim's) with the same scenario, seed and law (MNACC),
// bit for bit, and the monitor's PM statistics (from 10 s on, after the start)
// equal the in-process summary's.

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <tuple>
#include <vector>

#include "../common/child_process.hpp"
#include "../common/vendor_print.hpp"
#include "windpitch/bus/participant.hpp"
#include "windpitch/study/closed_loop.hpp"
#include "windpitch/control/law_config.hpp"
#include "common/test_domains.hpp"

namespace {

using namespace windpitch;
using namespace std::chrono_literals;

constexpr std::uint64_t kSamples = 100000;  // the scenario's 1000 s
constexpr double kPmFromS = 10.0;            // config/monitor/monitor.yaml's pm_statistics_from_s

// What is compared of each sample: the drive train, the blades, the
// generator, and the reference the actuators were given (the controller's).
using State = std::array<double, 9>;

State state_of(const plant::TurbineTruth& t) {
  return {t.drivetrain.rotor_speed_rad_s, t.drivetrain.generator_speed_rad_s, t.drivetrain.torsion_angle_rad,
          t.blades[0].pitch_rad,          t.blades[1].pitch_rad,            t.blades[2].pitch_rad,
          t.generator_torque_nm,          t.electrical_power_w,             t.pitch_reference_rad[0]};
}

State state_of(const msg::PlantTruth& t) {
  return {t.rotor_speed_rad_s, t.generator_speed_rad_s, t.torsion_angle_rad,
          t.pitch_rad[0],      t.pitch_rad[1],          t.pitch_rad[2],
          t.generator_torque_nm, t.electrical_power_w,  t.pitch_reference_applied_rad[0]};
}

const char* const kStateNames[] = {"rotor speed", "generator speed", "torsion", "pitch 1", "pitch 2",
                                   "pitch 3",     "generator torque", "power",  "reference"};

struct InProcess {
  std::vector<State> states;
  study::RunSummary summary;
};

const InProcess& in_process() {
  static const InProcess r = [] {
    const plant::Scenario s = plant::load_scenario(WINDPITCH_CONFIG_DIR "/scenarios/single_fault.yaml");
    plant::PlantRuntime p(s, plant::make_wind(s, 0.01), s.noise_seed);
    auto law = control::make_law("mnacc", WINDPITCH_CONFIG_DIR "/controller/mnacc.yaml", plant::turbine_constants(s.turbine));
    InProcess out;
    out.states.reserve(kSamples);
    out.summary = study::run_closed_loop(p, *law, kSamples, {1.736, kPmFromS}, [&](const study::SampleRecord& x) {
      out.states.push_back(state_of(*x.truth));
    });
    return out;
  }();
  return r;
}

using Triple = std::tuple<bus::Vendor, bus::Vendor, bus::Vendor>;  // plant, controller, monitor
class ClosedLoopOverDds : public ::testing::TestWithParam<Triple> {};

TEST_P(ClosedLoopOverDds, EqualsTheInProcessLoopAndTheMonitorItsStatistics) {
  const auto [plant_vendor, controller_vendor, monitor_vendor] = GetParam();
  const int domain = test::take_domain();
  const std::string dir = ::testing::TempDir() + "/closed_loop_" + std::to_string(domain);
  std::filesystem::create_directories(dir);
  const InProcess& expected = in_process();
  ASSERT_EQ(expected.summary.samples, kSamples);
  // The comparison reaches past the start and through the faults: PM's
  // maximum from 10 s on is not the start's 8.07 %.
  ASSERT_LT(expected.summary.pm_max_percent, 2.0);

  auto participant = bus::Participant::create({bus::Vendor::cyclonedds, domain, "closed_loop_test", {}});
  auto truths = participant->create_reader<msg::PlantTruth>();
  // The controller offers commands once it has matched the monitor, the
  // monitor reads truths once it has matched the controller (discovery is not
  // symmetric), and the plant starts once this reader, the monitor and the
  // controller are there: the first samples are judged with their states too.
  test::ChildProcess controller({WINDPITCH_PATH, "controller", "--law", "mnacc", "--duration", "400",
                                 "--wait-for-state-readers", "1", "--dds", bus::to_string(controller_vendor),
                                 "--domain", std::to_string(domain)});
  test::ChildProcess monitor({WINDPITCH_PATH, "monitor", "--lockstep", "--wait-for-state-writers", "1", "--dds",
                              bus::to_string(monitor_vendor), "--domain", std::to_string(domain), "--journal",
                              dir + "/alarms.jsonl", "--report", dir + "/report.json"});
  test::ChildProcess plant({WINDPITCH_PATH, "plant", "--lockstep", "--wait-for-truth-readers", "2", "--scenario",
                            "scenarios/single_fault.yaml", "--dds", bus::to_string(plant_vendor), "--domain",
                            std::to_string(domain)});
  std::vector<State> over_dds(kSamples);
  std::vector<bool> seen(kSamples, false);
  std::uint64_t received = 0;
  msg::PlantTruth t{};
  const auto until = std::chrono::steady_clock::now() + 400s;
  while (received < kSamples && std::chrono::steady_clock::now() < until) {
    if (!truths.wait(100ms)) continue;
    while (truths.take(t)) {
      if (t.sample_sequence >= kSamples || seen[t.sample_sequence]) continue;
      seen[t.sample_sequence] = true;
      over_dds[t.sample_sequence] = state_of(t);
      ++received;
    }
  }
  EXPECT_EQ(plant.wait(30s), 0);
  ASSERT_EQ(received, kSamples) << "PlantTruth samples were lost";
  for (std::uint64_t k = 0; k < kSamples; ++k) {
    for (std::size_t i = 0; i < expected.states[k].size(); ++i) {
      ASSERT_EQ(over_dds[k][i], expected.states[k][i]) << kStateNames[i] << " of sample " << k;
    }
  }

  // The monitor saw every sample and its PM statistics are the in-process
  // loop's: the same samples in the same order, so the extremes are the same
  // numbers and the mean and deviation differ at most by rounding (1e-12 of
  // their own size).
  monitor.terminate();
  ASSERT_EQ(monitor.wait(10s), 0);
  const nlohmann::json report = nlohmann::json::parse(std::ifstream(dir + "/report.json"));
  const nlohmann::json& turbine = report.at("turbines").at(0);
  EXPECT_EQ(turbine.at("samples").get<std::uint64_t>(), kSamples);
  EXPECT_EQ(turbine.at("pm_percent").at("samples").get<std::uint64_t>(),
            kSamples - static_cast<std::uint64_t>(kPmFromS * 100));
  // It checked every sample's e1 and e2 against the controller's state of
  // that sample and, as in process, found none outside.
  EXPECT_EQ(turbine.at("constraint_checked_samples").get<std::uint64_t>(), kSamples);
  ASSERT_EQ(expected.summary.constraint_violation_samples, 0u);
  EXPECT_EQ(turbine.at("alarms_raised").at("e1_constraint").get<std::uint64_t>(), 0u);
  EXPECT_EQ(turbine.at("alarms_raised").at("e2_constraint").get<std::uint64_t>(), 0u);
  const nlohmann::json& pm = turbine.at("pm_percent");
  const study::RunSummary& s = expected.summary;
  EXPECT_EQ(pm.at("max").get<double>(), s.pm_max_percent);
  EXPECT_EQ(pm.at("min").get<double>(), s.pm_min_percent);
  EXPECT_NEAR(pm.at("mean").get<double>(), s.pm_mean_percent, 1e-12 * s.pm_mean_percent);
  EXPECT_NEAR(pm.at("std").get<double>(), s.pm_std_percent, 1e-12 * s.pm_std_percent);
}

INSTANTIATE_TEST_SUITE_P(EveryAssignment, ClosedLoopOverDds,
                         ::testing::Combine(::testing::ValuesIn(bus::all_vendors), ::testing::ValuesIn(bus::all_vendors),
                                            ::testing::ValuesIn(bus::all_vendors)),
                         [](const auto& p) {
                           return std::string("plant_") + bus::to_string(std::get<0>(p.param)) + "_controller_" +
                                  bus::to_string(std::get<1>(p.param)) + "_monitor_" +
                                  bus::to_string(std::get<2>(p.param));
                         });

}  // namespace
