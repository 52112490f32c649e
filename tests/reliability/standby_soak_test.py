#!/usr/bin/env python3
"""Hot standby with nothing failing: `windpitch up --standby` (the standby on
the other vendor than the primary, as up chooses it) runs the fault-free
scenario in real time at 100 Hz for SECONDS of wall time; the command must
never change hands: a primary that answers a sample late is alive, not
replaced (plant/command_arbiter.hpp). The standby's answer may be applied
only where it stands in for a sample the primary left unanswered, the
primary keeping command: no more samples flown on it than the plant counts
stand-ins. Prints the plant's counts and its loop's round trip from the
last PlantTruth.

usage: standby_soak_test.py WINDPITCH WORK_DIR PLANT_VENDOR PRIMARY_VENDOR SECONDS
"""

import json
import os
import signal
import subprocess
import sys
import threading

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402
from test_domains import take_domain, take_port  # noqa: E402


def main():
    windpitch, work, plant_vendor, primary_vendor, seconds = sys.argv[1:6]
    fresh_directory(work)
    domain = str(take_domain())
    vendors = f"plant={plant_vendor},controller={primary_vendor},monitor=cyclonedds,console=cyclonedds"
    up = subprocess.Popen([windpitch, "up", "--standby", "--dds", vendors, "--domain", domain, "--port",
                           str(take_port()), "--duration", seconds, "--run-dir", work],
                          stdout=open(os.path.join(work, "up.log"), "w"), stderr=subprocess.STDOUT)
    echo = subprocess.Popen([windpitch, "echo", "PlantTruth", "--turbine", "1", "--dds", "cyclonedds", "--domain",
                             domain], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    heard = {"first": None, "last": None, "owners": set(), "on_standby": 0, "last_applied": None}

    def listen():
        for line in echo.stdout:
            t = json.loads(line)
            heard["first"] = heard["first"] or t
            heard["last"] = t
            heard["owners"].add(t["controller_in_command"])
            # A sample flown on the standby: a command applied since the truth before, and the standby's.
            applied = t["commands_applied"] + t["commands_clamped"]
            if heard["last_applied"] is not None and applied > heard["last_applied"]:
                heard["on_standby"] += t["controller_in_command"] == "standby"
            heard["last_applied"] = applied

    listener = threading.Thread(target=listen, daemon=True)
    listener.start()
    up.wait(timeout=float(seconds) + 60)
    echo.send_signal(signal.SIGTERM)
    echo.wait(timeout=10)
    listener.join(timeout=10)
    first, last, owners = heard["first"], heard["last"], heard["owners"]
    failures = []
    if last is None:
        return verdict(["no PlantTruth was heard"], work)
    owners.discard("")  # the first samples, before any command was applied
    samples = last["sample_sequence"] - first["sample_sequence"] + 1
    print(f"plant {plant_vendor}, primary {primary_vendor}: {samples} samples ({samples / 100:.0f} s); command "
          f"changes {last['controller_changes']}, stand-ins {last['commands_stood_in']}, late "
          f"{last['commands_late']}, unanswered {last['samples_unanswered']}; flown on: {sorted(owners)} "
          f"({heard['on_standby']} samples on the standby); round "
          f"trip p50 {last['round_trip_p50_s'] * 1e3:.2f} ms, p90 {last['round_trip_p90_s'] * 1e3:.2f} ms, p99 "
          f"{last['round_trip_p99_s'] * 1e3:.2f} ms, p99.9 {last['round_trip_p999_s'] * 1e3:.2f} ms, max "
          f"{last['round_trip_max_s'] * 1e3:.2f} ms")
    if samples < 0.9 * float(seconds) * 100:
        failures.append(f"only {samples} samples in {seconds} s")
    if last["controller_changes"] != 0:
        failures.append(f"the command changed hands {last['controller_changes']} time(s)")
    if not owners <= {"controller", "standby"}:  # up names the primary "controller"
        failures.append(f"commands of {sorted(owners)} applied")
    if heard["on_standby"] > last["commands_stood_in"]:
        failures.append(f"{heard['on_standby']} samples flown on the standby, but only {last['commands_stood_in']} "
                        "stand-ins: the standby flew as the owner")
    return verdict(failures, work)


if __name__ == "__main__":
    sys.exit(main())
