#pragma once
// What the console's DDS side knows of the domain, shared with its web
// server's threads: the DDS side changes it under update(), the web side
// reads snapshots of it, each under the one mutex.

#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "windpitch/monitor/turbine_monitor.hpp"
#include "windpitch/msg/windpitch.hpp"

namespace windpitch::services {

struct TurbineView {
  msg::PlantTruth truth{};
  msg::ControllerState controller{};
  msg::MonitorReport report{};
  bool has_truth = false, has_controller = false, has_report = false;
};

struct ServiceView {
  msg::ServiceStatus status{};
  std::chrono::steady_clock::time_point seen;
};

class ConsoleState {
 public:
  template <class F>
  void update(F&& f) {
    const std::lock_guard<std::mutex> lock(mutex_);
    f(*this);
  }

  // Every turbine's state, or only that of `only` (0: all), with its alarms,
  // the services heard (alive: heard within 3 s) and the update count.
  nlohmann::json snapshot(std::uint32_t only = 0);

  std::map<std::uint32_t, TurbineView> turbines_;
  std::map<std::pair<std::uint32_t, int>, msg::Alarm> alarms_;
  std::map<std::string, ServiceView> services_;
  std::uint64_t updates_ = 0;

 private:
  std::mutex mutex_;
};

// The limits the monitor checks, as its configuration file `source` gives
// them (GET /api/limits: the page draws them, it writes none of its own).
// SI units; the power band's edges in W.
nlohmann::json limits_json(const monitor::MonitorLimits& limits, const std::string& source);

}  // namespace windpitch::services
