#!/usr/bin/env python3
"""tools/analysis/actuator_at_violations.py on a real study: two full runs of
noise Set 3, case C1, with their series. Its count of samples outside equals
the study's own (runs.csv), and, as docs/results.md says of Set 3, at least
90 % of them have a blade at its lowest pitch or its rate limit.

usage: actuator_at_violations_test.py WINDPITCH WORK_DIR
"""

import csv
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402

TOOL = os.path.join(HERE, os.pardir, os.pardir, "tools", "analysis", "actuator_at_violations.py")


def main():
    windpitch, work = sys.argv[1:3]
    fresh_directory(work)
    failures = []
    study = os.path.join(work, "study")
    r = subprocess.run([windpitch, "montecarlo", "--sets", "3", "--cases", "C1", "--runs", "2", "--keep-series",
                        "--out", study], capture_output=True, text=True)
    if r.returncode != 0:
        return verdict([f"the study failed ({r.returncode}): {r.stderr[-1000:]}"], work)
    with open(os.path.join(study, "runs.csv"), newline="") as f:
        expected = sum(int(x["constraint_violation_samples"]) for x in csv.DictReader(f))
    out = subprocess.run([sys.executable, TOOL, study], capture_output=True, text=True)
    if out.returncode != 0:
        return verdict([f"the tool failed ({out.returncode}): {out.stderr}"], work)
    print(out.stdout)
    cells = [c.strip() for c in out.stdout.strip().splitlines()[-1].strip("|").split("|")]
    total, lowest, rate, neither = (int(c) for c in cells[1:5])
    if total != expected:
        failures.append(f"the tool counts {total} samples outside, the study {expected}")
    if total != lowest + rate + neither:
        failures.append(f"{lowest} + {rate} + {neither} is not {total}")
    if total == 0 or lowest + rate < 0.9 * total:
        failures.append(f"{lowest + rate} of {total} samples outside with the actuator at a limit, not 90 %")
    return verdict(failures, work)


if __name__ == "__main__":
    sys.exit(main())
