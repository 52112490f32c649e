#!/usr/bin/env python3
"""tools/analysis/actuator_at_violations.py on a real study: the full runs of
noise seed 60 in Set 3, case C1, with its series, under mnacc_set3.yaml
with the guard's alpha_1 limit at the paper's 0.07 rad/s^2 (so the run
leaves its constraints at the wind ramp out of a lull at 155 s, as it did
before the shipped file took 0.035; with the shipped file no run leaves
them). Its count of samples outside (the
theorem's e2, from the series' alpha_1 at the true e1) equals the study's
own (runs.csv), and its classes add up to it.

usage: actuator_at_violations_test.py WINDPITCH WORK_DIR
"""

import csv
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402

ROOT = os.path.join(HERE, os.pardir, os.pardir)
TOOL = os.path.join(ROOT, "tools", "analysis", "actuator_at_violations.py")
SET3_LAW = os.path.abspath(os.path.join(ROOT, "config", "controller", "mnacc_set3.yaml"))


def main():
    windpitch, work = sys.argv[1:3]
    fresh_directory(work)
    failures = []
    study = os.path.join(work, "study")
    law = os.path.join(work, "papers_alpha1_limit.yaml")
    with open(law, "w") as f:
        f.write(f"inherits: {SET3_LAW}\nrotor_acceleration_limit_rad_s2: 0.07\n")
    r = subprocess.run([windpitch, "montecarlo", "--sets", "3", "--cases", "C1", "--runs", "1", "--first-seed",
                        "60", "--law-config", law, "--keep-series", "--out", study], capture_output=True, text=True)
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
    if total == 0:
        failures.append("no sample outside in the runs: nothing to count")
    if total != expected:
        failures.append(f"the tool counts {total} samples outside, the study {expected}")
    if total != lowest + rate + neither:
        failures.append(f"{lowest} + {rate} + {neither} is not {total}")
    return verdict(failures, work)


if __name__ == "__main__":
    sys.exit(main())
