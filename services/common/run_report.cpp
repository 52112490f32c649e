#include "run_report.hpp"

#include <fstream>

#include "log.hpp"

namespace windpitch::services {

nlohmann::json percentiles_us(const LatencyPercentiles& p) {
  return {{"count", p.count},        {"p50", p.p50_s * 1e6},   {"p90", p.p90_s * 1e6},
          {"p99", p.p99_s * 1e6},    {"p99.9", p.p999_s * 1e6}, {"max", p.max_s * 1e6}};
}

void write_run_report(const std::string& path, const nlohmann::json& report) {
  std::ofstream out(path);
  out << report.dump(2) << "\n";
  if (!out.flush()) log::error("cannot write the run report %s", path.c_str());
}

}  // namespace windpitch::services
