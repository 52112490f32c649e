// The controller service answers the plant service over DDS, on every pair of
// vendors: in lockstep, the rotor speed of every sample equals the in-process
// closed loop (windpitch sim's) with the same scenario, seed and law, bit for
// bit.

#include <gtest/gtest.h>

#include <map>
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

std::vector<double> in_process_rotor_speeds() {
  const plant::Scenario s = plant::load_scenario(WINDPITCH_CONFIG_DIR "/scenarios/single_fault.yaml");
  plant::PlantRuntime p(s, plant::make_wind(s, 0.01), s.noise_seed);
  auto law = control::make_law("pi", WINDPITCH_CONFIG_DIR "/controller/pi.yaml", s.turbine);
  std::vector<double> speeds;
  control::run_closed_loop(p, *law, kSamples, {}, [&](const control::SampleRecord& r) {
    speeds.push_back(r.truth->drivetrain.rotor_speed_rad_s);
  });
  return speeds;
}

using Pair = std::tuple<bus::Vendor, bus::Vendor>;  // plant, controller
class ClosedLoopOverDds : public ::testing::TestWithParam<Pair> {};

TEST_P(ClosedLoopOverDds, EqualsTheInProcessLoop) {
  const auto [plant_vendor, controller_vendor] = GetParam();
  const int domain = 70 + static_cast<int>(plant_vendor) * 2 + static_cast<int>(controller_vendor);
  auto participant = bus::Participant::create({bus::Vendor::cyclonedds, domain, "closed_loop_test"});
  auto truths = participant->create_reader<msg::PlantTruth>();
  test::ChildProcess controller({WINDPITCH_PATH, "controller", "--law", "pi", "--duration", "60", "--dds",
                                 bus::to_string(controller_vendor), "--domain", std::to_string(domain)});
  // The plant starts once this reader and the controller are matched.
  test::ChildProcess plant({WINDPITCH_PATH, "plant", "--lockstep", "--wait-for-truth-readers", "1", "--scenario",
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
  const std::vector<double> expected = in_process_rotor_speeds();
  ASSERT_EQ(over_dds.size(), kSamples) << "PlantTruth samples were lost";
  for (std::uint64_t k = 0; k < kSamples; ++k) {
    ASSERT_TRUE(over_dds.count(k)) << "sample " << k << " is missing";
    ASSERT_EQ(over_dds[k], expected[k]) << "sample " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryPair, ClosedLoopOverDds,
                         ::testing::Combine(::testing::ValuesIn(bus::all_vendors), ::testing::ValuesIn(bus::all_vendors)),
                         [](const auto& p) {
                           return std::string("plant_") + bus::to_string(std::get<0>(p.param)) + "_controller_" +
                                  bus::to_string(std::get<1>(p.param));
                         });

}  // namespace
