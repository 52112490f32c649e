#pragma once
// The files of a run, as `windpitch sim`, `montecarlo` and `record` write
// them: timeseries.csv (one row per sample) and summary.json.

#include <cstdio>

#include <nlohmann/json.hpp>

#include "windpitch/plant/setup.hpp"
#include "windpitch/study/closed_loop.hpp"

namespace windpitch::study {

// One row per sample; the header first. The writer returns false on a failed
// write.
void write_timeseries_header(std::FILE* f);
bool write_timeseries_row(std::FILE* f, const SampleRecord& r);

// What summary.json says of a run's samples on `turbine` (windpitch sim and
// windpitch record; each adds what it knows of the run).
nlohmann::json run_summary_json(const RunSummary& s, const RunLimits& limits,
                                const plant::TurbineSetup& turbine);

}  // namespace windpitch::study
