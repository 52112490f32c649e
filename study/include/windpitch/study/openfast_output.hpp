#pragma once
// A run's time series as OpenFAST writes its text output (ServoDyn-era
// OutFileFmt = 1, a .out file): a header, a row of OpenFAST's channel names,
// a row of their units, then one tab-separated row per sample, so that the
// tools that read OpenFAST's runs (openfast_toolbox, pCrunch, a MATLAB
// reader) read ours. The channels are the true state, as OpenFAST's are.

#include <cstdio>
#include <string>

#include "windpitch/study/closed_loop.hpp"

namespace windpitch::study {

void write_openfast_header(std::FILE* f, const std::string& description);
bool write_openfast_row(std::FILE* f, const study::SampleRecord& r);

}  // namespace windpitch::study
