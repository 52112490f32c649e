#!/usr/bin/env python3
"""Runs a command with DDS domains and TCP ports of the test pool in its
arguments, for tests whose command line is fixed (Node, a shipped script):

    pooled.py COMMAND [ARG ...]

where an argument @domain becomes a domain of the pool, @domains:N the first
of N consecutive ones, and @port a TCP port; each distinct, each held (by the
lock files, passed on to COMMAND, which this process becomes) until COMMAND
ends. An argument may hold one inside it (--domain=@domain).
"""

import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from test_domains import held_lock_files, take_domain, take_domains, take_port  # noqa: E402

PLACEHOLDER = re.compile(r"@domains:(\d+)|@domain\b|@port\b")


def substitute(match):
    if match.group(1):
        return str(take_domains(int(match.group(1))))
    return str(take_domain() if match.group(0) == "@domain" else take_port())


def main():
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    argv = [PLACEHOLDER.sub(substitute, a) for a in sys.argv[1:]]
    for fd in held_lock_files():
        os.set_inheritable(fd, True)
    print("pooled:", " ".join(argv), flush=True)
    os.execvp(argv[0], argv)


if __name__ == "__main__":
    sys.exit(main())
