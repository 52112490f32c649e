#!/usr/bin/env python3
"""The closed loop in real time at 100 Hz for 60 s, started by `windpitch up`
with mixed vendors.

fault_free: no e1 or e2 constraint alarm after the start, and the plant
reports how many commands came late (fewer than 1 %).
severe_fault (tests/integration/severe_fault.yaml): the rotor-speed and
power-band alarms are raised during the fault and return after it.

usage: realtime_test.py WINDPITCH WORK_DIR SCENARIO DOMAIN PORT
"""

import json
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402

DURATION_S = 62


def journal(path):
    with open(path) as f:
        return [json.loads(line) for line in f]


def main():
    windpitch, work, scenario, domain, port = sys.argv[1:6]
    fresh_directory(work)
    failures = []
    up = subprocess.run([windpitch, "up", "--scenario", scenario, "--duration", str(DURATION_S), "--domain", domain,
                         "--port", port, "--run-dir", work,
                         "--dds", "plant=fastdds,controller=cyclonedds,monitor=fastdds,console=cyclonedds"],
                        capture_output=True, text=True, timeout=DURATION_S + 60)
    out = up.stdout
    with open(os.path.join(work, "up.log"), "w") as f:
        f.write(out)
    if up.returncode != 0:
        failures.append(f"windpitch up ended with {up.returncode}")
    late = re.search(r"\[plant\] .*?(\d+) samples to t = ([\d.]+) s.*?late (\d+)", out)
    if not late:
        failures.append("the plant did not report its late commands")
    else:
        samples, sim_time, late_count = int(late.group(1)), float(late.group(2)), int(late.group(3))
        print(f"{samples} samples to t = {sim_time} s, {late_count} late commands")
        if sim_time < 60:
            failures.append(f"the plant ran {sim_time} s, not 60")
        if late_count > 0.01 * samples:
            failures.append(f"{late_count} of {samples} commands came late")
    alarms = journal(os.path.join(work, "monitor-alarms.jsonl"))
    raised = [a for a in alarms if a["state"] == "ALARM_ACTIVE_UNACKED"]
    for a in raised:
        print("raised", a["kind"], "at", round(a["changed_sim_time_s"], 2), "s:", a["message"])

    if os.path.basename(scenario).startswith("fault_free"):
        constraint = [a for a in raised if a["kind"] in ("ALARM_E1_CONSTRAINT", "ALARM_E2_CONSTRAINT")]
        if constraint:
            failures.append(f"{len(constraint)} constraint alarms in the fault-free run")
    else:
        for kind in ("ALARM_ROTOR_SPEED_LIMIT", "ALARM_POWER_BAND"):
            during = [a for a in alarms if a["kind"] == kind and a["state"] == "ALARM_ACTIVE_UNACKED"
                      and 20 <= a["changed_sim_time_s"] <= 32]
            back = [a for a in alarms if a["kind"] == kind and a["state"] == "ALARM_RETURNED_UNACKED"
                    and a["changed_sim_time_s"] > 20]
            if not during:
                failures.append(f"{kind} was not raised during the fault")
            if not back:
                failures.append(f"{kind} did not return after the fault")

    return verdict(failures, f"logs in {work}")


if __name__ == "__main__":
    sys.exit(main())
