#pragma once
// DDS domains and TCP ports for a test, taken from a pool with file locks, as
// tests/common/test_domains.py takes them (the same lock directory, the same
// pool: tests/common/test_pool): tests ctest runs in parallel, or two checkouts tested on one
// machine, never share one, and no table of them is kept by hand. A lock is
// held until the test's process ends; the children it starts are handed the
// number.

namespace windpitch::test {

int take_domain();  // of tests/common/test_pool's domains
int take_port();    // of its ports, nothing listening on 127.0.0.1 when taken

}  // namespace windpitch::test
