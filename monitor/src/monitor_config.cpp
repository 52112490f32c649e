#include "windpitch/monitor/monitor_config.hpp"

#include "windpitch/config/yaml_reader.hpp"
#include "windpitch/plant/setup.hpp"

namespace windpitch::monitor {

using config::at_least;
using config::positive;

MonitorConfig load_monitor_config(const std::string& path) {
  const config::YamlMap top = config::YamlMap::load_file(path);
  const plant::TurbineSetup t = plant::load_turbine(top.path("turbine"));
  MonitorConfig c;
  MonitorLimits& l = c.limits;
  l.rotor_speed_reference_rad_s = turbine::nominal_rotor_speed_rad_s(t.turbine.drivetrain, t.turbine.generator);
  l.rated_power_w = t.turbine.generator.rated_power_w;
  l.ranges = turbine::physical_ranges(plant::turbine_constants(t));
  l.min_pitch_rad = t.turbine.actuator.min_pitch_rad;
  l.max_pitch_rad = t.turbine.actuator.max_pitch_rad;
  l.sample_time_s = t.turbine.sample_time_s;
  l.rotor_speed_limit_rad_s = top.number("rotor_speed_limit_rad_s", positive());
  if (l.rotor_speed_limit_rad_s <= l.rotor_speed_reference_rad_s) {
    top.fail("rotor_speed_limit_rad_s", "must be above the nominal rotor speed");
  }
  l.rotor_acceleration_limit_rad_s2 = top.number("rotor_acceleration_limit_rad_s2", positive());
  l.window_s = top.number("window_s", positive());
  l.pm_statistics_from_s = top.number("pm_statistics_from_s", at_least(0));
  const config::YamlMap alarms = top.map("alarms");
  for (int k = 0; k < kAlarmKindCount; ++k) {
    const config::YamlMap a = alarms.map(to_string(static_cast<AlarmKind>(k)));
    const std::string s = a.choice("severity", {"info", "warning", "major", "critical"});
    AlarmRule& r = c.rules[k];
    r.severity = s == "info" ? Severity::info : s == "warning" ? Severity::warning
                 : s == "major" ? Severity::major : Severity::critical;
    r.on_delay_s = a.number("on_delay_s", at_least(0));
    r.deadband = a.number("deadband", at_least(0));
    a.finish();
  }
  alarms.finish();
  top.finish();
  return c;
}

}  // namespace windpitch::monitor
