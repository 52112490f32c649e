#pragma once
// The monitor library's inputs from IDL samples and its results as IDL
// samples and as the run report: plain copies, nothing allocates but the
// run report (written once, at exit).

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>

#include "windpitch/monitor/alarm.hpp"
#include "windpitch/monitor/sample_join.hpp"
#include "windpitch/monitor/sample_join.hpp"
#include "windpitch/monitor/turbine_monitor.hpp"
#include "windpitch/msg/windpitch.hpp"

namespace windpitch::messages {

monitor::StateOfSample state_of(const msg::ControllerState& s);
monitor::TruthOfSample truth_of(const msg::PlantTruth& p);

// One alarm transition as its Alarm sample, with the operator's text.
void fill_alarm(std::uint32_t turbine_id, const monitor::AlarmEvent& e, monitor::Severity severity,
                double raised_sim_time_s, double sim_time_s, std::int64_t raised_wall_time_ns, msg::Alarm& out);

// Takes up an alarm a previous monitor journaled (TurbineMonitor::restore);
// false for a kind that is not a turbine's.
bool restore_alarm(const msg::Alarm& a, monitor::TurbineMonitor& m);

// The turbine's statistics, and the plant's figures of its loop, as its
// MonitorReport sample.
void fill_report(std::uint32_t turbine_id, const monitor::TurbineMonitor& m, const monitor::LoopTiming& loop,
                 msg::MonitorReport& out);

// The turbine's part of the run report (`--report`).
nlohmann::json turbine_run_report(std::uint32_t turbine_id, const monitor::TurbineMonitor& m,
                                  const std::array<std::uint64_t, monitor::kAlarmKindCount>& raised_count);

}  // namespace windpitch::messages
