#pragma once
// A service's run report (--report FILE): what its last log lines say, as
// one JSON object for the programs that watch it (windpitch bench, windpitch
// up, the tests), so that nothing parses log lines. Written once, at exit.

#include <string>

#include <nlohmann/json.hpp>

#include "windpitch/latency_histogram.hpp"

namespace windpitch::services {

// {count, p50, p90, p99, p99.9, max}, the times in microseconds.
nlohmann::json percentiles_us(const LatencyPercentiles& p);

// Writes `report` to `path`; a failure is logged, not thrown (the run is done).
void write_run_report(const std::string& path, const nlohmann::json& report);

}  // namespace windpitch::services
