#!/usr/bin/env python3
"""Every test case of every GoogleTest binary in the suite is a ctest test:
a case that gtest_discover_tests leaves out (a TEST_FILTER that misses a
parameterized suite's prefix, a binary discovered only in part) never runs
and never fails. Lists each binary's cases (--gtest_list_tests) and the
cases ctest runs of it (--gtest_filter=CASE), and fails on any case that
is not run.

usage: every_gtest_case_runs_test.py CTEST BUILD_DIR
"""

import json
import subprocess
import sys


def listed_cases(binary):
    """The full names of a binary's cases: Suite.Case, prefixes included."""
    out = subprocess.run([binary, "--gtest_list_tests"], capture_output=True, text=True, timeout=60, check=True).stdout
    cases, suite = set(), None
    for line in out.splitlines():
        if not line.strip() or line.startswith("Running main()"):
            continue
        name = line.split("#")[0].strip()
        if not line.startswith(" "):
            suite = name  # "Suite." or "Prefix/Suite."
        elif suite:
            cases.add(suite + name)
    return cases


def main():
    ctest, build = sys.argv[1], sys.argv[2]
    shown = subprocess.run([ctest, "-N", "--show-only=json-v1"], cwd=build, capture_output=True, text=True,
                           timeout=120, check=True).stdout
    run_by_binary = {}
    for test in json.loads(shown)["tests"]:
        command = test.get("command") or []
        filters = [a.split("=", 1)[1] for a in command[1:] if a.startswith("--gtest_filter=")]
        if filters:
            run_by_binary.setdefault(command[0], set()).update(filters)
    missing = []
    for binary, run in sorted(run_by_binary.items()):
        missing += [f"{binary}: {case}" for case in sorted(listed_cases(binary) - run)]
    for m in missing:
        print("FAIL: a test case ctest never runs:", m)
    cases = sum(len(r) for r in run_by_binary.values())
    print(f"{len(run_by_binary)} GoogleTest binaries, {cases} cases run by ctest, {len(missing)} left out")
    return 1 if missing or not run_by_binary else 0


if __name__ == "__main__":
    sys.exit(main())
