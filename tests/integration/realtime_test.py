#!/usr/bin/env python3
"""The closed loop in real time at 100 Hz for 60 s, started by `windpitch up`
with mixed vendors.

Both scenarios, from the plant's and the monitor's reports: at least 99 % of
the samples answered in time by a command that was applied (a soft
real-time loop may miss one in a hundred, no more), at most 1 % unanswered,
late or behind the plant's deadline (overruns); the monitor judged every
sample and checked e1 and e2 against the controller's state of that very
sample on all of them but those the controller did not answer in time and
those of the first START_S (while the services discover each other), and
never went a second without it (no controller_state_missing alarm).
fault_free: no e1 or e2 constraint alarm.
severe_fault (tests/integration/severe_fault.yaml): the rotor-speed and
power-band alarms are raised during the fault and return after it.

usage: realtime_test.py WINDPITCH WORK_DIR SCENARIO
"""

import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402
from test_domains import take_domain, take_port  # noqa: E402

DURATION_S = 62
SAMPLE_TIME_S = 0.01
START_S = 2.0  # discovery: the monitor may match the plant before the controller


def journal(path):
    with open(path) as f:
        return [json.loads(line) for line in f]


def main():
    windpitch, work, scenario = sys.argv[1:4]
    domain, port = str(take_domain()), str(take_port())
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
    try:
        with open(os.path.join(work, "plant-report.json")) as f:
            report = json.load(f)
        plant = report["turbines"][0]
        overrun_count = report["deadline_overruns"]
    except (OSError, ValueError, KeyError, IndexError) as e:
        failures.append(f"the plant did not report its commands and overruns: {e}")
        return verdict(failures, f"logs in {work}")
    samples, sim_time = plant["samples"], plant["time_s"]
    applied, clamped, rejected, late, unanswered = (plant[k] for k in (
        "commands_applied", "commands_clamped", "commands_rejected", "late", "samples_without_answer"))
    print(f"{samples} samples to t = {sim_time} s: applied {applied}, clamped {clamped}, rejected {rejected}, "
          f"late {late}, unanswered {unanswered}, overruns {overrun_count}")
    if sim_time < 60:
        failures.append(f"the plant ran {sim_time} s, not 60")
    if applied + clamped < 0.99 * samples:
        failures.append(f"only {applied + clamped} of {samples} samples were answered in time by an applied command")
    for count, what in ((unanswered, "samples without an answer"), (late, "late commands"),
                        (overrun_count, "deadline overruns"), (rejected, "rejected commands")):
        if count > 0.01 * samples:
            failures.append(f"{count} {what} in {samples} samples")

    try:
        with open(os.path.join(work, "monitor-report.json")) as f:
            turbine = json.load(f)["turbines"][0]
    except (OSError, ValueError, KeyError, IndexError) as e:
        failures.append(f"no monitor report with the turbine: {e}")
        return verdict(failures, f"logs in {work}")
    judged, checked = turbine["samples"], turbine["constraint_checked_samples"]
    unchecked, last_unchecked = turbine["samples_without_controller_state"], \
        turbine["last_sample_without_controller_state_s"]
    print(f"the monitor judged {judged} samples, checked e1 and e2 on {checked}; {unchecked} without the "
          f"controller's state, the last at {last_unchecked} s")
    if judged < 0.99 * samples:
        failures.append(f"the monitor judged {judged} of the plant's {samples} samples")
    if checked + unchecked != judged or unchecked > unanswered + START_S / SAMPLE_TIME_S:
        failures.append(f"the monitor judged {unchecked} samples without checking their constraints, more than "
                        f"the {unanswered} the controller did not answer in time and the first {START_S} s")
    alarms = journal(os.path.join(work, "monitor-alarms.jsonl"))
    raised = [a for a in alarms if a["state"] == "ALARM_ACTIVE_UNACKED"]
    for a in raised:
        print("raised", a["kind"], "at", round(a["changed_sim_time_s"], 2), "s:", a["message"])

    missing = [a for a in raised if a["kind"] == "ALARM_CONTROLLER_STATE_MISSING"]
    if missing:
        failures.append(f"controller_state_missing raised at {missing[0]['changed_sim_time_s']:.2f} s")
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
