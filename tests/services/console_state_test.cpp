// The console's state, written by its DDS side while its web threads take
// snapshots (under ThreadSanitizer in tests/sanitize: a snapshot that read
// without the lock would be reported).

#include <gtest/gtest.h>

#include <thread>

#include "console/console_state.hpp"

namespace {

using namespace windpitch;
using services::ConsoleState;

TEST(ConsoleState, SnapshotsWhileTheDdsSideUpdates) {
  ConsoleState state;
  constexpr int kUpdates = 2000;
  std::thread dds([&] {
    for (int i = 0; i < kUpdates; ++i) {
      state.update([&](ConsoleState& s) {
        msg::Alarm a{};
        a.turbine_id = static_cast<std::uint32_t>(1 + i % 7);
        a.kind = static_cast<msg::AlarmKind>(i % 5);
        a.alarm_id = static_cast<std::uint64_t>(i);
        s.alarms_[{a.turbine_id, static_cast<int>(a.kind)}] = a;
        s.turbines_[a.turbine_id].has_truth = true;
        s.turbines_[a.turbine_id].truth.sim_time_s = i * 0.01;
        ++s.updates_;
      });
    }
  });
  std::size_t snapshots = 0;
  std::uint64_t last_updates = 0;
  while (last_updates < kUpdates) {
    const nlohmann::json s = state.snapshot(snapshots % 2 == 0 ? 0 : 3);
    const auto updates = s.at("updates").get<std::uint64_t>();
    EXPECT_GE(updates, last_updates);  // a snapshot is of one moment, never older than the last
    last_updates = updates;
    ++snapshots;
  }
  dds.join();
  const nlohmann::json all = state.snapshot();
  EXPECT_EQ(all.at("turbines").size(), 7u);
  EXPECT_EQ(all.at("alarms").size(), 35u);
  const nlohmann::json one = state.snapshot(3);
  EXPECT_EQ(one.at("turbines").size(), 1u);
  EXPECT_EQ(one.at("known_turbines").size(), 7u);
  for (const auto& a : one.at("alarms")) EXPECT_EQ(a.at("turbine_id").get<int>(), 3);
  EXPECT_GT(snapshots, 0u);
}

// The limits the page draws are the configuration's, the power band the one
// the speed limit implies: P_g,N (1 +- (delta_omega_r / omega_r,d - 1)).
TEST(ConsoleLimits, AreTheMonitorsOwn) {
  monitor::MonitorLimits l;
  l.rotor_speed_reference_rad_s = 1.6;
  l.rotor_speed_limit_rad_s = 1.68;  // 5 % above the reference
  l.rated_power_w = 2.0e6;
  l.rotor_acceleration_limit_rad_s2 = 0.05;
  const nlohmann::json j = services::limits_json(l, "site/monitor.yaml");
  EXPECT_EQ(j.at("source"), "site/monitor.yaml");
  EXPECT_DOUBLE_EQ(j.at("rotor_speed_limit_rad_s").get<double>(), 1.68);
  EXPECT_DOUBLE_EQ(j.at("rotor_speed_reference_rad_s").get<double>(), 1.6);
  EXPECT_DOUBLE_EQ(j.at("rotor_acceleration_limit_rad_s2").get<double>(), 0.05);
  EXPECT_DOUBLE_EQ(j.at("rated_power_w").get<double>(), 2.0e6);
  EXPECT_NEAR(j.at("power_band_lower_w").get<double>(), 1.9e6, 1e-6);
  EXPECT_NEAR(j.at("power_band_upper_w").get<double>(), 2.1e6, 1e-6);
}

}  // namespace
