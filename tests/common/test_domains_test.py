#!/usr/bin/env python3
"""The pool passes over a domain a process still has a socket on (one that
outlived its test holds no lock), and takes it once the socket is gone. It
hands out no domain with a port in the kernel's ephemeral range (a socket
there crossed domains: tests/README.md, run 4 on 7d0f66e).
Domain 231 is outside the pool (test_pool says why): no test is on it while
this one binds its last port. Its own lock directory, so that no other
test's locks matter."""

import os
import socket
import sys
import tempfile

DOMAIN = 231  # outside the pool: no test takes it


def main():
    os.environ["WINDPITCH_TEST_LOCK_DIR"] = tempfile.mkdtemp(prefix="windpitch-test-locks-")
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import test_domains
    failures = []
    first, last = (int(n) for n in open("/proc/sys/net/ipv4/ip_local_port_range").read().split())
    for domain in test_domains.pool_domains():
        ephemeral = [p for p in range(7400 + 250 * domain, 7650 + 250 * domain) if first <= p <= last]
        if ephemeral:
            failures.append(f"the pool holds domain {domain}, whose ports {ephemeral[0]}-{ephemeral[-1]} are ephemeral")
    test_domains._pool = lambda kind: [DOMAIN]  # a pool of that one domain
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", test_domains.domain_ports(DOMAIN)[-1]))
        try:
            failures.append(f"took domain {test_domains.take_domain()} with a socket on its port {s.getsockname()[1]}")
        except RuntimeError:
            pass
    try:
        if test_domains.take_domain() != DOMAIN:
            failures.append("took another domain than the pool's one")
    except RuntimeError as e:
        failures.append(f"did not take the domain once its socket was closed: {e}")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
