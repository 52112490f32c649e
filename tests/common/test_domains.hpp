#pragma once
// DDS domains and TCP ports for a test, taken from a pool with file locks, as
// tests/common/test_domains.py takes them (the same lock directory, the same
// pool: tests/common/test_pool): tests ctest runs in parallel, or two checkouts tested on one
// machine, never share one, and no table of them is kept by hand. A lock is
// held until the test's process ends; the children it starts are handed the
// number. A domain some process still has a socket on is passed over.

#include <vector>

namespace windpitch::test {

int take_domain();  // of pool_domains(), no socket on its ports
int take_port();    // of the pool's ports, nothing listening on 127.0.0.1 when taken

// The domains of tests/common/test_pool whose ports (RTPS: 7400 + 250 *
// domain, 250 of them) all lie outside the kernel's ephemeral port range
// (/proc/sys/net/ipv4/ip_local_port_range). Any process's socket may be
// bound to an ephemeral port, and one on another domain's discovery port
// joins that domain: Cyclone DDS 0.10 reads its transmit socket, and takes a
// Fast DDS 2.9 participant in whatever its domain (Fast DDS announces none).
std::vector<int> pool_domains();

// A UDP port of the domain's (RTPS: 7400 + 250 * domain, 250 of them) some
// process of this network namespace has a socket on, 0 if none: a child that
// outlived its test holds no lock but may still be on the domain.
int socket_on_domain(int domain);

}  // namespace windpitch::test
