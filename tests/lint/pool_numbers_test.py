#!/usr/bin/env python3
"""No DDS domain or TCP port of a test is kept by hand: every one in tests/
comes from the pool (tests/common/test_pool, through test_domains or
pooled.py). A number written where a domain or a port is given fails here,
unless its line says why it is outside the pool (`outside the pool:`, for
example domain 0 inside a network namespace of the test's own). The
CMake files are read too: no domain or port among a test's arguments.

usage: pool_numbers_test.py TESTS_DIR
"""

import os
import re
import sys

from test_sources import source_lines

HAND_KEPT = re.compile(
    r"""--domain["',\s]+"?[1-9]"""             # "--domain", "42" / --domain 42
    r"""|\bdomain\s*=\s*[1-9]"""                # domain = 42 / kDomain = 42
    r"""|Vendor::\w+,\s*[1-9]"""                # Participant::create({Vendor::x, 42, ...})
    r"""|WINDPITCH_DOMAIN\W{0,3}[1-9]"""        # WINDPITCH_DOMAIN="42"
    r"""|--port["',\s]+"?[1-9]"""               # "--port", "18493"
    r"""|\b18[4-9]\d\d\b""")                    # a TCP port of the tests' range, written out
SOURCES = (".py", ".cpp", ".hpp", ".c", ".js", ".sh", "CMakeLists.txt")


def main():
    root = sys.argv[1]
    hand_kept, files = [], set()
    for path, number, line in source_lines(root, SOURCES, os.path.basename(__file__)):
        files.add(path)
        if HAND_KEPT.search(line) and "outside the pool:" not in line:
            hand_kept.append(f"{path}:{number}: {line.strip()}")
    for h in hand_kept:
        print("FAIL: a domain or port kept by hand (take it from tests/common/test_pool):", h)
    print(f"{len(files)} files of tests/ read, {len(hand_kept)} hand-kept domains or ports")
    return 1 if hand_kept or files == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
