// The pool passes over a domain a process still has a socket on (one that
// outlived its test holds no lock). Domain 231 is outside the pool (test_pool
// says why), so no test is on it while this one binds its last port.

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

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

}  // namespace
