// `windpitch echo` on either vendor prints what a writer of the other (or the
// same) vendor sent, as JSON with every IDL field.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <tuple>

#include "../common/child_process.hpp"
#include "../common/vendor_print.hpp"
#include "../common/distinct_sample.hpp"
#include "common/sample_json.hpp"
#include "common/test_domains.hpp"
#include "windpitch/bus/vendor.hpp"

namespace {

using namespace windpitch;
using namespace std::chrono_literals;

using Pair = std::tuple<bus::Vendor, bus::Vendor>;
class EchoPrints : public ::testing::TestWithParam<Pair> {};

TEST_P(EchoPrints, TheSampleAsJson) {
  const auto [writer_vendor, echo_vendor] = GetParam();
  const int domain = test::take_domain();
  test::ChildProcess writer({INTEROP_PEER_PATH, "write", "PitchCommand", bus::to_string(writer_vendor),
                             std::to_string(domain)});
  test::ChildProcess echo({WINDPITCH_PATH, "echo", "PitchCommand", "--dds", bus::to_string(echo_vendor), "--domain",
                           std::to_string(domain), "--count", "1", "--timeout", "15"});
  const auto line = echo.read_line(20s);
  ASSERT_TRUE(line.has_value()) << "echo printed nothing";
  EXPECT_EQ(nlohmann::json::parse(*line), services::to_json(test::distinct_sample<msg::PitchCommand>()));
  EXPECT_EQ(echo.wait(5s), 0);
}

TEST(Echo, FiltersByTurbine) {
  const int domain = test::take_domain();
  test::ChildProcess writer({INTEROP_PEER_PATH, "write", "PitchCommand", "fastdds", std::to_string(domain)});
  // The distinct sample's turbine_id is 101: asking for another prints nothing.
  test::ChildProcess echo({WINDPITCH_PATH, "echo", "PitchCommand", "--domain", std::to_string(domain), "--turbine",
                           "7", "--count", "1", "--timeout", "3"});
  EXPECT_EQ(echo.wait(10s), 4);
  EXPECT_EQ(echo.drain_output(), "");
}

TEST(Echo, RejectsAnUnknownTopicWithTheList) {
  test::ChildProcess echo({WINDPITCH_PATH, "echo", "NoSuchTopic"});
  EXPECT_NE(echo.wait(10s).value_or(0), 0);
}

INSTANTIATE_TEST_SUITE_P(EveryPair, EchoPrints,
                         ::testing::Combine(::testing::ValuesIn(bus::all_vendors), ::testing::ValuesIn(bus::all_vendors)),
                         [](const auto& p) {
                           return std::string(bus::to_string(std::get<0>(p.param))) + "_to_" +
                                  bus::to_string(std::get<1>(p.param));
                         });

}  // namespace
