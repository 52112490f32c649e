#!/usr/bin/env python3
"""windpitch tune writes a parameter file the controller accepts, with the
kappa_1* it reports; an infeasible chi is refused with a reason and no file.

usage: tune_test.py WINDPITCH WORK_DIR
"""

import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402


def main():
    windpitch, work = sys.argv[1], sys.argv[2]
    fresh_directory(work)
    failures = []
    tuned = os.path.join(work, "tuned.yaml")
    r = subprocess.run([windpitch, "tune", "--chi", "0.7", "--out", tuned], capture_output=True, text=True)
    if r.returncode != 0:
        failures.append(f"tune failed: {r.stderr}")
    else:
        text = open(tuned).read()
        kappa = re.search(r"^kappa1: (\S+)$", text, re.M)
        reported = re.search(r"kappa_1\* = (\S+)\)", r.stderr)
        if not kappa or not reported or float(kappa.group(1)) != float(reported.group(1)):
            failures.append(f"kappa1 in the file and on the terminal differ: {text!r} {r.stderr!r}")
        elif not 0.05 < float(kappa.group(1)) < 0.5:
            failures.append(f"kappa_1* = {kappa.group(1)} for chi 0.7: far from the paper's 0.1")
        if "e_1 (eq. 40): a_up =" not in text or "inherits: " not in text:
            failures.append("the file does not state the constraints or inherit the law's file")
        sim = subprocess.run([windpitch, "sim", "--law", "mnacc", "--law-config", tuned, "--duration", "2"],
                             capture_output=True, text=True)
        if sim.returncode != 0:
            failures.append(f"the controller does not accept the tuned file: {sim.stderr}")

    refused = os.path.join(work, "refused.yaml")
    r = subprocess.run([windpitch, "tune", "--chi", "0.95", "--out", refused], capture_output=True, text=True)
    if r.returncode == 0 or "choose a smaller --chi" not in r.stderr or os.path.exists(refused):
        failures.append(f"an infeasible OP was not refused cleanly: {r.returncode} {r.stderr!r}")

    return verdict(failures)


if __name__ == "__main__":
    sys.exit(main())
