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

SLEEP = re.compile(r"time\.sleep\(|sleep_for\(|usleep\(|\bsleep\(")
SOURCES = (".py", ".cpp", ".hpp", ".c", ".js", ".sh")


def main():
    root = sys.argv[1]
    unmarked, seen = [], 0
    for folder, dirs, files in os.walk(root):
        dirs[:] = [d for d in dirs if d not in ("node_modules", "corpus")]
        for name in files:
            if not name.endswith(SOURCES) or name == os.path.basename(__file__):
                continue
            path = os.path.join(folder, name)
            for number, line in enumerate(open(path, errors="replace"), 1):
                code = line.split("#")[0] if name.endswith((".py", ".sh")) else line.split("//")[0]
                if not SLEEP.search(code) or "def sleep" in code or "const sleep" in code:
                    continue
                seen += 1
                if "poll" not in line and "timed:" not in line:
                    unmarked.append(f"{os.path.relpath(path, root)}:{number}: {line.strip()}")
    for u in unmarked:
        print("FAIL: a sleep neither polls nor times a step:", u)
    print(f"{seen} sleeps in tests/, {len(unmarked)} unmarked")
    return 1 if unmarked or seen == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
