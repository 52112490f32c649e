#include "console_state.hpp"

#include "../common/sample_json.hpp"

namespace windpitch::services {

using nlohmann::json;

json ConsoleState::snapshot(std::uint32_t only) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  json turbines = json::array();
  json known = json::array();
  for (const auto& [id, t] : turbines_) {
    known.push_back(id);
    if (only != 0 && id != only) continue;
    json v = {{"turbine_id", id}};
    if (t.has_truth) v["truth"] = to_json(t.truth);
    if (t.has_controller) v["controller"] = to_json(t.controller);
    if (t.has_report) v["report"] = to_json(t.report);
    turbines.push_back(v);
  }
  json alarms = json::array();
  for (const auto& [key, a] : alarms_) {
    if (only == 0 || a.turbine_id == only) alarms.push_back(to_json(a));
  }
  json services = json::array();
  for (const auto& [name, s] : services_) {
    json v = to_json(s.status);
    v["seconds_since_seen"] = std::chrono::duration<double>(now - s.seen).count();
    v["alive"] = now - s.seen < std::chrono::seconds(3);
    services.push_back(v);
  }
  return {{"turbines", turbines}, {"alarms", alarms},         {"services", services},
          {"known_turbines", known}, {"updates", updates_}};
}

json limits_json(const monitor::MonitorLimits& l, const std::string& source) {
  const double band_w = l.power_band_fraction() * l.rated_power_w;
  return {{"source", source},
          {"rotor_speed_reference_rad_s", l.rotor_speed_reference_rad_s},
          {"rotor_speed_limit_rad_s", l.rotor_speed_limit_rad_s},
          {"rotor_acceleration_limit_rad_s2", l.rotor_acceleration_limit_rad_s2},
          {"rated_power_w", l.rated_power_w},
          {"power_band_fraction", l.power_band_fraction()},
          {"power_band_lower_w", l.rated_power_w - band_w},
          {"power_band_upper_w", l.rated_power_w + band_w},
          {"min_pitch_rad", l.min_pitch_rad},
          {"max_pitch_rad", l.max_pitch_rad},
          {"pm_window_s", l.window_s}};
}

}  // namespace windpitch::services
