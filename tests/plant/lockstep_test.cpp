// The plant service in lockstep with a scripted controller over DDS produces
// exactly the trajectory of the plant library driven directly with the same
// script: every measurement of every sample, bit for bit, on every pair of
// vendors, with two turbines and every kind of fault. So does a real-time run,
// up to its first sample not answered in time.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <tuple>
#include <utility>

#include "../common/child_process.hpp"
#include "../common/vendor_print.hpp"
#include "common/test_domains.hpp"
#include "script.hpp"
#include "windpitch/plant/plant_runtime.hpp"

namespace {

using namespace windpitch;
using namespace std::chrono_literals;

constexpr int kTurbines = 2;
constexpr int kSamples = 400;  // the scenario's 4 s at 100 Hz

// What the library gives for one turbine, in the scripted controller's format.
std::vector<std::string> direct_run(const plant::Scenario& s, std::uint32_t turbine_id, std::uint64_t seed) {
  plant::PlantRuntime p(s, plant::make_wind(s, s.turbine.turbine.sample_time_s), seed);
  std::vector<std::string> lines;
  char line[512];
  for (int k = 0; k < kSamples; ++k) {
    const plant::MeasuredSignals m = p.measure();
    std::snprintf(line, sizeof line, "%u %llu %a %a %a %a %a %a %a %a %a", turbine_id,
                  static_cast<unsigned long long>(p.sample()), p.time_s(), m.rotor_speed_rad_s,
                  m.generator_speed_rad_s, m.pitch_rad[0], m.pitch_rad[1], m.pitch_rad[2], m.generator_torque_nm,
                  m.electrical_power_w, m.wind_speed_m_s);
    lines.emplace_back(line);
    p.command(test::scripted_reference(m.rotor_speed_rad_s));
    p.step();
  }
  return lines;
}

// The scripted controller's file, its lines by turbine.
std::map<std::uint32_t, std::vector<std::string>> lines_by_turbine(const std::string& path) {
  std::map<std::uint32_t, std::vector<std::string>> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    out[static_cast<std::uint32_t>(std::stoul(line.substr(0, line.find(' '))))].push_back(line);
  }
  return out;
}

using Pair = std::tuple<bus::Vendor, bus::Vendor>;  // plant, controller
class LockstepOverDds : public ::testing::TestWithParam<Pair> {};

TEST_P(LockstepOverDds, EqualsTheLibraryDrivenDirectly) {
  const auto [plant_vendor, controller_vendor] = GetParam();
  const int domain = test::take_domain();
  const std::string out = ::testing::TempDir() + "/lockstep_" + std::to_string(domain) + ".txt";
  test::ChildProcess controller({SCRIPTED_CONTROLLER_PATH, bus::to_string(controller_vendor), std::to_string(domain),
                                 std::to_string(kTurbines), std::to_string(kSamples), out});
  test::ChildProcess plant({WINDPITCH_PATH, "plant", "--lockstep", "--scenario", LOCKSTEP_SCENARIO, "--turbines",
                            std::to_string(kTurbines), "--first-turbine-id", "7", "--seed", "40", "--dds",
                            bus::to_string(plant_vendor), "--domain", std::to_string(domain)});
  ASSERT_EQ(plant.wait(60s), 0);
  ASSERT_EQ(controller.wait(10s), 0);

  auto over_dds = lines_by_turbine(out);
  const plant::Scenario s = plant::load_scenario(LOCKSTEP_SCENARIO);
  for (int i = 0; i < kTurbines; ++i) {
    const std::uint32_t id = 7 + static_cast<std::uint32_t>(i);
    const auto expected = direct_run(s, id, 40 + static_cast<std::uint64_t>(i));
    ASSERT_EQ(over_dds[id].size(), expected.size()) << "turbine " << id;
    for (std::size_t k = 0; k < expected.size(); ++k) {
      ASSERT_EQ(over_dds[id][k], expected[k]) << "turbine " << id << " sample " << k;
    }
  }
}

