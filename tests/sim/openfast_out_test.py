#!/usr/bin/env python3
"""windpitch sim --openfast-out writes the run in OpenFAST's text output
layout: the channel-name row begins with Time, the units row follows, then
tab-separated rows, one per sample, as OpenFAST's readers expect; each
channel is the run's, converted to OpenFAST's units (rpm, deg, kW, kN-m).

usage: openfast_out_test.py WINDPITCH WORK_DIR
"""

import csv
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402

UNITS = {"Time": "(s)", "Wind1VelX": "(m/s)", "RotSpeed": "(rpm)", "GenSpeed": "(rpm)", "BldPitch1": "(deg)",
         "BldPitch2": "(deg)", "BldPitch3": "(deg)", "GenPwr": "(kW)", "GenTq": "(kN-m)"}
RPM = 60 / (2 * math.pi)
FROM_CSV = {"Time": ("time_s", 1), "Wind1VelX": ("wind_m_s", 1), "RotSpeed": ("rotor_speed_rad_s", RPM),
            "GenSpeed": ("generator_speed_rad_s", RPM), "BldPitch1": ("pitch0_rad", math.degrees(1)),
            "BldPitch2": ("pitch1_rad", math.degrees(1)), "BldPitch3": ("pitch2_rad", math.degrees(1)),
            "GenPwr": ("power_w", 1e-3), "GenTq": ("generator_torque_nm", 1e-3)}


def read_out(path):
    """As OpenFAST's text readers do: the header ends at the row that begins with Time."""
    with open(path) as f:
        lines = f.read().splitlines()
    start = next(i for i, line in enumerate(lines) if line.split("\t")[0].strip() == "Time")
    names = [n.strip() for n in lines[start].split("\t")]
    units = [u.strip() for u in lines[start + 1].split("\t")]
    rows = [[float(x) for x in line.split("\t")] for line in lines[start + 2:] if line.strip()]
    return names, units, rows


def main():
    windpitch, work = sys.argv[1:3]
    fresh_directory(work)
    failures = []
    out = os.path.join(work, "run")
    r = subprocess.run([windpitch, "sim", "--duration", "5", "--out", out, "--openfast-out"], capture_output=True,
                       text=True)
    if r.returncode != 0:
        return verdict([f"sim --openfast-out failed: {r.stderr[-300:]}"])
    names, units, rows = read_out(os.path.join(out, "timeseries.out"))
    if dict(zip(names, units)) != UNITS:
        failures.append(f"channels {list(zip(names, units))}, not OpenFAST's {UNITS}")
    with open(os.path.join(out, "timeseries.csv")) as f:
        series = list(csv.DictReader(f))
    if len(rows) != len(series) or len(rows) != 500:
        failures.append(f"{len(rows)} rows in the .out, {len(series)} in the CSV, not 500")
    worst = {}
    for row, sample in zip(rows, series):
        for name, value in zip(names, row):
            column, scale = FROM_CSV[name]
            expected = float(sample[column]) * scale
            error = abs(value - expected) / max(abs(expected), 1e-9)
            worst[name] = max(worst.get(name, 0), error)
    for name, error in worst.items():
        if error > 1e-4:  # the .out's five significant digits, as OpenFAST writes them
            failures.append(f"{name} differs from the CSV's by {error:.2g} (relative)")
    return verdict(failures)


if __name__ == "__main__":
    sys.exit(main())
