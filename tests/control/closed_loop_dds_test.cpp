// The controller service answers the plant service over DDS, watched by the
// monitor service, for every assignment of the two vendors to the three
// (eight): in lockstep, the rotor speed of every sample equals the
// in-process closed loop (windpitch sim's) with the same scenario, seed and
// law (MNACC), bit for bit, and the monitor's PM statistics equal the
// in-process summary's.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <tuple>

#include "../common/child_process.hpp"
#include "../common/vendor_print.hpp"
#include "windpitch/bus/participant.hpp"
#include "windpitch/control/closed_loop.hpp"
#include "windpitch/control/law_config.hpp"

namespace {

using namespace windpitch;
using namespace std::chrono_literals;

constexpr double kDuration = 20.0;
constexpr std::uint64_t kSamples = 2000;

struct InProcess {
  std::vector<double> rotor_speeds;
  control::RunSummary summary;
};

InProcess in_process() {
  const plant::Scenario s = plant::load_scenario(WINDPITCH_CONFIG_DIR "/scenarios/single_fault.yaml");
  plant::PlantRuntime p(s, plant::make_wind(s, 0.01), s.noise_seed);
  auto law = control::make_law("mnacc", WINDPITCH_CONFIG_DIR "/controller/mnacc.yaml", s.turbine);
  InProcess r;
  r.summary = control::run_closed_loop(p, *law, kSamples, {}, [&](const control::SampleRecord& x) {
    r.rotor_speeds.push_back(x.truth->drivetrain.rotor_speed_rad_s);
  });
  return r;
}

using Triple = std::tuple<bus::Vendor, bus::Vendor, bus::Vendor>;  // plant, controller, monitor
class ClosedLoopOverDds : public ::testing::TestWithParam<Triple> {};

TEST_P(ClosedLoopOverDds, EqualsTheInProcessLoopAndTheMonitorItsStatistics) {
  const auto [plant_vendor, controller_vendor, monitor_vendor] = GetParam();
  const int domain = 70 + static_cast<int>(plant_vendor) * 4 + static_cast<int>(controller_vendor) * 2 +
                     static_cast<int>(monitor_vendor);
  const std::string dir = ::testing::TempDir() + "/closed_loop_" + std::to_string(domain);
  std::filesystem::create_directories(dir);
  auto participant = bus::Participant::create({bus::Vendor::cyclonedds, domain, "closed_loop_test"});
  auto truths = participant->create_reader<msg::PlantTruth>();
  test::ChildProcess controller({WINDPITCH_PATH, "controller", "--law", "mnacc", "--duration", "60", "--dds",
                                 bus::to_string(controller_vendor), "--domain", std::to_string(domain)});
  test::ChildProcess monitor({WINDPITCH_PATH, "monitor", "--dds", bus::to_string(monitor_vendor), "--domain",
                              std::to_string(domain), "--journal", dir + "/alarms.jsonl", "--report",
                              dir + "/report.json"});
  // The plant starts once this reader, the monitor and the controller are matched.
  test::ChildProcess plant({WINDPITCH_PATH, "plant", "--lockstep", "--wait-for-truth-readers", "2", "--scenario",
                            "scenarios/single_fault.yaml", "--duration", std::to_string(kDuration), "--dds",
                            bus::to_string(plant_vendor),
                            "--domain", std::to_string(domain)});
  std::map<std::uint64_t, double> over_dds;
  msg::PlantTruth t{};
  const auto until = std::chrono::steady_clock::now() + 60s;
  while (over_dds.size() < kSamples && std::chrono::steady_clock::now() < until) {
    if (!truths.wait(100ms)) continue;
    while (truths.take(t)) over_dds[t.sample_sequence] = t.rotor_speed_rad_s;
  }
  EXPECT_EQ(plant.wait(30s), 0);
  const InProcess expected = in_process();
  ASSERT_EQ(over_dds.size(), kSamples) << "PlantTruth samples were lost";
  for (std::uint64_t k = 0; k < kSamples; ++k) {
    ASSERT_TRUE(over_dds.count(k)) << "sample " << k << " is missing";
    ASSERT_EQ(over_dds[k], expected.rotor_speeds[k]) << "sample " << k;
  }

  // The monitor saw every sample and its PM statistics are the in-process
  // loop's (the same sums in the same order: equal to the last bit, allowed
  // 1e-12 relative).
  monitor.terminate();
  ASSERT_EQ(monitor.wait(10s), 0);
  const nlohmann::json report = nlohmann::json::parse(std::ifstream(dir + "/report.json"));
  const nlohmann::json& turbine = report.at("turbines").at(0);
  EXPECT_EQ(turbine.at("samples").get<std::uint64_t>(), kSamples);
  const nlohmann::json& pm = turbine.at("pm_percent");
  const control::RunSummary& s = expected.summary;
  EXPECT_NEAR(pm.at("max").get<double>(), s.pm_max_percent, 1e-12 * s.pm_max_percent);
  EXPECT_NEAR(pm.at("min").get<double>(), s.pm_min_percent, 1e-12 * s.pm_max_percent);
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
