#!/usr/bin/env python3
"""windpitch sim and montecarlo with a DISCON library as the law: the
project's own library (libwindpitch_discon.so) gives the built-in law's run,
sample for sample, once the built-in law is seen through the same single
precision (--single-precision); a study's threads each have their own copy of
the library; a bad library or input file stops the run with a clear message.

usage: discon_sim_test.py WINDPITCH WORK_DIR LIBRARY CONFIG_DIR
"""

import csv
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402

# The plant's columns of timeseries.csv: what the run did to the turbine. The
# law's internal signals (e1, e2, ...) do not pass a DISCON swap array.
PLANT_COLUMNS = ["time_s", "wind_m_s", "rotor_speed_rad_s", "generator_speed_rad_s", "pitch0_rad", "pitch1_rad",
                 "pitch2_rad", "pitch_reference_rad", "generator_torque_nm", "power_w", "pm_percent", "active_faults",
                 "mode"]
STUDY_COLUMNS = ["noise_set", "case", "run", "noise_seed", "pm_max_percent", "pm_min_percent", "pm_mean_percent",
                 "pm_std_percent", "peak_rotor_speed_rad_s", "completed", "pitch_travel_deg", "reference_travel_deg"]


def columns(path, names):
    with open(path) as f:
        return [[row[n] for n in names] for row in csv.DictReader(f)]


def main():
    windpitch, work, library, config = sys.argv[1:5]
    fresh_directory(work)
    failures = []
    infile = os.path.join(config, "discon", "mnacc.yaml")

    def sim(name, *args):
        out = os.path.join(work, name)
        r = subprocess.run([windpitch, "sim", "--out", out, *args], capture_output=True, text=True)
        if r.returncode != 0:
            failures.append(f"sim {name} failed ({r.returncode}): {r.stderr[-400:]}")
            return None
        return columns(os.path.join(out, "timeseries.csv"), PLANT_COLUMNS)

    # The single-fault scenario, all 1000 s of it.
    through_discon = sim("discon", "--discon", library, "--discon-infile", infile)
    built_in = sim("built_in", "--law", "mnacc", "--law-config", "controller/mnacc.yaml", "--single-precision")
    if through_discon is not None and built_in is not None:
        if len(through_discon) != 100000:
            failures.append(f"the DISCON run has {len(through_discon)} samples, not 100000")
        differing = [k for k, (a, b) in enumerate(zip(through_discon, built_in)) if a != b]
        if differing or len(through_discon) != len(built_in):
            k = differing[0] if differing else min(len(through_discon), len(built_in))
            failures.append(f"sim --discon differs from the built-in mnacc in {len(differing)} samples, first "
                            f"at row {k}")
        pitch = {row[7] for row in through_discon}
        if len(pitch) < 1000:
            failures.append(f"the pitch reference took only {len(pitch)} values: the runs compared are trivial")

    # A reduced study on both cores: each thread's law is its own copy of the library.
    def study(name, *args):
        out = os.path.join(work, name)
        r = subprocess.run([windpitch, "montecarlo", "--out", out, "--runs", "3", "--sets", "1", "--cases", "C1,C2",
                            "--duration", "320", "--jobs", "2", *args], capture_output=True, text=True)
        if r.returncode != 0:
            failures.append(f"montecarlo {name} failed ({r.returncode}): {r.stderr[-400:]}")
            return None
        return columns(os.path.join(out, "runs.csv"), STUDY_COLUMNS)

    a = study("study_discon", "--discon", library, "--discon-infile", infile)
    b = study("study_built_in", "--law-config", "controller/mnacc.yaml", "--single-precision")
    if a is not None and b is not None and a != b:
        failures.append("montecarlo --discon differs from the built-in mnacc's study:\n"
                        + "\n".join(f"  {x}\n  {y}" for x, y in zip(a, b) if x != y))

    # What a user gets wrong: each names what to mend.
    bad = os.path.join(work, "bad.yaml")
    with open(bad, "w") as f:
        f.write(f"law: mnacc\nlaw_file: {config}/controller/mnacc.yaml\nturbine: {config}/turbine/nowhere.yaml\n")
    not_a_library = os.path.join(work, "not_a_library.so")
    with open(not_a_library, "w") as f:
        f.write("text\n")
    for args, expected in [(["--discon", library, "--discon-infile", bad], ["bad.yaml", "turbine", "nowhere.yaml"]),
                           (["--discon", not_a_library, "--discon-infile", infile], ["not_a_library.so"]),
                           (["--discon", library], ["--discon-infile"])]:
        r = subprocess.run([windpitch, "sim", "--duration", "1", *args], capture_output=True, text=True)
        if r.returncode == 0 or not all(e in r.stderr for e in expected):
            failures.append(f"sim {' '.join(args)}: exit {r.returncode}, expected a message naming {expected}: "
                            f"{r.stderr[-400:]!r}")
    return verdict(failures)


if __name__ == "__main__":
    sys.exit(main())
