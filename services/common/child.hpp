#pragma once
// A child process started with posix_spawn (no shell): the one way windpitch
// starts another program (windpitch up's services, windpitch bench's runs,
// the plotting tool, the multi-process tests). Never in a per-sample path.

#include <sys/resource.h>
#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace windpitch::services {

struct ChildOptions {
  enum class Output {
    inherit,      // the child writes where this process does
    pipe_stdout,  // stdout to a pipe this process reads; stderr inherited
    pipe_both,    // stdout and stderr to one pipe
    file_both,    // stdout and stderr to `output_file`, truncated
  };
  Output output = Output::inherit;
  std::string output_file;
  std::vector<std::string> extra_env;  // "K=V", after this process's environment
  bool search_path = false;            // argv[0] looked up on PATH
};

class ChildProcess {
 public:
  // Throws std::runtime_error naming argv[0] when it cannot be started.
  ChildProcess(const std::vector<std::string>& argv, const ChildOptions& options);
  ~ChildProcess();  // a child still running is terminated
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&&) = delete;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }

  // The pipe: its read end (-1 without one, or once it is closed), what is
  // there now read into the buffer (false at its end: the pipe is closed),
  // the buffer's next whole line, and a line waited for up to `timeout`.
  int output_fd() const { return output_fd_; }
  bool read_available();
  std::optional<std::string> buffered_line();
  std::optional<std::string> read_line(std::chrono::milliseconds timeout);
  std::string drain_output();  // everything not yet read, and what is in the pipe now

  // The exit: reaped if it has ended (false while it runs), waited for up to
  // `timeout`, or for good. exit_code() is the status, 128 + N if signal N
  // ended it; raw_status() is waitpid's; usage() its CPU (wait4).
  bool poll_exit();
  std::optional<int> wait(std::chrono::milliseconds timeout);
  int wait();
  bool running() const { return pid_ > 0 && !raw_status_; }
  std::optional<int> exit_code() const;
  std::optional<int> raw_status() const { return raw_status_; }
  const rusage& usage() const { return usage_; }

  void signal(int sig) const;
  // SIGTERM, then SIGKILL if it has not ended after `grace`; true if SIGTERM sufficed.
  bool terminate(std::chrono::milliseconds grace = std::chrono::seconds(2));

 private:
  pid_t pid_ = -1;
  int output_fd_ = -1;
  std::string buffer_;
  std::optional<int> raw_status_;
  rusage usage_{};
};

}  // namespace windpitch::services
