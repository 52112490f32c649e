// The default configuration of both vendors announces 127.0.0.1 only, the one
// address config/dds/ names: a probe participant discovers a windpitch
// participant started with no DDS environment at all, and checks every
// locator it announces for itself and for each of its writers and readers.
// Two services: `echo` (readers only) and `plant` (writers and readers).

#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <tuple>

#include "../common/child_process.hpp"
#include "../common/vendor_print.hpp"
#include "common/test_domains.hpp"
#include "windpitch/bus/vendor.hpp"

namespace {

using namespace windpitch;
using namespace std::chrono_literals;

// RTPS vendor ids of the announcing participant.
std::string vendor_id(bus::Vendor v) { return v == bus::Vendor::fastdds ? "0x010f" : "0x0110"; }

// The windpitch process under test and the participant name it announces.
std::vector<std::string> service_command(const std::string& service, bus::Vendor v, int domain) {
  std::vector<std::string> argv{WINDPITCH_PATH};
  if (service == "echo") {
    argv.insert(argv.end(), {"echo", "Measurement", "--timeout", "7"});
  } else {
    argv.insert(argv.end(), {"plant", "--duration", "7"});
  }
  argv.insert(argv.end(), {"--dds", bus::to_string(v), "--domain", std::to_string(domain)});
  return argv;
}

using Case = std::tuple<bus::Vendor, std::string>;

class DefaultConfiguration : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    // What is tested is windpitch's default, not the developer's environment.
    ::unsetenv("FASTRTPS_DEFAULT_PROFILES_FILE");
    ::unsetenv("CYCLONEDDS_URI");
    ::unsetenv("WINDPITCH_CONFIG_DIR");
  }
};

void expect_loopback_only(const nlohmann::json& announced, const std::string& line) {
  ASSERT_FALSE(announced["locators"].empty()) << line;
  for (const auto& locator : announced["locators"]) {
    EXPECT_FALSE(locator["multicast"].get<bool>()) << "multicast locator announced: " << line;
    EXPECT_EQ(locator["kind"], "UDPv4") << line;
    EXPECT_EQ(locator["address"], "127.0.0.1") << "not the configured loopback address: " << line;
  }
}

TEST_P(DefaultConfiguration, AnnouncesOnly127_0_0_1ForTheParticipantAndEveryEndpoint) {
  const auto [vendor, service] = GetParam();
  const int domain = test::take_domain();
  test::ChildProcess probe({LOCATOR_PROBE_PATH, std::to_string(domain), "9"},
                           {"FASTRTPS_DEFAULT_PROFILES_FILE=" WINDPITCH_FASTDDS_PROFILE});
  test::ChildProcess process(service_command(service, vendor, domain));
  std::string prefix;  // the service's participant, once discovered
  std::set<std::string> writers, readers;
  std::vector<std::pair<nlohmann::json, std::string>> endpoints;  // kept until the participant is known
  while (auto line = probe.read_line(10s)) {
    const auto announced = nlohmann::json::parse(*line);
    if (announced["entity"] == "participant") {
      if (announced["name"] != service || announced["vendor_id"] != vendor_id(vendor)) continue;
      prefix = announced["guid_prefix"];
      expect_loopback_only(announced, *line);
    } else {
      endpoints.emplace_back(announced, *line);
    }
  }
  ASSERT_FALSE(prefix.empty()) << "the probe never discovered the " << bus::to_string(vendor) << " " << service;
  for (const auto& [announced, line] : endpoints) {
    if (announced["guid_prefix"] != prefix) continue;
    (announced["entity"] == "writer" ? writers : readers).insert(announced["topic"].get<std::string>());
    expect_loopback_only(announced, line);
  }
  EXPECT_TRUE(readers.count("windpitch/Measurement") || readers.count("windpitch/PitchCommand"))
      << "no reader of the " << service << " was seen";
  if (service == "plant") {
    EXPECT_TRUE(writers.count("windpitch/Measurement") && writers.count("windpitch/PlantTruth"))
        << "the plant's writers were not seen";
  }
}

INSTANTIATE_TEST_SUITE_P(BothVendors, DefaultConfiguration,
                         ::testing::Combine(::testing::ValuesIn(bus::all_vendors), ::testing::Values("echo", "plant")),
                         [](const auto& p) {
                           return std::string(bus::to_string(std::get<0>(p.param))) + "_" + std::get<1>(p.param);
                         });

}  // namespace
