// The default configuration of both vendors announces loopback locators only:
// a probe participant discovers a windpitch participant started with no DDS
// environment at all, and checks every locator it announces.

#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "../common/child_process.hpp"
#include "../common/vendor_print.hpp"
#include "windpitch/bus/vendor.hpp"

namespace {

using namespace windpitch;
using namespace std::chrono_literals;

// RTPS vendor ids of the announcing participant.
std::string vendor_id(bus::Vendor v) { return v == bus::Vendor::fastdds ? "0x010f" : "0x0110"; }

class DefaultConfiguration : public ::testing::TestWithParam<bus::Vendor> {
 protected:
  void SetUp() override {
    // What is tested is windpitch's default, not the developer's environment.
    ::unsetenv("FASTRTPS_DEFAULT_PROFILES_FILE");
    ::unsetenv("CYCLONEDDS_URI");
    ::unsetenv("WINDPITCH_CONFIG_DIR");
  }
};

TEST_P(DefaultConfiguration, AnnouncesOnlyLoopbackLocators) {
  const int domain = 20 + static_cast<int>(GetParam());
  test::ChildProcess probe({LOCATOR_PROBE_PATH, std::to_string(domain), "8"},
                           {"FASTRTPS_DEFAULT_PROFILES_FILE=" WINDPITCH_FASTDDS_PROFILE});
  test::ChildProcess service({WINDPITCH_PATH, "echo", "Measurement", "--dds", bus::to_string(GetParam()), "--domain",
                              std::to_string(domain), "--timeout", "6"});
  bool found = false;
  while (auto line = probe.read_line(8s)) {
    const auto announced = nlohmann::json::parse(*line);
    if (announced["name"] != "echo" || announced["vendor_id"] != vendor_id(GetParam())) continue;
    found = true;
    ASSERT_FALSE(announced["locators"].empty()) << *line;
    for (const auto& locator : announced["locators"]) {
      EXPECT_FALSE(locator["multicast"].get<bool>()) << "multicast locator announced: " << *line;
      EXPECT_EQ(locator["kind"], "UDPv4") << *line;
      EXPECT_EQ(locator["address"].get<std::string>().rfind("127.", 0), 0u) << "not loopback: " << *line;
    }
    break;
  }
  EXPECT_TRUE(found) << "the probe never discovered the " << bus::to_string(GetParam()) << " participant";
}

INSTANTIATE_TEST_SUITE_P(BothVendors, DefaultConfiguration, ::testing::ValuesIn(bus::all_vendors),
                         [](const auto& p) { return std::string(bus::to_string(p.param)); });

}  // namespace
