#pragma once
// Where the shipped config/ directory is: $WINDPITCH_CONFIG_DIR, an installed
// share/windpitch/config beside the executable (or beside the shared library
// this code is linked into: the DISCON library in OpenFAST), or the source
// tree's.

#include <string>
#include <vector>

namespace windpitch {

// The path of `relative` (e.g. "scenarios/fault_free.yaml") in the config
// directory; `relative` itself when it names an existing file.
std::string config_file(const std::string& relative);

// The config directories, most specific first (for messages).
std::vector<std::string> config_dirs();

}  // namespace windpitch
