#!/usr/bin/env python3
"""A controller killed mid-run (SIGKILL at 8 s of simulation, no standby) and
started again: the plant holds its last reference, then (past the turbine
file's feather_after_s, 1 s) feathers; the new controller process takes over
from whatever state the turbine is in (the paper's constraints hold from
arbitrary initial conditions) without overspeed.

From the plant's record (PlantTruth, through `windpitch echo`): commands are
applied again within RESUME_WITHIN_S of the new start, the rotor stays below
its limit from 1 s before the kill to the end, and the plant is back in
normal mode, regulating (rotor within 2 % of nominal) by the end.

usage: restart_test.py WINDPITCH WORK_DIR VENDOR DOWN_S
"""

import json
import os
import signal
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402
from test_domains import take_domain  # noqa: E402

KILL_AT_S = 8.0
RUN_S = 30.0
RESUME_WITHIN_S = 3.0      # discovery of a new participant, and the law's first samples
ROTOR_SPEED_LIMIT = 1.736  # delta_omega_r [rad/s]
NOMINAL = 162.0 / 95.0


def main():
    windpitch, work, vendor, down_s = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
    domain = str(take_domain())
    fresh_directory(work)
    failures = []
    dds = ["--domain", domain]
    log = open(os.path.join(work, "services.log"), "w")

    def controller():
        return subprocess.Popen([windpitch, "controller", "--dds", vendor] + dds, stdout=log, stderr=log)

    first = controller()
    echo = subprocess.Popen([windpitch, "echo", "PlantTruth", "--turbine", "1", "--dds", "cyclonedds"] + dds,
                            stdout=subprocess.PIPE, stderr=log, text=True)
    # Readiness, not a sleep: the plant starts once the controller and the echo are matched.
    plant = subprocess.Popen([windpitch, "plant", "--duration", str(RUN_S), "--await-controllers",
                              "--wait-for-truth-readers", "1", "--dds", "fastdds"] + dds, stdout=log, stderr=log)
    truths, killed_at, second, started_wall = [], None, None, None
    for line in echo.stdout:
        t = json.loads(line)
        truths.append(t)
        if killed_at is None and t["sim_time_s"] >= KILL_AT_S:
            first.send_signal(signal.SIGKILL)
            killed_at = t["sim_time_s"]
        if second is None and killed_at is not None and t["sim_time_s"] >= killed_at + down_s:
            second = controller()
            started_wall = t["sim_time_s"]
        if t["sim_time_s"] >= RUN_S - 0.02:
            break
    plant.wait(timeout=30)
    for p in (second, echo):
        if p is not None and p.poll() is None:
            p.send_signal(signal.SIGTERM)
            p.wait(timeout=10)
    if second is None:
        return verdict(["the run never reached the restart"], work)

    def applied(t):
        return t["commands_applied"] + t["commands_clamped"]

    after = [t for t in truths if t["sim_time_s"] >= started_wall]
    resumed = next((b["sim_time_s"] for a, b in zip(after, after[1:]) if applied(b) > applied(a)), None)
    modes = sorted({t["mode"] for t in truths if killed_at <= t["sim_time_s"] < started_wall + 3})
    print(f"killed at {killed_at:.2f} s, started again at {started_wall:.2f} s, commands applied again at "
          f"{resumed} s; plant modes meanwhile: {modes}")
    if resumed is None or resumed - started_wall > RESUME_WITHIN_S:
        failures.append(f"the restarted controller's commands were not applied within {RESUME_WITHIN_S} s")
    watched = [t for t in truths if t["sim_time_s"] >= KILL_AT_S - 1]
    peak = max(t["rotor_speed_rad_s"] for t in watched)
    low = min(t["rotor_speed_rad_s"] for t in watched)
    print(f"rotor speed from 1 s before the kill: {low:.4f} to {peak:.4f} rad/s (limit {ROTOR_SPEED_LIMIT})")
    if peak >= ROTOR_SPEED_LIMIT:
        failures.append(f"overspeed: {peak:.4f} rad/s")
    end = truths[-1]
    if end["mode"] != "PLANT_NORMAL" or abs(end["rotor_speed_rad_s"] / NOMINAL - 1) > 0.02:
        failures.append(f"not regulating at the end: mode {end['mode']}, rotor {end['rotor_speed_rad_s']:.4f} rad/s")
    return verdict(failures, work)


if __name__ == "__main__":
    sys.exit(main())
