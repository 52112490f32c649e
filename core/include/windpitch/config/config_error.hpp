#pragma once
// A configuration file that cannot be used: its message names the file, the
// line and the key ("monitor.yaml:12: window_s: must be > 0, got -1"), and
// every command ends on it with exit status 2.

#include <stdexcept>

namespace windpitch::config {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace windpitch::config
