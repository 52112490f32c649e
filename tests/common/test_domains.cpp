#include "common/test_domains.hpp"

#include <fcntl.h>
#include <netinet/in.h>
#include <sys/file.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "windpitch/bus/vendor.hpp"

namespace windpitch::test {
namespace {

constexpr const char* kEphemeralPortRange = "/proc/sys/net/ipv4/ip_local_port_range";

std::string lock_dir() {
  const char* dir = std::getenv("WINDPITCH_TEST_LOCK_DIR");
  return dir != nullptr ? dir : "/tmp/windpitch-test-locks";
}

// The numbers of `kind` ("domains", "ports") that tests/common/test_pool lists.
std::vector<int> pool(const std::string& kind) {
  std::ifstream in(WINDPITCH_TEST_POOL);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(kind + ":", 0) != 0) continue;
    std::vector<int> numbers;
    std::istringstream items(line.substr(kind.size() + 1));
    for (std::string item; items >> item;) {
      const std::size_t dash = item.find('-');
      const int first = std::stoi(item.substr(0, dash));
      const int last = dash == std::string::npos ? first : std::stoi(item.substr(dash + 1));
      for (int n = first; n <= last; ++n) numbers.push_back(n);
    }
    return numbers;
  }
  throw std::runtime_error(std::string(WINDPITCH_TEST_POOL) + ": no " + kind);
}

// The kernel's ephemeral UDP/TCP ports, first and last (Linux: 32768-60999
// unless set otherwise).
std::pair<int, int> ephemeral_ports() {
  std::ifstream in(kEphemeralPortRange);
  int first = 0, last = 0;
  if (!(in >> first >> last)) throw std::runtime_error(std::string("cannot read ") + kEphemeralPortRange);
  return {first, last};
}

// The first number of the pool whose lock this process takes (in a random
// order, so that parallel tests rarely try the same one first) and that is
// usable; its lock file stays open until the process ends.
int take(const char* kind, std::vector<int> order, const std::function<bool(int)>& usable) {
  const std::string dir = lock_dir();
  std::filesystem::create_directories(dir);
  std::shuffle(order.begin(), order.end(), std::mt19937(std::random_device{}()));
  for (int n : order) {
    const std::string path = dir + "/" + kind + "-" + std::to_string(n) + ".lock";
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0 && usable(n)) return n;  // fd kept open: the lock is held
    ::close(fd);
  }
  throw std::runtime_error(std::string("no free ") + kind + " of " + WINDPITCH_TEST_POOL + " (locks in " + dir + ")");
}

// The local ports of this network namespace's UDP sockets.
std::vector<int> bound_udp_ports() {
  std::vector<int> ports;
  for (const char* table : {"/proc/net/udp", "/proc/net/udp6"}) {
    std::ifstream in(table);
    std::string row;
    std::getline(in, row);  // the heading
    while (std::getline(in, row)) {
      std::istringstream fields(row);
      std::string slot, local;
      if (!(fields >> slot >> local)) continue;
      ports.push_back(std::stoi(local.substr(local.rfind(':') + 1), nullptr, 16));
    }
  }
  return ports;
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

std::vector<int> pool_domains() {
  const auto [first, last] = ephemeral_ports();
  std::vector<int> domains;
  for (int domain : pool("domains")) {
    if (!bus::domain_ports(domain).overlaps(first, last)) domains.push_back(domain);
  }
  if (domains.empty()) {
    throw std::runtime_error(std::string(WINDPITCH_TEST_POOL) + ": every domain has ports in the ephemeral range " +
                             std::to_string(first) + "-" + std::to_string(last) + " (" + kEphemeralPortRange + ")");
  }
  return domains;
}

int socket_on_domain(int domain) {
  for (int port : bound_udp_ports()) {
    if (bus::domain_ports(domain).contains(port)) return port;
  }
  return 0;
}

int take_domain() {
  return take("domain", pool_domains(), [](int domain) {
    const int port = socket_on_domain(domain);
    if (port != 0) {
      std::fprintf(stderr, "test_domains: domain %d passed over: UDP port %d in use (a process left from an earlier "
                           "test?)\n", domain, port);
    }
    return port == 0;
  });
}

int take_port() { return take("port", pool("ports"), bindable); }

}  // namespace windpitch::test
