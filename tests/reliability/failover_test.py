#!/usr/bin/env python3
"""Hot standby: a primary controller (strength 100) and a backup (strength 50)
answer every sample of a real-time plant at 100 Hz; from 8 s of simulation
on, once the primary has been in command for IN_COMMAND_S (a loaded machine
may have made it miss a deadline and hand over since it joined), the primary is
killed (SIGKILL) or hung (SIGSTOP, then SIGCONT 3 s later). The primary
starts PRIMARY_JOINS_AFTER_S after the plant, so the backup is in command
first.

From the plant's own record of every sample (PlantTruth, through `windpitch
echo`): the primary is in command before the fault (a hand-over before it,
after a deadline the primary missed or because the primary joined after the
backup, is printed; that a weaker controller never interleaves is stripped of
timing in stranger_test's AWeakerStandby, in lockstep); the backup's first
applied command comes at most MAX_TAKEOVER_SAMPLES control periods after the
primary's last, and moves the applied reference by no more than the largest
step of the second before it (bumpless); a hung primary that comes back takes
command again (after the plant's --failback-after, 1 s); the monitor raises
controller_changed, and no constraint or speed alarm is raised from 1 s before
the change to 3 s after it.

usage: failover_test.py WINDPITCH WORK_DIR PRIMARY_VENDOR BACKUP_VENDOR kill|stop DOMAIN
"""

import json
import math
import os
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402

SAMPLE_TIME_S = 0.01
FAULT_AT_S = 8.0            # simulation time of the kill or the stop, at the earliest
PRIMARY_JOINS_AFTER_S = 1.0  # wall time after the plant's start
IN_COMMAND_S = 1.5          # the primary in command this long before it
RESUME_AFTER_S = 3.0        # SIGCONT this long after SIGSTOP
RUN_S = 20.0
MAX_TAKEOVER_SAMPLES = 3    # the aim: within 3 control periods at 100 Hz
CONSTRAINT_ALARMS = {"ALARM_E1_CONSTRAINT", "ALARM_E2_CONSTRAINT", "ALARM_ROTOR_SPEED_LIMIT",
                     "ALARM_ROTOR_ACCELERATION_LIMIT"}


