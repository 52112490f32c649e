#include "common/test_domains.hpp"

#include <fcntl.h>
#include <netinet/in.h>
#include <sys/file.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace windpitch::test {
namespace {

std::string lock_dir() {
  const char* dir = std::getenv("WINDPITCH_TEST_LOCK_DIR");
  return dir != nullptr ? dir : "/tmp/windpitch-test-locks";
}

// The first number of [first, last] whose lock this process takes (in a
// random order, so that parallel tests rarely try the same one first) and
// that is usable; its lock file stays open until the process ends.
int take(const char* kind, int first, int last, const std::function<bool(int)>& usable) {
  const std::string dir = lock_dir();
  std::filesystem::create_directories(dir);
  std::vector<int> order(static_cast<std::size_t>(last - first + 1));
  std::iota(order.begin(), order.end(), first);
  std::shuffle(order.begin(), order.end(), std::mt19937(std::random_device{}()));
  for (int n : order) {
    const std::string path = dir + "/" + kind + "-" + std::to_string(n) + ".lock";
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0 && usable(n)) return n;  // fd kept open: the lock is held
    ::close(fd);
  }
  throw std::runtime_error(std::string("no free ") + kind + " in " + std::to_string(first) + ".." +
                           std::to_string(last) + " (locks in " + dir + ")");
}

bool bindable(int port) {
  const int s = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (s < 0) return false;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  ::close(s);
  return ok;
}

}  // namespace

int take_domain() {
  return take("domain", 94, 99, [](int) { return true; });  // as test_domains.py's DOMAINS
}

int take_port() { return take("port", 18494, 18499, bindable); }  // as test_domains.py's PORTS

}  // namespace windpitch::test
