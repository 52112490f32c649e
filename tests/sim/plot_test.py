#!/usr/bin/env python3
"""windpitch sim --plot draws the paper's Figures 3 to 10 as PNG files, and
refuses --plot without --out.

usage: plot_test.py WINDPITCH WORK_DIR
"""

import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402

FIGURES = ["fig3_wind", "fig4_e1", "fig5_e2", "fig6_rotor_speed", "fig7_generator_speed", "fig8_power",
           "fig9_reference_pitch", "fig10_pitch_difference"]


def sim(windpitch, *args):
    return subprocess.run([windpitch, "sim", "--law", "mnacc", "--duration", "20", *args], capture_output=True,
                          text=True)


def main():
    windpitch, work = sys.argv[1], sys.argv[2]
    fresh_directory(work)
    failures = []
    other = os.path.join(work, "simultaneous")
    run = os.path.join(work, "single")
    r = sim(windpitch, "--scenario", "scenarios/simultaneous_fault.yaml", "--out", other)
    if r.returncode != 0:
        failures.append(f"sim failed: {r.stderr}")
    r = sim(windpitch, "--scenario", "scenarios/single_fault.yaml", "--out", run, "--plot", "--compare", other)
    if r.returncode != 0:
        failures.append(f"sim --plot failed: {r.stderr}")
    for name in FIGURES:
        path = os.path.join(run, name + ".png")
        if not os.path.exists(path):
            failures.append(f"{name}.png was not drawn")
            continue
        with open(path, "rb") as f:
            head = f.read(8)
        if head != b"\x89PNG\r\n\x1a\n" or os.path.getsize(path) < 10000:
            failures.append(f"{name}.png is not a picture of a run ({os.path.getsize(path)} bytes)")
    r = sim(windpitch, "--plot")
    if r.returncode == 0 or "--out" not in r.stderr:
        failures.append(f"--plot without --out was accepted: {r.returncode} {r.stderr!r}")

    return verdict(failures)


if __name__ == "__main__":
    sys.exit(main())