def main():
    windpitch, work, primary_vendor, backup_vendor, how, domain = sys.argv[1:7]
    fresh_directory(work)
    failures = []
    dds = ["--domain", domain]
    log = open(os.path.join(work, "services.log"), "w")

    def start(args, vendor):
        return subprocess.Popen([windpitch] + args + ["--dds", vendor] + dds, stdout=log, stderr=log)

    monitor = start(["monitor", "--journal", f"{work}/alarms.jsonl", "--report", f"{work}/report.json"], "cyclonedds")
    backup = start(["controller", "--name", "backup", "--strength", "50"], backup_vendor)
    echo = subprocess.Popen([windpitch, "echo", "PlantTruth", "--turbine", "1", "--dds", "cyclonedds"] + dds,
                            stdout=subprocess.PIPE, stderr=log, text=True)
    time.sleep(1.5)  # discovery, before the plant's first sample
    plant = start(["plant", "--scenario", "scenarios/fault_free.yaml", "--duration", str(RUN_S)], "fastdds")
    # The primary joins late, as after its own restart: the backup is in
    # command first, then stands by while its references are not applied,
    # which its actuator model must survive to take over without a jump.
    time.sleep(PRIMARY_JOINS_AFTER_S)
    primary = start(["controller", "--name", "primary", "--strength", "100"], primary_vendor)

    truths, faulted_at, resumed = [], None, False
    window = round(IN_COMMAND_S / SAMPLE_TIME_S)
    for line in echo.stdout:
        t = json.loads(line)
        truths.append(t)
        primary_in_command = len(truths) > window and all(
            x["controller_in_command"] == "primary" for x in truths[-window:])
        if faulted_at is None and t["sim_time_s"] >= FAULT_AT_S and primary_in_command:
            primary.send_signal(signal.SIGKILL if how == "kill" else signal.SIGSTOP)
            faulted_at = t["sim_time_s"]
        if how == "stop" and not resumed and faulted_at is not None and t["sim_time_s"] >= faulted_at + RESUME_AFTER_S:
            primary.send_signal(signal.SIGCONT)
            resumed = True
        if t["sim_time_s"] >= RUN_S - 2 * SAMPLE_TIME_S:
            break
    plant.wait(timeout=30)
    for p in (primary, backup, monitor, echo):
        if p.poll() is None:
            p.send_signal(signal.SIGTERM)
    for p in (primary, backup, monitor, echo):
        try:
            p.wait(timeout=10)
        except subprocess.TimeoutExpired:
            p.kill()
    if faulted_at is None:
        return verdict([f"the primary was never in command for {IN_COMMAND_S} s from {FAULT_AT_S} s on"], work)

    # Who was applied at each sample k: PlantTruth k+1 carries the count of
    # applied commands and whose was applied last.
    by_seq = {t["sample_sequence"]: t for t in truths}
    applied = {}
    for k in sorted(by_seq):
        after = by_seq.get(k + 1)
        if after is None:
            continue
        count = lambda t: t["commands_applied"] + t["commands_clamped"]  # noqa: E731
        if count(after) > count(by_seq[k]):
            applied[k] = after["controller_in_command"]
    fault_k = round(faulted_at / SAMPLE_TIME_S)
    before = sorted(k for k in applied if k < fault_k)
    handovers = [k for i, k in enumerate(before) if i > 0 and applied[k] != applied[before[i - 1]]]
    print(f"hand-overs before the fault (the primary's late join, and any deadline it missed on a loaded "
          f"machine): {len(handovers)} {handovers[:6]}")
    last_primary = max((k for k in applied if applied[k] == "primary" and k <= fault_k + 50), default=None)
    if last_primary is None or last_primary < fault_k - 5:
        failures.append(f"the primary was not in command at the fault (its last applied sample: {last_primary})")
    first_backup = min((k for k in applied if applied[k] == "backup" and last_primary is not None and
                        k > last_primary), default=None)
    if last_primary is None or first_backup is None:
        failures.append("the backup never took command after the primary's last command")
        takeover = None
    else:
        takeover = first_backup - last_primary
        print(f"takeover: primary's last applied command at sample {last_primary}, backup's first at "
              f"{first_backup}: {takeover} control period(s), {takeover * SAMPLE_TIME_S * 1000:.0f} ms")
        if takeover > MAX_TAKEOVER_SAMPLES:
            failures.append(f"the backup took {takeover} control periods, more than {MAX_TAKEOVER_SAMPLES}")
        # Bumpless: the backup's first reference continues the primary's
        # (its actuator model ran on the references applied, not on its own).
        reference = lambda k: by_seq[k + 1]["pitch_reference_applied_rad"][0]  # noqa: E731
        steps = [abs(reference(k) - reference(k - 1)) for k in range(last_primary - 100, last_primary + 1)
                 if k in applied and k - 1 in applied]
        jump = abs(reference(first_backup) - reference(last_primary))
        print(f"the takeover's reference step: {math.degrees(jump):.3f} deg; the largest in the second "
              f"before: {math.degrees(max(steps, default=0)):.3f} deg")
        if not steps or jump > max(steps):
            failures.append(f"the takeover moved the reference by {math.degrees(jump):.3f} deg, more than any "
                            f"step of the second before ({math.degrees(max(steps, default=0)):.3f} deg)")
    unanswered = [k for k in range(fault_k - 100, fault_k + 300) if k in by_seq and k + 1 in by_seq and k not in applied]
    print(f"samples without an applied command from 1 s before the fault to 3 s after: {len(unanswered)}")
    if how == "stop":
        back = [k for k in applied if applied[k] == "primary" and first_backup is not None and k > first_backup]
        if not back:
            failures.append("the primary did not take command back after it resumed")
        else:
            print(f"the primary took command back at sample {back[0]} "
                  f"({(back[0] - fault_k) * SAMPLE_TIME_S:.2f} s after the stop)")
    peak = max(t["rotor_speed_rad_s"] for t in truths if t["sim_time_s"] >= FAULT_AT_S - 1)
    print(f"peak rotor speed from 1 s before the fault: {peak:.5f} rad/s")

    alarms = [json.loads(line) for line in open(f"{work}/alarms.jsonl")]
    # Each transition to active (a first raise, or one returned unacknowledged
    # and breached again, the same occurrence) at the time it took that state.
    changed = [a for a in alarms if a["kind"] == "ALARM_CONTROLLER_CHANGED" and a["state"] == "ALARM_ACTIVE_UNACKED"]
    if not any(a["changed_sim_time_s"] >= faulted_at - 0.5 for a in changed):
        failures.append("no controller_changed alarm at the takeover")
    breaches = [a for a in alarms if a["kind"] in CONSTRAINT_ALARMS and a["state"] == "ALARM_ACTIVE_UNACKED"
                and faulted_at - 1 <= a["changed_sim_time_s"] <= faulted_at + 3]
    for a in breaches:
        failures.append(f"{a['kind']} raised at {a['changed_sim_time_s']:.2f} s during the change: {a['message']}")
    return verdict(failures, work)


if __name__ == "__main__":
    sys.exit(main())
