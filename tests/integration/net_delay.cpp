// net_delay: holds every packet of an NFQUEUE queue for a delay with uniform
// jitter, then lets it go (what `tc qdisc ... netem delay D J` does, for
// kernels built without netem: packets may overtake each other, as with
// netem's jitter). For the bad-network test, in a namespace of its own:
//
//   iptables -A OUTPUT -o wp0 -j NFQUEUE --queue-num Q --queue-bypass
//   net_delay --queue Q --delay-ms 5 --jitter-ms 2
//
// --queue-bypass lets traffic through unhindered while nothing listens.
// SIGTERM or SIGINT: every packet held is let go, then it exits.

// glibc's netinet/in.h before the kernel's linux/in.h (which linux/netfilter.h includes)
#include <arpa/inet.h>
#include <netinet/in.h>
// clang-format off
#include <linux/netfilter.h>
#include <libnetfilter_queue/libnetfilter_queue.h>
// clang-format on
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <queue>
#include <random>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

volatile sig_atomic_t stop = 0;
void on_signal(int) { stop = 1; }

struct Held {
  Clock::time_point release;
  std::uint32_t id;
  bool operator>(const Held& o) const { return release > o.release; }
};

struct Delay {
  std::chrono::microseconds mean{5000}, jitter{2000};
  std::mt19937_64 random{1};
  std::priority_queue<Held, std::vector<Held>, std::greater<Held>> held;

  Clock::time_point release_time() {
    std::uniform_int_distribution<long> spread(-jitter.count(), jitter.count());
    return Clock::now() + std::chrono::microseconds(std::max(0L, mean.count() + spread(random)));
  }
};

int on_packet(nfq_q_handle*, nfgenmsg*, nfq_data* packet, void* data) {
  auto* delay = static_cast<Delay*>(data);
  const nfqnl_msg_packet_hdr* header = nfq_get_msg_packet_hdr(packet);
  if (header != nullptr) delay->held.push({delay->release_time(), ntohl(header->packet_id)});
  return 0;
}

int usage(const char* why) {
  std::fprintf(stderr, "net_delay: %s\nusage: net_delay --queue N --delay-ms D --jitter-ms J [--seed S]\n", why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Delay delay;
  int queue = -1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    char* end = nullptr;
    const double value = std::strtod(argv[i + 1], &end);
    if (*end != '\0' || value < 0) return usage(("bad value for " + key).c_str());
    if (key == "--queue") queue = static_cast<int>(value);
    else if (key == "--delay-ms") delay.mean = std::chrono::microseconds(static_cast<long>(value * 1000));
    else if (key == "--jitter-ms") delay.jitter = std::chrono::microseconds(static_cast<long>(value * 1000));
    else if (key == "--seed") delay.random.seed(static_cast<std::uint64_t>(value));
    else return usage(("unknown option " + key).c_str());
  }
  if (queue < 0 || argc % 2 == 0) return usage("--queue is required, every option takes a value");

  nfq_handle* handle = nfq_open();
  if (handle == nullptr) return usage("cannot open netfilter queue (root, and a kernel with NFQUEUE?)");
  nfq_q_handle* q = nfq_create_queue(handle, static_cast<std::uint16_t>(queue), &on_packet, &delay);
  if (q == nullptr || nfq_set_mode(q, NFQNL_COPY_META, 0) < 0) return usage("cannot bind the queue");
  nfq_set_queue_maxlen(q, 65536);
  const int fd = nfq_fd(handle);
  signal(SIGTERM, on_signal);
  signal(SIGINT, on_signal);
  std::fprintf(stderr, "net_delay: queue %d, %.1f ms +- %.1f ms\n", queue, delay.mean.count() / 1000.0,
               delay.jitter.count() / 1000.0);

  std::vector<char> buffer(1 << 16);
  std::uint64_t passed = 0;
  while (!stop) {
    int timeout_ms = 100;
    if (!delay.held.empty()) {
      const auto wait = std::chrono::duration_cast<std::chrono::microseconds>(delay.held.top().release - Clock::now());
      timeout_ms = static_cast<int>(std::clamp<long>((wait.count() + 999) / 1000, 0, 100));
    }
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) > 0) {
      const ssize_t n = ::recv(fd, buffer.data(), buffer.size(), MSG_DONTWAIT);
      if (n > 0) nfq_handle_packet(handle, buffer.data(), static_cast<int>(n));
    }
    while (!delay.held.empty() && delay.held.top().release <= Clock::now()) {
      nfq_set_verdict(q, delay.held.top().id, NF_ACCEPT, 0, nullptr);
      delay.held.pop();
      ++passed;
    }
  }
  for (; !delay.held.empty(); delay.held.pop()) nfq_set_verdict(q, delay.held.top().id, NF_ACCEPT, 0, nullptr);
  std::fprintf(stderr, "net_delay: %llu packets delayed\n", static_cast<unsigned long long>(passed));
  nfq_destroy_queue(q);
  nfq_close(handle);
  return 0;
}
