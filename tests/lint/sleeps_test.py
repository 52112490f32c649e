#!/usr/bin/env python3
"""No test waits for discovery with a fixed sleep: every sleep in tests/
is either the interval of a loop that polls for readiness (marked `poll` on
its line) or a timed step of the test's scenario (marked `timed:` and why:
a run's middle, a fault's length). A new sleep without either fails here.

usage: sleeps_test.py TESTS_DIR
"""

import os
import re
import sys

from test_sources import source_lines

SLEEP = re.compile(r"time\.sleep\(|sleep_for\(|usleep\(|\bsleep\(")
SOURCES = (".py", ".cpp", ".hpp", ".c", ".js", ".sh")


def main():
    root = sys.argv[1]
    unmarked, seen = [], 0
    for path, number, line in source_lines(root, SOURCES, os.path.basename(__file__)):
        code = line.split("#")[0] if path.endswith((".py", ".sh")) else line.split("//")[0]
        if not SLEEP.search(code) or "def sleep" in code or "const sleep" in code:
            continue
        seen += 1
        if "poll" not in line and "timed:" not in line:
            unmarked.append(f"{path}:{number}: {line.strip()}")
    for u in unmarked:
        print("FAIL: a sleep neither polls nor times a step:", u)
    print(f"{seen} sleeps in tests/, {len(unmarked)} unmarked")
    return 1 if unmarked or seen == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
