#pragma once
// The monitor's configuration file (config/monitor/monitor.yaml): its limits
// and the rule of each kind of alarm.

#include <array>
#include <string>

#include "windpitch/monitor/alarm.hpp"
#include "windpitch/monitor/turbine_monitor.hpp"

namespace windpitch::monitor {

struct MonitorConfig {
  MonitorLimits limits;
  std::array<AlarmRule, kAlarmKindCount> rules{};
};

// Throws config::ConfigError naming the file and the key.
MonitorConfig load_monitor_config(const std::string& path);

}  // namespace windpitch::monitor
