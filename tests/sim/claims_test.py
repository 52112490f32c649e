#!/usr/bin/env python3
"""What docs/results.md claims of the Monte-Carlo study, on the real thing:
`windpitch montecarlo` for MNACC and both baselines, noise Sets 1 to 3, cases
C1 and C2, the full 1000 s of the single-fault scenario, noise seeds 1 to
RUNS (the first runs of the documented 100 per cell), on every core.

Per cell, with thresholds from the paper's Table 5 (the values `windpitch
montecarlo` writes beside ours, themselves checked against the published
table by control_test) and from the baselines run on the same seeds:

- every run completed, and the rotor below delta_omega_r = 1.736 rad/s from
  10 s on (the paper's requirement (ii), after the start);
- every cell: no sample of the true state outside the constraints (e2
  with the law's alpha_1 at the true e1, the theorem's);
- Set 1: every run's PM maximum below the best of the paper's 100 runs;
- Sets 2 and 3: every run's PM maximum below the paper's worst;
- every cell: the best, average and worst run's PM maximum and mean at or
  below the paper's best, average and worst;
- Set 3: every run's PM mean below the best of the paper's 100 runs;
- MNACC's average PM maximum, mean and standard deviation below the
  benchmark PI's and the gain-scheduled PI's;
- MNACC's average true-blade pitch travel at most the PI's, and with Set 1
  its average PM maximum at most a third of the PI's (the actuator duty).

usage: claims_test.py WINDPITCH WORK_DIR [RUNS]
       claims_test.py --study DIR RUNS   (the same checks on studies already run:
                                          DIR/mnacc, DIR/pi, DIR/gspi, RUNS per cell)
"""

import csv
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402

ROTOR_SPEED_LIMIT = 1.736  # delta_omega_r [rad/s]
LAWS = ("mnacc", "pi", "gspi")
CELLS = [(s, c) for s in (1, 2, 3) for c in ("C1", "C2")]

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
    return condition


def run_study(windpitch, work, law, runs):
    out = os.path.join(work, law)
    r = subprocess.run([windpitch, "montecarlo", "--law", law, "--runs", str(runs), "--sets", "1,2,3",
                        "--cases", "C1,C2", "--out", out], capture_output=True, text=True)
    return check(r.returncode == 0, f"{law}: the study failed ({r.returncode}): {r.stderr[-2000:]}")


def read_study(out):
    with open(os.path.join(out, "runs.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(out, "table.json")) as f:
        table = json.load(f)
    by_cell = {(s, c): [x for x in rows if int(x["noise_set"]) == s and x["case"] == c] for s, c in CELLS}
    cells = {(x["noise_set"], x["case"]): x for x in table["cells"]}
    return by_cell, cells


def average(rows, column):
    return sum(float(x[column]) for x in rows) / len(rows)


def check_mnacc_cell(s, c, rows, cell, runs):
    where = f"Set {s} {c}"
    paper_max = cell["pm_percent"]["maximum"]["paper"]
    paper_mean = cell["pm_percent"]["mean"]["paper"]
    check(len(rows) == runs, f"{where}: {len(rows)} runs, not {runs}")
    for x in rows:
        run = f"{where} seed {x['noise_seed']}"
        check(x["completed"] == "true", f"{run}: did not complete")
        check(float(x["peak_rotor_speed_after_start_rad_s"]) < ROTOR_SPEED_LIMIT,
              f"{run}: rotor at {x['peak_rotor_speed_after_start_rad_s']} rad/s after the start")
        pm_max = float(x["pm_max_percent"])
        check(int(x["constraint_violation_samples"]) == 0,
                  f"{run}: {x['constraint_violation_samples']} samples outside ({x['samples_outside_at']})")
        if s == 3:
            pm_mean = float(x["pm_mean_percent"])
            check(pm_mean < paper_mean["best"], f"{run}: PM mean {pm_mean:.3f} % not below the paper's best "
                                                f"{paper_mean['best']} %")
        if s == 1:
            check(pm_max < paper_max["best"], f"{run}: PM max {pm_max:.3f} % not below the paper's best "
                                              f"{paper_max['best']} %")
        else:
            check(pm_max < paper_max["worst"], f"{run}: PM max {pm_max:.3f} % not below the paper's worst "
                                               f"{paper_max['worst']} %")
    # The PM maximum and mean at or below the paper's in every cell: our
    # best, average and worst run against the paper's (from runs.csv, not
    # from the table under test).
    for column, paper, name in (("pm_max_percent", paper_max, "maximum"), ("pm_mean_percent", paper_mean, "mean")):
        values = [float(x[column]) for x in rows]
        for statistic, ours in (("best", min(values)), ("average", sum(values) / len(values)),
                                ("worst", max(values))):
            check(ours <= paper[statistic], f"{where}: PM {name}, {statistic} run {ours:.3f} % above the paper's "
                                            f"{paper[statistic]} %")


def main():
    if sys.argv[1] == "--study":
        work, runs = sys.argv[2], int(sys.argv[3])
    else:
        windpitch, work = sys.argv[1], sys.argv[2]
        runs = int(sys.argv[3]) if len(sys.argv) > 3 else 10
        fresh_directory(work)
        if not all([run_study(windpitch, work, law, runs) for law in LAWS]):
            return verdict(failures, f"studies in {work}")
    results = {law: read_study(os.path.join(work, law)) for law in LAWS}
    mnacc_rows, mnacc_cells = results["mnacc"]
    for s, c in CELLS:
        check_mnacc_cell(s, c, mnacc_rows[(s, c)], mnacc_cells[(s, c)], runs)
        for baseline in ("pi", "gspi"):
            rows = results[baseline][0][(s, c)]
            check(all(x["completed"] == "true" for x in rows), f"{baseline} Set {s} {c}: a run did not complete")
            for column in ("pm_max_percent", "pm_mean_percent", "pm_std_percent"):
                ours, theirs = average(mnacc_rows[(s, c)], column), average(rows, column)
                check(ours < theirs, f"Set {s} {c}: MNACC's average {column} {ours:.3f} not below "
                                     f"{baseline}'s {theirs:.3f}")
        # The actuator duty: travel at most the PI's; with Set 1 a PM maximum at most a third of it.
        pi_rows = results["pi"][0][(s, c)]
        limits = [("pitch_travel_deg", 1.0)] + ([("pm_max_percent", 1 / 3)] if s == 1 else [])
        for column, share in limits:
            ours, pi = average(mnacc_rows[(s, c)], column), average(pi_rows, column)
            check(ours <= share * pi, f"Set {s} {c}: MNACC's average {column} {ours:.3f} above {share:.3g} "
                                      f"times the PI's {pi:.3f}")
        print(f"Set {s} {c}: MNACC PM max {average(mnacc_rows[(s, c)], 'pm_max_percent'):.3f} % "
              f"(paper average {mnacc_cells[(s, c)]['pm_percent']['maximum']['paper']['average']} %), "
              f"{sum(int(x['constraint_violation_samples']) for x in mnacc_rows[(s, c)])} samples outside")
    return verdict(failures, f"studies in {work}")


if __name__ == "__main__":
    sys.exit(main())
