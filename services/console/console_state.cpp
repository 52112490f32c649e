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

}  // namespace windpitch::services
