#pragma once
// A child process for multi-process tests: windpitch's own (services/common/
// child.hpp) with its stdout piped to the test, read line by line with a
// timeout; stderr is the test's. Terminated if still running when the
// object goes.

#include <string>
#include <vector>

#include "common/child.hpp"

namespace windpitch::test {

class ChildProcess : public services::ChildProcess {
 public:
  // Starts argv[0] with the arguments and the extra environment ("K=V").
  explicit ChildProcess(const std::vector<std::string>& argv, const std::vector<std::string>& extra_env = {})
      : services::ChildProcess(argv, {services::ChildOptions::Output::pipe_stdout, "", extra_env, false}) {}
};

}  // namespace windpitch::test
