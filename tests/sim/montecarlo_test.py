#!/usr/bin/env python3
"""A reduced Monte-Carlo study (2 sets x 2 cases x 2 runs, 30 s each): the
table has the paper's structure, and every statistic in runs.csv, table.csv,
table.json and table.md equals the one computed here from the runs' own time
series. Bad options are refused with a message and leave nothing behind.

usage: montecarlo_test.py WINDPITCH WORK_DIR
"""

import csv
import json
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402

PM_FROM_S = 5.0
SETS, CASES, RUNS = (1, 2), ("C1", "C2"), 2
STATISTICS = ("maximum", "minimum", "mean", "standard_deviation")

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def close(a, b):
    return math.isclose(a, b, rel_tol=1e-6, abs_tol=1e-9)


def pm_statistics(series_file):
    """Table 5's four statistics of one run, from its time series."""
    pm = []
    with open(series_file, newline="") as f:
        for row in csv.DictReader(f):
            if float(row["time_s"]) >= PM_FROM_S - 1e-9:
                pm.append(float(row["pm_percent"]))
    mean = sum(pm) / len(pm)
    std = math.sqrt(sum((x - mean) ** 2 for x in pm) / len(pm))  # population, as the summary
    return {"maximum": max(pm), "minimum": min(pm), "mean": mean, "standard_deviation": std}


def actuator_duty(series_file):
    """The true blades' travel and the reference's steps [deg], from a run's time series."""
    with open(series_file, newline="") as f:
        rows = list(csv.DictReader(f))
    blades = [[float(r[f"pitch{i}_rad"]) for r in rows] for i in range(3)]
    reference = [float(r["pitch_reference_rad"]) for r in rows]
    steps = sorted(abs(b - a) for a, b in zip(reference, reference[1:]))
    at = lambda fraction: steps[int(fraction * (len(steps) - 1))]  # noqa: E731
    return {"pitch_travel_deg": math.degrees(sum(abs(b - a) for p in blades for a, b in zip(p, p[1:]))),
            "reference_travel_deg": math.degrees(sum(steps)),
            "reference_step_median_deg": math.degrees(at(0.5)),
            "reference_step_p99_deg": math.degrees(at(0.99)),
            "reference_step_max_deg": math.degrees(steps[-1])}


def main():
    windpitch, work = sys.argv[1], sys.argv[2]
    out = os.path.join(work, "study")
    fresh_directory(work)

    # Mistakes stop the study before it writes anything.
    for bad in (["--cases", "C3"], ["--runs", "0"], ["--sets", "4"],
                ["--law-config", os.path.join(work, "missing.yaml")]):
        r = subprocess.run([windpitch, "montecarlo", "--out", out, *bad], capture_output=True, text=True)
        check(r.returncode != 0, f"{bad} was accepted")
        check(r.stderr.strip() != "", f"{bad}: no message")
        check(not os.path.exists(out), f"{bad}: left {out} behind")

    r = subprocess.run([windpitch, "montecarlo", "--runs", str(RUNS), "--sets", ",".join(map(str, SETS)),
                        "--cases", ",".join(CASES), "--duration", "30", "--pm-from", str(PM_FROM_S),
                        "--jobs", "2", "--keep-series", "--out", out], capture_output=True, text=True)
    check(r.returncode == 0, f"the study failed: {r.stderr}")
    check("runs" in r.stderr and "8/8 runs" in r.stderr, f"no progress with a count of runs: {r.stderr!r}")

    # Every run's statistics, from its own time series.
    own = {}
    for s in SETS:
        for c in CASES:
            for run in range(RUNS):
                own[(s, c, run)] = pm_statistics(os.path.join(out, "series", f"set{s}_{c}_run{run:03d}.csv"))

    with open(os.path.join(out, "runs.csv"), newline="") as f:
        runs = list(csv.DictReader(f))
    check(len(runs) == len(own), f"runs.csv has {len(runs)} runs, not {len(own)}")
    seeds = {}
    for row in runs:
        key = (int(row["noise_set"]), row["case"], int(row["run"]))
        seeds.setdefault(key[2], set()).add(row["noise_seed"])
        for stat, column in zip(STATISTICS, ("pm_max_percent", "pm_min_percent", "pm_mean_percent",
                                             "pm_std_percent")):
            check(close(float(row[column]), own[key][stat]), f"runs.csv {key} {stat}: {row[column]} vs {own[key][stat]}")
        check(row["completed"] == "true", f"run {key} did not complete")
        duty = actuator_duty(os.path.join(out, "series", f"set{key[0]}_{key[1]}_run{key[2]:03d}.csv"))
        for column, value in duty.items():  # the CSV's 9 digits: not exact
            check(math.isclose(float(row[column]), value, rel_tol=1e-5, abs_tol=1e-6),
                  f"runs.csv {key} {column}: {row[column]} vs {value}")
    check(all(len(v) == 1 for v in seeds.values()), "run r must have the same noise seed in every cell")
    check(len({next(iter(v)) for v in seeds.values()}) == RUNS, "runs of a cell must have their own seeds")

    def expected(s, c, stat):
        values = [own[(s, c, run)][stat] for run in range(RUNS)]
        return min(values), sum(values) / len(values), max(values)

    with open(os.path.join(out, "table.csv"), newline="") as f:
        table = list(csv.DictReader(f))
    check(len(table) == len(SETS) * len(CASES) * len(STATISTICS), f"table.csv has {len(table)} rows")
    check([(int(t["noise_set"]), t["case"], t["statistic"]) for t in table] ==
          [(s, c, stat) for s in SETS for c in CASES for stat in STATISTICS], "table.csv is not in the paper's order")
    for t in table:
        b, a, w = expected(int(t["noise_set"]), t["case"], t["statistic"])
        check(close(float(t["best"]), b) and close(float(t["average"]), a) and close(float(t["worst"]), w),
              f"table.csv {t['noise_set']} {t['case']} {t['statistic']}")
    paper = {(int(t["noise_set"]), t["case"], t["statistic"]): t for t in table}
    check(paper[(1, "C1", "maximum")]["paper_best"] == "1.038", "the paper's Set 1 C1 maximum is not beside ours")
    check(paper[(1, "C1", "standard_deviation")]["paper_worst"] == "", "an illegible paper value must stay empty")

    with open(os.path.join(out, "table.json")) as f:
        doc = json.load(f)
    check(doc["runs_per_cell"] == RUNS and doc["pm_statistics_from_s"] == PM_FROM_S, "table.json header")
    check(len(doc["cells"]) == len(SETS) * len(CASES), "table.json cells")
    for cell in doc["cells"]:
        for stat in STATISTICS:
            b, a, w = expected(cell["noise_set"], cell["case"], stat)
            got = cell["pm_percent"][stat]
            check(close(got["best"], b) and close(got["average"], a) and close(got["worst"], w),
                  f"table.json {cell['noise_set']} {cell['case']} {stat}")
        check(cell["runs_not_completed"] == 0, "no run may be lost in 30 s")

    with open(os.path.join(out, "table.md")) as f:
        md = f.read()
    check(md.count("| Set | Case |") == 3, "table.md: the two halves of Table 5 and the constraint table")
    for s in SETS:
        for c in CASES:
            check(md.count(f"| Set {s} | {c} |") == 3, f"table.md: row Set {s} {c}")
    b, _, _ = expected(1, "C1", "maximum")
    check(f"{b:.3f} (1.038)" in md, "table.md: our Set 1 C1 best maximum beside the paper's")

    return verdict(failures)


if __name__ == "__main__":
    sys.exit(main())
