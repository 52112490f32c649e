#pragma once
// What `windpitch sim` and `windpitch montecarlo` share: the law's parameter
// file for a noise set, the command delay option, and the time series' CSV.

#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "windpitch/study/closed_loop.hpp"

namespace windpitch::services {

// `override` if given; else controller/LAW_setN.yaml where the config has one
// (the law's estimators matched to that set's sensor noise), else the law's
// default file.
std::string law_file_for(const std::string& law, int noise_set, const std::string& override_file);

// --command-delay: the scenario's command_delay_samples, overridden.
void add_command_delay_option(CLI::App& cmd, int& samples);

// One row per sample; the header first. The writer returns false on a failed
// write.
void write_timeseries_header(std::FILE* f);
bool write_timeseries_row(std::FILE* f, const study::SampleRecord& r);

}  // namespace windpitch::services
