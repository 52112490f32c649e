#pragma once
// A child process for multi-process tests: started with posix_spawn, its
// stdout read line by line with a timeout, killed if still running when the
// object goes.

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace windpitch::test {

class ChildProcess {
 public:
  // Starts argv[0] with the arguments and the extra environment ("K=V").
  explicit ChildProcess(const std::vector<std::string>& argv, const std::vector<std::string>& extra_env = {});
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // The next line the child printed on stdout, or nothing by the timeout.
  std::optional<std::string> read_line(std::chrono::milliseconds timeout);
  // The exit code (128 + signal if killed), or nothing by the timeout.
  std::optional<int> wait(std::chrono::milliseconds timeout);
  void terminate();  // SIGTERM, then SIGKILL after 2 s
  // Everything printed on stdout and not yet read.
  std::string drain_output();
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  std::string buffer_;
  std::optional<int> exit_code_;
};

}  // namespace windpitch::test
