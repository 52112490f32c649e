#!/usr/bin/env python3
"""The DISCON library's bridge mode closes the loop with the windpitch
controller service over DDS, across vendors: `windpitch sim --discon` (our
plant as the DISCON host, as OpenFAST would be) forwards each call's
measurements as a Measurement and applies the controller's PitchCommand. The
run equals the built-in law's seen through the same single precision; the
monitor judges every sample of the turbine; a controller that stops answering
is held over (the call says so) and taken back when it answers again; no
controller at all fails the first call with a message.

usage: discon_bridge_test.py WINDPITCH WORK_DIR LIBRARY CONFIG_DIR BRIDGE_VENDOR CONTROLLER_VENDOR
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
from test_domains import take_domain  # noqa: E402

DURATION_S = 60.0
PLANT_COLUMNS = ["time_s", "rotor_speed_rad_s", "generator_speed_rad_s", "pitch0_rad", "pitch_reference_rad",
                 "power_w"]


def columns(path):
    with open(path) as f:
        return [[row[n] for n in PLANT_COLUMNS] for row in csv.DictReader(f)]


def main():
    windpitch, work, library, config, bridge_vendor, controller_vendor = sys.argv[1:7]
    domain = str(take_domain())
    fresh_directory(work)
    failures = []
    log = open(os.path.join(work, "services.log"), "w")
    dds = ["--domain", domain]

    def infile(name, timeout_s, connect_timeout_s=10, truth_readers=0):
        path = os.path.join(work, name)
        with open(path, "w") as f:
            f.write(f"turbine: {config}/turbine/benchmark_4p8mw.yaml\n"
                    f"bridge: {{dds: {bridge_vendor}, domain_id: {domain}, turbine_id: 1, timeout_s: {timeout_s},\n"
                    f"         connect_timeout_s: {connect_timeout_s}, truth_readers: {truth_readers}}}\n")
        return path

    def sim(name, bridge, duration_s):
        return subprocess.Popen([windpitch, "sim", "--noise-set", "0", "--duration", str(duration_s), "--discon",
                                 library, "--discon-infile", bridge, "--out", os.path.join(work, name)],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)

    # No controller yet: the first call fails, saying what is missing.
    r = sim("alone", infile("alone.yaml", 0.05, connect_timeout_s=1), 1.0)
    _, err = r.communicate(timeout=60)
    if r.returncode == 0 or "no windpitch controller" not in err:
        failures.append(f"without a controller: exit {r.returncode}, {err[-300:]!r}")

    # As a lockstep run a monitor watches (README): the monitor reads once it has
    # matched the controller, which offers commands once the monitor reads its
    # states, and the bridge starts once the monitor reads its truths.
    monitor = subprocess.Popen([windpitch, "monitor", "--journal", f"{work}/alarms.jsonl", "--report",
                                f"{work}/report.json", "--wait-for-state-writers", "1", "--lockstep", "--dds", "fastdds"] + dds,
                               stdout=log, stderr=log)
    controller = subprocess.Popen([windpitch, "controller", "--wait-for-state-readers", "1", "--dds",
                                   controller_vendor] + dds, stdout=log, stderr=log)
    # No wait for discovery: the bridge waits for a controller and for its
    # truth readers (connect_timeout_s), the monitor for the controller.
    bridged = sim("bridged", infile("bridge.yaml", 0.5, truth_readers=1), DURATION_S)
    out, err = bridged.communicate(timeout=120)
    if bridged.returncode != 0:
        failures.append(f"the bridged run failed ({bridged.returncode}): {err[-400:]}")
    # The monitor judges the real-time rate of a turbine; the next run goes ten times faster.
    monitor.send_signal(signal.SIGINT)
    monitor.wait(timeout=15)

    # A controller that stops answering for half a second (SIGSTOP), then comes back.
    paused = sim("paused", infile("paused.yaml", 0.02), 600.0)
    time.sleep(2.0)  # timed: mid-run
    controller.send_signal(signal.SIGSTOP)
    time.sleep(0.5)  # timed: stopped half a second
    controller.send_signal(signal.SIGCONT)
    _, paused_err = paused.communicate(timeout=300)
    controller.send_signal(signal.SIGINT)
    try:
        controller.wait(timeout=15)
    except subprocess.TimeoutExpired:
        controller.kill()

    built_in = subprocess.run([windpitch, "sim", "--noise-set", "0", "--duration", str(DURATION_S),
                               "--single-precision", "--out", os.path.join(work, "built_in")],
                              capture_output=True, text=True)
    if bridged.returncode == 0 and built_in.returncode == 0:
        a = columns(os.path.join(work, "bridged", "timeseries.csv"))
        b = columns(os.path.join(work, "built_in", "timeseries.csv"))
        differing = [k for k, (x, y) in enumerate(zip(a, b)) if x != y]
        if len(a) != round(DURATION_S / 0.01) or len(a) != len(b) or differing:
            failures.append(f"the bridged run ({len(a)} samples) differs from the built-in mnacc's ({len(b)}) in "
                            f"{len(differing)} samples, first {differing[:1]}")
        with open(os.path.join(work, "bridged", "summary.json")) as f:
            if json.load(f).get("discon_warnings", -1) != 0:
                failures.append("the bridged run was held over (warnings) with a controller answering every sample")
    try:
        with open(os.path.join(work, "report.json")) as f:
            turbine = next(t for t in json.load(f)["turbines"] if t["turbine_id"] == 1)
        judged = turbine["samples"]
        print(f"the monitor judged {judged} samples of turbine 1, checked e1 and e2 on "
              f"{turbine['constraint_checked_samples']}")
        if judged != round(DURATION_S / 0.01) or turbine["constraint_checked_samples"] < 0.99 * judged:
            failures.append(f"the monitor judged {judged} samples, {turbine['constraint_checked_samples']} with the "
                            "controller's state")
    except (OSError, ValueError, KeyError, StopIteration) as e:
        failures.append(f"no monitor report of turbine 1: {e}")

    if paused.returncode != 0:
        failures.append(f"the run with a paused controller failed ({paused.returncode}): {paused_err[-400:]}")
    else:
        with open(os.path.join(work, "paused", "summary.json")) as f:
            s = json.load(f)
        print(f"paused controller: {s.get('discon_warnings')} warnings, the last: {s.get('discon_last_message')}")
        if s.get("discon_warnings", 0) < 2 or "commands again" not in s.get("discon_last_message", ""):
            failures.append(f"a paused controller was not held over and taken back: {s}")
        if not s.get("completed"):
            failures.append("the run with a paused controller did not complete")
    return verdict(failures, f"logs in {work}")


if __name__ == "__main__":
    sys.exit(main())
