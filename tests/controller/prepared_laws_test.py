#!/usr/bin/env python3
"""`windpitch controller --turbines N --first-turbine-id ID` makes the laws of
those turbines at start, before it serves anything (a farm's first cycle is
then not spent making them), and refuses more than --max-turbines.

usage: prepared_laws_test.py WINDPITCH WORK_DIR
"""

import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402
from test_domains import take_domain  # noqa: E402


def main():
    windpitch, work = sys.argv[1:3]
    domain = str(take_domain())
    fresh_directory(work)
    failures = []
    base = [windpitch, "controller", "--dds", "cyclonedds", "--domain", domain, "--duration", "0.5"]
    r = subprocess.run(base + ["--turbines", "3", "--first-turbine-id", "5", "--max-turbines", "4"],
                       capture_output=True, text=True, timeout=60)
    started = r.stderr.find("windpitch controller: law ")
    prepared = [int(m.group(1)) for m in re.finditer(r"serving turbine (\d+)", r.stderr[:max(started, 0)])]
    if r.returncode != 0 or started < 0:
        failures.append(f"the controller ended with {r.returncode}: {r.stderr}")
    elif prepared != [5, 6, 7]:
        failures.append(f"laws made before the controller started serving: {prepared}, not [5, 6, 7]:\n{r.stderr}")
    r = subprocess.run(base + ["--turbines", "5", "--max-turbines", "4"], capture_output=True, text=True, timeout=60)
    if r.returncode != 2 or "--turbines: 5 is more than --max-turbines 4" not in r.stderr:
        failures.append(f"--turbines 5 --max-turbines 4: status {r.returncode}, said {r.stderr!r}")
    return verdict(failures, f"work in {work}")


if __name__ == "__main__":
    sys.exit(main())
