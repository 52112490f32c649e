// The plant service in lockstep with a scripted controller over DDS produces
// exactly the trajectory of the plant library driven directly with the same
// script: every measurement of every sample, bit for bit, on every pair of
// vendors, with two turbines and every kind of fault.

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <tuple>

#include "../common/child_process.hpp"
#include "../common/vendor_print.hpp"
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

using Pair = std::tuple<bus::Vendor, bus::Vendor>;  // plant, controller
class LockstepOverDds : public ::testing::TestWithParam<Pair> {};

TEST_P(LockstepOverDds, EqualsTheLibraryDrivenDirectly) {
  const auto [plant_vendor, controller_vendor] = GetParam();
  const int domain = 50 + static_cast<int>(plant_vendor) * 2 + static_cast<int>(controller_vendor);
  const std::string out = ::testing::TempDir() + "/lockstep_" + std::to_string(domain) + ".txt";
  test::ChildProcess controller({SCRIPTED_CONTROLLER_PATH, bus::to_string(controller_vendor), std::to_string(domain),
                                 std::to_string(kTurbines), std::to_string(kSamples), out});
  test::ChildProcess plant({WINDPITCH_PATH, "plant", "--lockstep", "--scenario", LOCKSTEP_SCENARIO, "--turbines",
                            std::to_string(kTurbines), "--first-turbine-id", "7", "--seed", "40", "--dds",
                            bus::to_string(plant_vendor), "--domain", std::to_string(domain)});
  ASSERT_EQ(plant.wait(60s), 0);
  ASSERT_EQ(controller.wait(10s), 0);

  std::map<std::uint32_t, std::vector<std::string>> over_dds;
  std::ifstream in(out);
  for (std::string line; std::getline(in, line);) {
    over_dds[static_cast<std::uint32_t>(std::stoul(line.substr(0, line.find(' '))))].push_back(line);
  }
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

INSTANTIATE_TEST_SUITE_P(EveryPair, LockstepOverDds,
                         ::testing::Combine(::testing::ValuesIn(bus::all_vendors), ::testing::ValuesIn(bus::all_vendors)),
                         [](const auto& p) {
                           return std::string("plant_") + bus::to_string(std::get<0>(p.param)) + "_controller_" +
                                  bus::to_string(std::get<1>(p.param));
                         });

}  // namespace
