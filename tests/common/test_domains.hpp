#pragma once
// DDS domains and TCP ports for a test, taken from a pool with file locks, as
// tests/common/test_domains.py takes them (the same lock directory, the same
// pool: tests/common/test_pool): tests ctest runs in parallel, or two checkouts tested on one
// machine, never share one, and no table of them is kept by hand. A lock is
// held until the test's process ends; the children it starts are handed the
// number. A domain some process still has a socket on is passed over.

namespace windpitch::test {

int take_domain();  // of tests/common/test_pool's domains, no socket on its ports
int take_port();    // of its ports, nothing listening on 127.0.0.1 when taken

// A UDP port of the domain's (RTPS: 7400 + 250 * domain, 250 of them) some
// process of this network namespace has a socket on, 0 if none: a child that
// outlived its test holds no lock but may still be on the domain.
int socket_on_domain(int domain);

}  // namespace windpitch::test
