#pragma once
// Runs another program (found on PATH) with its arguments, no shell, and
// waits for it: for offline helpers such as the plotting tool, never in a
// per-sample path.

#include <string>
#include <vector>

namespace windpitch::services {

// The program's exit status; 127 if it could not be started, 128 + N if
// signal N ended it.
int run_program(const std::vector<std::string>& args);

}  // namespace windpitch::services
