// The console's requests, as anyone may send them: each refused with a reason
// unless whole and right, nothing half-filled.

#include <gtest/gtest.h>

#include <string>

#include "console/console_requests.hpp"

namespace {

using namespace windpitch;
using namespace windpitch::services;

TEST(ConsoleRequests, ATurbineIdIsOneTo4294967295) {
  std::uint32_t id = 7;
  EXPECT_EQ(parse_turbine_id("12", id), "");
  EXPECT_EQ(id, 12u);
  EXPECT_EQ(parse_turbine_id("4294967295", id), "");
  for (const char* bad : {"0", "", "-1", "4294967296", "99999999999", "1e3", "12abc", " 1", "0x10"}) {
    id = 7;
    EXPECT_NE(parse_turbine_id(bad, id), "") << bad;
    EXPECT_EQ(id, 7u) << bad;
  }
}

TEST(ConsoleRequests, AnAcknowledgementIsWholeOrRefused) {
  msg::AlarmAck a{};
  EXPECT_EQ(parse_ack(R"({"turbine_id": 3, "kind": "ALARM_POWER_BAND", "alarm_id": 41, "by": "ana"})", a), "");
  EXPECT_EQ(a.turbine_id, 3u);
  EXPECT_EQ(a.kind, msg::AlarmKind::ALARM_POWER_BAND);
  EXPECT_EQ(a.alarm_id, 41u);
  EXPECT_STREQ(a.acknowledged_by.c_str(), "ana");
  for (const char* bad : {"", "not json", "[]", R"({"turbine_id": 3, "kind": "ALARM_POWER_BAND"})",
                          R"({"turbine_id": 3, "kind": "NO_SUCH_ALARM", "alarm_id": 1})",
                          R"({"turbine_id": -3, "kind": "ALARM_POWER_BAND", "alarm_id": 1})",
                          R"({"turbine_id": 0, "kind": "ALARM_POWER_BAND", "alarm_id": 1})",
                          R"({"turbine_id": 4294967296, "kind": "ALARM_POWER_BAND", "alarm_id": 1})",
                          R"({"turbine_id": 2.5, "kind": "ALARM_POWER_BAND", "alarm_id": 1})",
                          R"({"turbine_id": 3, "kind": "ALARM_POWER_BAND", "alarm_id": -1})",
                          R"({"turbine_id": "3", "kind": "ALARM_POWER_BAND", "alarm_id": 1})",
                          R"({"turbine_id": 3, "kind": 2, "alarm_id": 1})",
                          R"({"turbine_id": 3, "kind": "ALARM_POWER_BAND", "alarm_id": 1, "by": 5})"}) {
    msg::AlarmAck untouched{};
    EXPECT_NE(parse_ack(bad, untouched), "") << bad;
    EXPECT_EQ(untouched.alarm_id, 0u) << bad;
  }
}

TEST(ConsoleRequests, AFaultOrderFollowsThePlantsRule) {
  msg::FaultCommand c{};
  EXPECT_EQ(parse_inject(R"({"turbine_id": 1, "kind": "FAULT_PITCH_BIAS", "pitch_bias_rad": 0.05, "blade_mask": 1,
                             "duration_s": 10})", c), "");
  EXPECT_EQ(c.kind, msg::FaultKind::FAULT_PITCH_BIAS);
  EXPECT_DOUBLE_EQ(c.pitch_bias_rad, 0.05);
  EXPECT_EQ(c.blade_mask, 1u);
  for (const char* bad : {"{", R"({"kind": "FAULT_PITCH_BIAS"})", R"({"turbine_id": 1, "kind": "FAULT_NOPE"})",
                          R"({"turbine_id": 1, "kind": "FAULT_PITCH_BIAS", "duration_s": -1})",
                          R"({"turbine_id": 1, "kind": "FAULT_PITCH_EFFECTIVENESS", "pitch_effectiveness": 7})",
                          R"({"turbine_id": 1, "kind": "FAULT_PITCH_BIAS", "pitch_bias_rad": "big"})",
                          R"({"turbine_id": -1, "kind": "FAULT_PITCH_BIAS", "pitch_bias_rad": 0.01})",
                          R"({"turbine_id": 1, "kind": "FAULT_PITCH_BIAS", "blade_mask": -1})"}) {
    msg::FaultCommand untouched{};
    EXPECT_NE(parse_inject(bad, untouched), "") << bad;
    EXPECT_EQ(untouched.turbine_id, 0u) << bad;
  }
}

}  // namespace
