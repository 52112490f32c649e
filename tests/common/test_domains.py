"""DDS domains and TCP ports for a test, taken from a pool with file locks:
tests that ctest runs in parallel, or two checkouts tested on one machine,
never share one, and no table of them is kept by hand. A lock is held until
the test's process ends (its file descriptor closes, also on a crash); the
children it starts are handed the number.

    from test_domains import take_domain, take_port
    domain = take_domain()          # an int of DOMAINS
    port = take_port()              # a TCP port of PORTS on 127.0.0.1, free now
"""

import fcntl
import os
import random
import socket

LOCK_DIR = os.environ.get("WINDPITCH_TEST_LOCK_DIR", "/tmp/windpitch-test-locks")
# The pool. Domain 0 is every user's default and Fast DDS's port arithmetic
# ends at 232; until every test takes its domain here, the pool is the range
# tests/README.md keeps for it, apart from the domains still given by hand.
DOMAINS = range(94, 100)
PORTS = range(18494, 18500)

_held = []  # the open lock files: closing one frees its number


def _take(kind, numbers, usable=lambda n: True):
    os.makedirs(LOCK_DIR, exist_ok=True)
    order = list(numbers)
    random.SystemRandom().shuffle(order)  # parallel tests rarely try the same number first
    for n in order:
        f = open(os.path.join(LOCK_DIR, f"{kind}-{n}.lock"), "a")
        try:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            f.close()
            continue
        if usable(n):
            _held.append(f)
            return n
        f.close()
    raise RuntimeError(f"no free {kind} in {numbers.start}..{numbers.stop - 1} (locks in {LOCK_DIR})")


def take_domain():
    """A DDS domain no other test holds."""
    return _take("domain", DOMAINS)


def _bindable(port):
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        try:
            s.bind(("127.0.0.1", port))
            return True
        except OSError:
            return False


def take_port():
    """A TCP port on 127.0.0.1 that no other test holds and nothing listens on now."""
    return _take("port", PORTS, _bindable)
