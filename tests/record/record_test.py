#!/usr/bin/env python3
"""windpitch record of a lockstep run equals the in-process sim: a plant of
two turbines (Fast DDS), a controller (Cyclone DDS) and the recorder (Cyclone
DDS) on one domain; each turbine's recorded timeseries.csv equals, row for
row and character for character, `windpitch sim`'s of the same scenario and
seed (turbine 2: the seed + 1, as the plant seeds it), but for the
alpha1_at_true_e1 column, which a recording takes as the law's published
alpha_1 (the law's alpha_1 at the true e1 is not on the bus): that column
equals the sim's alpha1_rad_s2. Every figure of summary.json the sim also
gives is equal; no sample lacks its ControllerState; the recorder ends by
itself when the plant has gone.

usage: record_test.py WINDPITCH WORK_DIR
"""

import csv
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402
from test_domains import take_domain  # noqa: E402

SCENARIO = "scenarios/single_fault.yaml"
DURATION_S = 30
SEED = 7
SIM_ONLY = {"scenario", "single_precision", "noise_set", "noise_seed", "completed", "interrupted", "wall_time_s"}


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def main():
    windpitch, work = sys.argv[1:3]
    domain = str(take_domain())
    fresh_directory(work)
    bus = ["--domain", domain]
    recorded = os.path.join(work, "recorded")
    logs = {name: open(os.path.join(work, f"{name}.log"), "w") for name in ("record", "controller", "plant")}
    record = subprocess.Popen([windpitch, "record", "--out", recorded, "--dds", "cyclonedds", *bus],
                              stdout=logs["record"], stderr=subprocess.STDOUT)
    controller = subprocess.Popen([windpitch, "controller", "--law", "mnacc", "--duration", "120",
                                   "--wait-for-state-readers", "1", "--dds", "cyclonedds", *bus],
                                  stdout=logs["controller"], stderr=subprocess.STDOUT)
    failures = []
    try:
        plant = subprocess.run([windpitch, "plant", "--lockstep", "--wait-for-truth-readers", "1", "--turbines", "2",
                                "--scenario", SCENARIO, "--seed", str(SEED), "--duration", str(DURATION_S),
                                "--dds", "fastdds", *bus], capture_output=True, text=True, timeout=120)
        if plant.returncode != 0:
            failures.append(f"the plant failed ({plant.returncode}): {plant.stderr[-1000:]}")
        try:
            record.wait(timeout=30)
        except subprocess.TimeoutExpired:
            failures.append("the recorder did not end when the plant had gone")
    finally:
        for p in (record, controller):
            if p.poll() is None:
                p.kill()
                p.wait()
    if record.returncode != 0:
        failures.append(f"windpitch record ended with {record.returncode}: {open(logs['record'].name).read()[-1000:]}")

    for turbine, seed in ((1, SEED), (2, SEED + 1)):
        sim = os.path.join(work, f"sim_{turbine}")
        r = subprocess.run([windpitch, "sim", "--scenario", SCENARIO, "--seed", str(seed), "--duration",
                            str(DURATION_S), "--out", sim], capture_output=True, text=True, timeout=120)
        if r.returncode != 0:
            return verdict(failures + [f"windpitch sim failed: {r.stderr[-1000:]}"])
        got_dir = os.path.join(recorded, f"turbine_{turbine}")
        if not os.path.exists(os.path.join(got_dir, "timeseries.csv")):
            failures.append(f"no recording of turbine {turbine}")
            continue
        expected, got = rows(os.path.join(sim, "timeseries.csv")), rows(os.path.join(got_dir, "timeseries.csv"))
        if len(got) != len(expected):
            failures.append(f"turbine {turbine}: {len(got)} rows recorded, {len(expected)} in the sim")
        if got and list(got[0]) != list(expected[0]):
            failures.append(f"turbine {turbine}: the columns differ: {list(got[0])}")
        for k, (g, e) in enumerate(zip(got, expected)):
            differ = [c for c in e if c != "alpha1_at_true_e1_rad_s2" and g.get(c) != e[c]]
            if g.get("alpha1_at_true_e1_rad_s2") != e["alpha1_rad_s2"]:
                differ.append("alpha1_at_true_e1_rad_s2 (not the law's alpha_1)")
            if differ:
                failures.append(f"turbine {turbine}, row {k} (t = {e['time_s']} s): {differ[:4]} differ, "
                                f"e.g. {differ[0].split()[0]} {g.get(differ[0].split()[0])} recorded, "
                                f"{e.get(differ[0].split()[0])} in the sim")
                break
        want = json.load(open(os.path.join(sim, "summary.json")))
        have = json.load(open(os.path.join(got_dir, "summary.json")))
        for key, value in want.items():
            if key not in SIM_ONLY and have.get(key) != value:
                failures.append(f"turbine {turbine}: summary {key} {have.get(key)!r} recorded, {value!r} in the sim")
        if have.get("samples_without_controller_state") != 0 or have.get("turbine_id") != turbine:
            failures.append(f"turbine {turbine}: samples without their state "
                            f"{have.get('samples_without_controller_state')}, turbine_id {have.get('turbine_id')}")
        print(f"turbine {turbine}: {len(got)} rows recorded, {len(expected)} in the sim; PM max "
              f"{have.get('pm_max_percent')} / {want['pm_max_percent']} %")
    return verdict(failures)


if __name__ == "__main__":
    sys.exit(main())
