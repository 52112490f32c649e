"""DDS domains and TCP ports for a test, taken from a pool with file locks:
tests that ctest runs in parallel, or two checkouts tested on one machine,
never share one, and no table of them is kept by hand. A lock is held until
the test's process ends (its file descriptor closes, also on a crash); the
children it starts are handed the number. A domain some process still has
a socket on (a child that outlived its test, which no lock shows) is passed
over, and said so on stderr.

    from test_domains import take_domain, take_port
    domain = take_domain()          # an int of the pool (tests/common/test_pool) clear of ephemeral ports
    first = take_domains(4)         # the first of 4 consecutive domains of the pool
    port = take_port()              # a TCP port of the pool on 127.0.0.1, free now

A test whose command line is fixed (Node, a shipped script) takes its numbers
with tests/common/pooled.py instead.
"""

import fcntl
import os
import random
import socket
import sys

LOCK_DIR = os.environ.get("WINDPITCH_TEST_LOCK_DIR", "/tmp/windpitch-test-locks")
POOL_FILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "test_pool")


def _pool(kind):
    """The numbers of `kind` (domains, ports) the pool file lists."""
    for line in open(POOL_FILE):
        if line.startswith(kind + ":"):
            numbers = []
            for item in line.split(":", 1)[1].split():
                first, _, last = item.partition("-")
                numbers += range(int(first), int(last or first) + 1)
            return numbers
    raise RuntimeError(f"{POOL_FILE}: no {kind}")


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
    raise RuntimeError(f"no free {kind} of {POOL_FILE} (locks in {LOCK_DIR})")


def _bound_udp_ports():
    """The local ports of this network namespace's UDP sockets."""
    ports = set()
    for table in ("/proc/net/udp", "/proc/net/udp6"):
        try:
            rows = open(table).readlines()[1:]
        except OSError:
            continue
        ports.update(int(row.split()[1].rsplit(":", 1)[1], 16) for row in rows)
    return ports


def domain_ports(domain):
    """The UDP ports RTPS gives a domain: 7400 + 250 * domain, 250 of them."""
    return range(7400 + 250 * domain, 7400 + 250 * domain + 250)


EPHEMERAL_PORT_RANGE = "/proc/sys/net/ipv4/ip_local_port_range"


def pool_domains():
    """The pool's domains whose ports all lie outside the kernel's ephemeral
    port range. Any process's socket may be bound to an ephemeral port, and
    one on another domain's discovery port joins that domain: Cyclone DDS
    0.10 reads its transmit socket, and takes a Fast DDS 2.9 participant in
    whatever its domain (Fast DDS announces none)."""
    first, last = (int(n) for n in open(EPHEMERAL_PORT_RANGE).read().split())
    domains = [d for d in _pool("domains") if domain_ports(d)[-1] < first or domain_ports(d)[0] > last]
    if not domains:
        raise RuntimeError(f"{POOL_FILE}: every domain has ports in the ephemeral range {first}-{last} "
                           f"({EPHEMERAL_PORT_RANGE})")
    return domains


def _quiet(domain):
    """No socket on the domain's ports."""
    used = sorted(set(domain_ports(domain)) & _bound_udp_ports())
    if used:
        print(f"test_domains: domain {domain} passed over: UDP port(s) {used} in use "
              "(a process left from an earlier test?)", file=sys.stderr)
    return not used


def take_domain():
    """A DDS domain no other test holds and no process uses."""
    return _take("domain", pool_domains(), _quiet)


def take_domains(count):
    """The first of `count` consecutive DDS domains of the pool, all held (for
    a command that numbers its runs from a first domain)."""
    numbers = set(pool_domains())
    firsts = [n for n in numbers if all(n + k in numbers for k in range(count))]
    for first in random.SystemRandom().sample(firsts, len(firsts)):
        taken = []
        for k in range(count):
            try:
                taken.append(_take("domain", [first + k], _quiet))
            except RuntimeError:
                break
        if len(taken) == count:
            return first
        for _ in taken:  # a block not wholly free: give back what was taken of it
            _held.pop().close()
    raise RuntimeError(f"no {count} consecutive free domains of {POOL_FILE} (locks in {LOCK_DIR})")


def held_lock_files():
    """The file descriptors of the locks this process holds."""
    return [f.fileno() for f in _held]


def _bindable(port):
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        try:
            s.bind(("127.0.0.1", port))
            return True
        except OSError:
            return False


def take_port():
    """A TCP port on 127.0.0.1 that no other test holds and nothing listens on now."""
    return _take("port", _pool("ports"), _bindable)