// What the plant's run report (--report) says of one turbine's answers: the
// commands late, the samples without an answer and the first sample not
// answered in time (none: kSamples). Empty when the report or the turbine is
// missing.
struct Timeliness {
  long late = 0, unanswered = 0, first_untimely = kSamples;
};
std::optional<Timeliness> timeliness(const std::string& report_path, std::uint32_t turbine_id) {
  std::ifstream in(report_path);
  const nlohmann::json report = nlohmann::json::parse(in, nullptr, false);
  if (report.is_discarded() || !report.contains("turbines")) return std::nullopt;
  for (const nlohmann::json& turbine : report["turbines"]) {
    if (turbine["turbine_id"] != turbine_id) continue;
    Timeliness t{turbine["late"].get<long>(), turbine["samples_without_answer"].get<long>(), kSamples};
    if (!turbine["first_untimely_sample"].is_null()) t.first_untimely = turbine["first_untimely_sample"].get<long>();
    return t;
  }
  return std::nullopt;
}

// Commands are applied at the cycle's end in real time as in lockstep, so a
// real-time run equals the lockstep run, bit for bit, before its first sample
// not answered in time (from the next on the plant held the reference before,
// as it should, and the runs part). A loaded machine may answer a sample late:
// allowed, at most kUntimelyAllowed of a turbine's samples, and each sample
// before the first is still compared (the test prints how many).
// 1 %: the same plant and controller vendors left 21 of 59 884 samples (0.04 %)
// late or unanswered in 10 minutes (docs/reliability.md, the standby soak).
constexpr long kUntimelyAllowed = kSamples / 100;

TEST(RealTimeOverDds, EqualsTheLockstepRunUpToItsFirstLateAnswer) {
  const int domain = test::take_domain();
  const plant::Scenario s = plant::load_scenario(LOCKSTEP_SCENARIO);
  const std::string out = ::testing::TempDir() + "/realtime_" + std::to_string(domain) + ".txt";
  test::ChildProcess controller({SCRIPTED_CONTROLLER_PATH, "fastdds", std::to_string(domain),
                                 std::to_string(kTurbines), std::to_string(kSamples), out});
  const std::string report = ::testing::TempDir() + "/realtime_plant_" + std::to_string(domain) + ".json";
  // The plant's log is on stderr: merged into what the test reads, for the failure message.
  test::ChildProcess plant({"/bin/sh", "-c", std::string("exec \"$0\" \"$@\" 2>&1"), WINDPITCH_PATH, "plant",
                            "--await-controllers", "--scenario", LOCKSTEP_SCENARIO, "--turbines",
                            std::to_string(kTurbines), "--first-turbine-id", "7", "--seed", "40", "--dds",
                            "cyclonedds", "--domain", std::to_string(domain), "--report", report});
  ASSERT_EQ(plant.wait(60s), 0);
  // A measurement the controller never took (more than Measurement's 16 of
  // history behind while it was descheduled) leaves it waiting for its
  // 400th: it is stopped, and the samples it saw are compared.
  if (!controller.wait(10s)) controller.terminate();
  const std::string log = plant.drain_output();
  auto real_time = lines_by_turbine(out);
  for (int i = 0; i < kTurbines; ++i) {
    const std::uint32_t id = 7 + static_cast<std::uint32_t>(i);
    const std::optional<Timeliness> t = timeliness(report, id);
    ASSERT_TRUE(t) << "no turbine " << id << " in the plant's report " << report << "; its output:\n" << log;
    EXPECT_LE(t->late + t->unanswered, kUntimelyAllowed) << "turbine " << id << ":\n" << log;
    // The lockstep run over DDS is the library's run (EqualsTheLibraryDrivenDirectly).
    const auto lockstep = direct_run(s, id, 40 + static_cast<std::uint64_t>(i));
    // The samples before the first untimely one (which the controller may
    // not have taken at all).
    const std::size_t compared = std::min(static_cast<std::size_t>(t->first_untimely), lockstep.size());
    std::printf("turbine %u: late %ld, unanswered %ld; samples compared %zu of %zu\n", id, t->late,
                t->unanswered, compared, lockstep.size());
    ASSERT_GE(real_time[id].size(), compared) << "turbine " << id << ": the controller saw fewer samples";
    for (std::size_t k = 0; k < compared; ++k) {
      ASSERT_EQ(real_time[id][k], lockstep[k]) << "turbine " << id << " sample " << k;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryPair, LockstepOverDds,
                         ::testing::Combine(::testing::ValuesIn(bus::all_vendors), ::testing::ValuesIn(bus::all_vendors)),
                         [](const auto& p) {
                           return std::string("plant_") + bus::to_string(std::get<0>(p.param)) + "_controller_" +
                                  bus::to_string(std::get<1>(p.param));
                         });

}  // namespace
