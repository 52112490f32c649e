#include "child.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <utility>

extern char** environ;

namespace windpitch::services {
namespace {

// posix_spawn's file actions, destroyed on every path.
struct FileActions {
  posix_spawn_file_actions_t actions;
  FileActions() { posix_spawn_file_actions_init(&actions); }
  ~FileActions() { posix_spawn_file_actions_destroy(&actions); }
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;
};

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const ChildOptions& options) {
  if (argv.empty()) throw std::runtime_error("no program to start");
  using Output = ChildOptions::Output;
  int fds[2] = {-1, -1};
  const bool piped = options.output == Output::pipe_stdout || options.output == Output::pipe_both;
  if (piped && pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe: " + std::string(std::strerror(errno)));
  FileActions files;
  if (piped) {
    posix_spawn_file_actions_adddup2(&files.actions, fds[1], STDOUT_FILENO);
    if (options.output == Output::pipe_both) posix_spawn_file_actions_adddup2(&files.actions, fds[1], STDERR_FILENO);
  } else if (options.output == Output::file_both) {
    posix_spawn_file_actions_addopen(&files.actions, STDOUT_FILENO, options.output_file.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&files.actions, STDOUT_FILENO, STDERR_FILENO);
  }
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::vector<std::string> env_storage;
  std::vector<char*> env;
  char** envp = environ;
  if (!options.extra_env.empty()) {
    for (char** e = environ; *e != nullptr; ++e) env_storage.emplace_back(*e);
    env_storage.insert(env_storage.end(), options.extra_env.begin(), options.extra_env.end());
    for (std::string& e : env_storage) env.push_back(e.data());
    env.push_back(nullptr);
    envp = env.data();
  }
  const int rc = options.search_path ? posix_spawnp(&pid_, args[0], &files.actions, nullptr, args.data(), envp)
                                     : posix_spawn(&pid_, args[0], &files.actions, nullptr, args.data(), envp);
  if (piped) close(fds[1]);
  if (rc != 0) {
    if (piped) close(fds[0]);
    pid_ = -1;
    throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(rc));
  }
  output_fd_ = piped ? fds[0] : -1;
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : pid_(std::exchange(other.pid_, -1)),
      output_fd_(std::exchange(other.output_fd_, -1)),
      buffer_(std::move(other.buffer_)),
      raw_status_(other.raw_status_),
      usage_(other.usage_) {}

ChildProcess::~ChildProcess() {
  if (running()) terminate();
  if (output_fd_ >= 0) close(output_fd_);
}

bool ChildProcess::read_available() {
  if (output_fd_ < 0) return false;
  char chunk[4096];
  const ssize_t n = read(output_fd_, chunk, sizeof chunk);
  if (n > 0) {
    buffer_.append(chunk, static_cast<std::size_t>(n));
    return true;
  }
  if (n < 0 && errno == EINTR) return true;
  close(output_fd_);
  output_fd_ = -1;
  return false;
}

std::optional<std::string> ChildProcess::buffered_line() {
  const auto nl = buffer_.find('\n');
  if (nl == std::string::npos) return std::nullopt;
  std::string line = buffer_.substr(0, nl);
  buffer_.erase(0, nl + 1);
  return line;
}

std::optional<std::string> ChildProcess::read_line(std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (auto line = buffered_line()) return line;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
    if (left.count() <= 0 || output_fd_ < 0) return std::nullopt;
    pollfd p{output_fd_, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
    if (!read_available()) return std::nullopt;  // the child closed its end
  }
}

std::string ChildProcess::drain_output() {
  pollfd p{output_fd_, POLLIN, 0};
  while (output_fd_ >= 0 && poll(&p, 1, 0) > 0 && read_available()) {
  }
  return std::exchange(buffer_, {});
}

bool ChildProcess::poll_exit() {
  if (raw_status_) return true;
  if (pid_ <= 0) return false;
  int status = 0;
  rusage usage{};
  if (wait4(pid_, &status, WNOHANG, &usage) != pid_) return false;
  raw_status_ = status;
  usage_ = usage;
  return true;
}

std::optional<int> ChildProcess::wait(std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!poll_exit()) {
    if (pid_ <= 0 || std::chrono::steady_clock::now() >= until) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));  // polls a child's exit, not discovery
  }
  return exit_code();
}

int ChildProcess::wait() {
  if (pid_ <= 0) return 127;
  while (!raw_status_) {
    int status = 0;
    rusage usage{};
    const pid_t r = wait4(pid_, &status, 0, &usage);
    if (r == pid_) {
      raw_status_ = status;
      usage_ = usage;
    } else if (r < 0 && errno != EINTR) {
      return 127;
    }
  }
  return *exit_code();
}

std::optional<int> ChildProcess::exit_code() const {
  if (!raw_status_) return std::nullopt;
  if (WIFEXITED(*raw_status_)) return WEXITSTATUS(*raw_status_);
  return WIFSIGNALED(*raw_status_) ? 128 + WTERMSIG(*raw_status_) : 127;
}

void ChildProcess::signal(int sig) const {
  if (running()) kill(pid_, sig);
}

bool ChildProcess::terminate(std::chrono::milliseconds grace) {
  if (!running()) return true;
  kill(pid_, SIGTERM);
  if (wait(grace)) return true;
  kill(pid_, SIGKILL);
  wait();
  return false;
}

}  // namespace windpitch::services
