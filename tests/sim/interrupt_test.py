#!/usr/bin/env python3
"""Ctrl-C (SIGINT) or SIGTERM stops `windpitch sim` and `windpitch montecarlo`
within a second, with status 130, leaving what was finished written and
marked incomplete: sim's time series up to the stop and a summary that says
completed false, interrupted true; the study's runs.csv with every run (those
not finished marked so) and its tables over the runs that completed, marked
interrupted.

usage: interrupt_test.py WINDPITCH WORK_DIR
"""

import csv
import json
import os
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402

RUNNING_S = 2.0   # how long each command works before the signal
PROMPT_S = 1.0    # the "within a second"


def interrupt(argv, sig, failures, what):
    p = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(RUNNING_S)  # timed: interrupted mid-run
    if p.poll() is not None:
        failures.append(f"{what}: ended before the signal ({p.returncode}): {p.stderr.read()[-300:]}")
        return
    sent = time.monotonic()
    p.send_signal(sig)
    try:
        p.wait(timeout=10)
    except subprocess.TimeoutExpired:
        p.kill()
        failures.append(f"{what}: still running 10 s after {sig.name}")
        return
    took = time.monotonic() - sent
    print(f"{what}: stopped {took:.2f} s after {sig.name}, status {p.returncode}")
    if took > PROMPT_S:
        failures.append(f"{what}: took {took:.2f} s to stop after {sig.name}, more than {PROMPT_S} s")
    if p.returncode != 130:
        failures.append(f"{what}: status {p.returncode}, not 130")


def main():
    windpitch, work = sys.argv[1], sys.argv[2]
    fresh_directory(work)
    failures = []

    out = os.path.join(work, "sim")
    # 20000 s simulated (several seconds of work), every 100th sample written.
    interrupt([windpitch, "sim", "--law", "mnacc", "--scenario", "scenarios/single_fault.yaml", "--duration", "20000",
               "--every", "100", "--out", out], signal.SIGINT, failures, "sim")
    try:
        s = json.load(open(os.path.join(out, "summary.json")))
        rows = sum(1 for _ in open(os.path.join(out, "timeseries.csv"))) - 1
        if s["completed"] or not s["interrupted"]:
            failures.append(f"sim's summary does not say it is incomplete: {s['completed']} {s['interrupted']}")
        if not 0 < s["samples"] < 2000000 or rows != (s["samples"] + 99) // 100:
            failures.append(f"sim: {rows} rows written for {s['samples']} samples simulated (every 100th)")
        print(f"sim: {s['samples']} samples simulated and {rows} rows written before the signal")
    except (OSError, KeyError, ValueError) as e:
        failures.append(f"sim: the files of what was finished are not there: {e}")

    out = os.path.join(work, "montecarlo")
    interrupt([windpitch, "montecarlo", "--law", "pi", "--runs", "40", "--sets", "1", "--cases", "C2", "--jobs", "2",
               "--duration", "1000", "--out", out], signal.SIGTERM, failures, "montecarlo")
    try:
        runs = list(csv.DictReader(open(os.path.join(out, "runs.csv"))))
        table = json.load(open(os.path.join(out, "table.json")))
        finished = [r for r in runs if r["completed"] == "true"]
        if len(runs) != 40:
            failures.append(f"montecarlo: runs.csv has {len(runs)} runs, not the 40 planned")
        if not 0 < len(finished) < 40:
            failures.append(f"montecarlo: {len(finished)} runs marked completed (some, not all, expected)")
        if not table.get("interrupted"):
            failures.append("montecarlo: table.json is not marked interrupted")
        print(f"montecarlo: {len(finished)} of {len(runs)} runs completed before the signal")
    except (OSError, KeyError, ValueError) as e:
        failures.append(f"montecarlo: the files of what was finished are not there: {e}")
    return verdict(failures, work)


if __name__ == "__main__":
    sys.exit(main())
