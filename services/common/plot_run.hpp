#pragma once
// The paper's figures for a run directory, drawn by tools/plot with Debian's
// python3-matplotlib (`windpitch sim --plot`, `windpitch record --plot`).

#include <string>

namespace windpitch::services {

// The figures for the run in `dir` (and Figure 10 against `compare_dir` if
// given); the plotter's exit status, with a message on stderr if not 0.
int plot_run(const std::string& dir, const std::string& compare_dir);

}  // namespace windpitch::services
