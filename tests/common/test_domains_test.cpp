// The pool passes over a domain a process still has a socket on (one that
// outlived its test holds no lock). Domain 231 is outside the pool (test_pool
// says why), so no test is on it while this one binds its last port.

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fstream>

#include "common/test_domains.hpp"

namespace {

TEST(TestDomains, ADomainWithASocketOnItsPortsIsInUse) {
  const int domain = 231;  // outside the pool: no test takes it
  const int last_port = 7400 + 250 * domain + 249;
  ASSERT_EQ(windpitch::test::socket_on_domain(domain), 0);
  const int s = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  ASSERT_GE(s, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(last_port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  EXPECT_EQ(windpitch::test::socket_on_domain(domain), last_port);
  EXPECT_EQ(windpitch::test::socket_on_domain(domain + 1), 0);  // 231's last port, not 232's (also outside the pool)
  ::close(s);
  EXPECT_EQ(windpitch::test::socket_on_domain(domain), 0);
}

// No port of a pool domain can be any socket's ephemeral port: one on another
// domain's discovery port crossed domains (tests/README.md, run 4 on 7d0f66e).
TEST(TestDomains, NoPortOfAPoolDomainIsEphemeral) {
  std::ifstream range("/proc/sys/net/ipv4/ip_local_port_range");
  int first_ephemeral = 0, last_ephemeral = 0;
  ASSERT_TRUE(range >> first_ephemeral >> last_ephemeral);
  const std::vector<int> domains = windpitch::test::pool_domains();
  EXPECT_FALSE(domains.empty());
  for (int domain : domains) {
    for (int port = 7400 + 250 * domain; port < 7400 + 250 * domain + 250; ++port) {
      ASSERT_TRUE(port < first_ephemeral || port > last_ephemeral)
          << "domain " << domain << " has port " << port << " in the ephemeral range " << first_ephemeral << "-"
          << last_ephemeral;
    }
  }
}

}  // namespace
