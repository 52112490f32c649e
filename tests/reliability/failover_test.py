#!/usr/bin/env python3
"""Hot standby, bumpless: a primary controller (strength 100) and a backup
(strength 50) answer every sample of a real-time plant at 100 Hz. The backup
is in command first (the primary is started once the backup is), so that it
stands by with a history of its own; at a random moment of FAULT_WINDOW_S
(the seed's), once the primary has been in command IN_COMMAND_S, the primary
is killed (SIGKILL) or hung (SIGSTOP, SIGCONT RESUME_AFTER_S later).

From the plant's record of every sample (PlantTruth) and every controller's
state of every sample (ControllerState), each sample is judged on the state
of the controller whose command was applied for it, as the monitor judges:
- e1 and e2 inside that law's bounds on every sample from JUDGED_FROM_S on;
- the backup's first applied command at most MAX_TAKEOVER_SAMPLES periods
  after the primary's last; the step the takeover adds (the backup's command
  against the primary's at the last sample the primary flew) within the
  noise's median step (Set 1's noise moves the reference by degrees a
  sample: the loop's own step is printed, not judged);
- in the second before the fault, the backup's command (not applied) within
  the noise's median step of the primary's (applied) at every sample: what it
  would have flown is what was flown;
- a hung primary that comes back takes command again, adding no more;
- the monitor raises controller_changed, and no constraint, speed or
  acceleration alarm from JUDGED_FROM_S on.

usage: failover_test.py WINDPITCH WORK_DIR PRIMARY_VENDOR BACKUP_VENDOR kill|stop SCENARIO[,SCENARIO...] SEED [REPEAT]
(REPEAT runs, seeds SEED, SEED+1, ..., the scenarios in turn: the stress label's)
"""

import json
import math
import os
import random
import re
import signal
import subprocess
import sys
import threading

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402
from test_domains import take_domain  # noqa: E402

SAMPLE_TIME_S = 0.01
FAULT_WINDOW_S = (7.0, 12.0)  # simulation time of the kill or the stop: uniform, the seed's
IN_COMMAND_S = 1.5            # the primary in command this long before it
RESUME_AFTER_S = 3.0          # SIGCONT this long after SIGSTOP
RUN_S = 24.0
JUDGED_FROM_S = 4.0           # after the scenarios' start transient (x(0) above the speed limit)
MAX_TAKEOVER_SAMPLES = 3      # the aim: within 3 control periods at 100 Hz
CONSTRAINT_ALARMS = {"ALARM_E1_CONSTRAINT", "ALARM_E2_CONSTRAINT", "ALARM_ROTOR_SPEED_LIMIT",
                     "ALARM_ROTOR_ACCELERATION_LIMIT"}


def nominal_rotor_speed(config_dir):
    """omega_r,d = omega_g,N / N_g from the turbine file, as the monitor takes it."""
    text = open(os.path.join(config_dir, "turbine", "benchmark_4p8mw.yaml")).read()
    number = lambda key: float(re.search(rf"^\s*{key}:\s*([0-9.eE+-]+)", text, re.M).group(1))  # noqa: E731
    return number("nominal_speed_rad_s") / number("gear_ratio")


def read_lines(pipe, into):
    for line in pipe:
        into.append(json.loads(line))


def one_run(windpitch, work, primary_vendor, backup_vendor, how, scenario, seed, domain):
    fresh_directory(work)
    rng = random.Random(seed)
    fault_from_s = rng.uniform(*FAULT_WINDOW_S)
    print(f"seed {seed}: the primary is {'killed' if how == 'kill' else 'stopped'} at {fault_from_s:.2f} s or "
          f"after, once in command {IN_COMMAND_S} s")
    dds = ["--domain", str(domain)]
    log = open(os.path.join(work, "services.log"), "w")

    def start(args, vendor, **kw):
        return subprocess.Popen([windpitch] + args + ["--dds", vendor] + dds, stderr=log, **kw)

    monitor = start(["monitor", "--journal", f"{work}/alarms.jsonl", "--report", f"{work}/report.json"],
                    "cyclonedds", stdout=log)
    backup = start(["controller", "--name", "backup", "--strength", "50"], backup_vendor, stdout=log)
    truth_echo = start(["echo", "PlantTruth", "--turbine", "1"], "cyclonedds", stdout=subprocess.PIPE, text=True)
    state_echo = start(["echo", "ControllerState", "--turbine", "1"], "fastdds", stdout=subprocess.PIPE, text=True)
    states = []
    state_reader = threading.Thread(target=read_lines, args=(state_echo.stdout, states), daemon=True)
    state_reader.start()
    # Readiness, not a sleep: the plant starts once the backup and the two
    # PlantTruth readers (monitor, echo) are matched.
    plant = start(["plant", "--scenario", scenario, "--duration", str(RUN_S), "--await-controllers",
                   "--wait-for-controllers", "1", "--wait-for-truth-readers", "2"], "fastdds", stdout=log)
    primary = None
    truths, faulted_at, resumed = [], None, False
    window = round(IN_COMMAND_S / SAMPLE_TIME_S)
    for line in truth_echo.stdout:
        t = json.loads(line)
        truths.append(t)
        # The primary joins once the backup is in command, as after its own restart.
        if primary is None and t["controller_in_command"] == "backup":
            primary = start(["controller", "--name", "primary", "--strength", "100"], primary_vendor, stdout=log)
        primary_in_command = len(truths) > window and all(
            x["controller_in_command"] == "primary" for x in truths[-window:])
        if faulted_at is None and t["sim_time_s"] >= fault_from_s and primary_in_command:
            primary.send_signal(signal.SIGKILL if how == "kill" else signal.SIGSTOP)
            faulted_at = t["sim_time_s"]
        if how == "stop" and not resumed and faulted_at is not None and t["sim_time_s"] >= faulted_at + RESUME_AFTER_S:
            primary.send_signal(signal.SIGCONT)
            resumed = True
        if t["sim_time_s"] >= RUN_S - 2 * SAMPLE_TIME_S:
            break
    plant.wait(timeout=30)
    children = [p for p in (primary, backup, monitor, truth_echo, state_echo) if p is not None]
    for p in children:
        if p.poll() is None:
            p.send_signal(signal.SIGTERM)
    for p in children:
        try:
            p.wait(timeout=10)
        except subprocess.TimeoutExpired:
            p.kill()
    state_reader.join(timeout=5)
    with open(os.path.join(work, "truths.jsonl"), "w") as f:
        f.writelines(json.dumps(t) + "\n" for t in truths)
    with open(os.path.join(work, "states.jsonl"), "w") as f:
        f.writelines(json.dumps(s) + "\n" for s in states)
    if faulted_at is None:
        return [f"the primary was never in command for {IN_COMMAND_S} s from {fault_from_s:.2f} s on"]
    return judge(work, truths, states, faulted_at, how, nominal_rotor_speed(CONFIG_DIR))


def judge(work, truths, states, faulted_at, how, rotor_speed_reference):
    failures = []
    by_seq = {t["sample_sequence"]: t for t in truths}
    state = {(s["measurement_sequence"], s["controller_name"]): s for s in states}
    # Who was applied for sample k: PlantTruth k+1 counts the commands applied
    # and names whose was applied last.
    applied = {}
    for k in sorted(by_seq):
        after = by_seq.get(k + 1)
        if after is None:
            continue
        count = lambda t: t["commands_applied"] + t["commands_clamped"]  # noqa: E731
        if count(after) > count(by_seq[k]):
            applied[k] = after["controller_in_command"]
    reference = lambda k: by_seq[k + 1]["pitch_reference_applied_rad"][0]  # noqa: E731
    fault_k = round(faulted_at / SAMPLE_TIME_S)
    last = truths[-1]
    print(f"command changes {last['controller_changes']}, stand-ins {last['commands_stood_in']}, "
          f"late {last['commands_late']}, unanswered {last['samples_unanswered']}; round trip p50 "
          f"{last['round_trip_p50_s'] * 1e3:.2f} ms, p99 {last['round_trip_p99_s'] * 1e3:.2f} ms, "
          f"max {last['round_trip_max_s'] * 1e3:.2f} ms")

    # The noise's step: the median sample-to-sample move of the applied
    # reference, one controller flying (Set 1's sensor noise moves it).
    steps = sorted(abs(reference(k) - reference(k - 1)) for k in applied
                   if k - 1 in applied and applied[k] == applied[k - 1] and k + 1 in by_seq)
    noise_step = steps[len(steps) // 2] if steps else 0.0

    last_primary = max((k for k in applied if applied[k] == "primary" and k <= fault_k + 50), default=None)
    if last_primary is None or last_primary < fault_k - 5:
        failures.append(f"the primary was not in command at the fault (its last applied sample: {last_primary})")
        return failures
    first_backup = min((k for k in applied if applied[k] == "backup" and k > last_primary), default=None)
    if first_backup is None:
        return failures + ["the backup never took command after the primary's last command"]
    takeover = first_backup - last_primary
    print(f"takeover: primary's last applied command at sample {last_primary}, backup's first at {first_backup}: "
          f"{takeover} control period(s)")
    if takeover > MAX_TAKEOVER_SAMPLES:
        failures.append(f"the backup took {takeover} control periods, more than {MAX_TAKEOVER_SAMPLES}")
    failures += bump(state, reference, by_seq, applied, last_primary, first_backup, "primary", "backup",
                     noise_step, "the takeover")

    # What the backup would have flown, in the second before the fault.
    apart = [(k, abs(state[(k, "backup")]["pitch_reference_rad"][0] - state[(k, "primary")]["pitch_reference_rad"][0]))
             for k in range(fault_k - 100, fault_k) if (k, "backup") in state and (k, "primary") in state]
    worst = max(apart, key=lambda x: x[1], default=(None, 0.0))
    print(f"the backup's command against the primary's in the second before the fault ({len(apart)} samples): "
          f"at most {math.degrees(worst[1]):.3f} deg (sample {worst[0]}); the noise's median step "
          f"{math.degrees(noise_step):.3f} deg")
    if len(apart) < 50:
        failures.append(f"only {len(apart)} samples of the second before the fault have both controllers' states")
    elif worst[1] > noise_step:
        failures.append(f"the backup's command was {math.degrees(worst[1]):.3f} deg from the primary's at sample "
                        f"{worst[0]}, more than the noise's median step {math.degrees(noise_step):.3f} deg")
    if how == "stop":
        back = min((k for k in applied if applied[k] == "primary" and k > first_backup), default=None)
        if back is None:
            failures.append("the primary did not take command back after it resumed")
        else:
            print(f"the primary took command back at sample {back} ({(back - fault_k) * SAMPLE_TIME_S:.2f} s "
                  "after the stop)")
            failures += bump(state, reference, by_seq, applied, back - 1, back, "backup", "primary", noise_step,
                             "the failback")

    # Every sample on the state of the controller flying it, as the monitor judges.
    judged, outside, missing = 0, [], 0
    for k, who in sorted(applied.items()):
        t = by_seq[k]
        s = state.get((k, who))
        if t["sim_time_s"] < JUDGED_FROM_S:
            continue
        if s is None:
            missing += 1
            continue
        judged += 1
        e1 = t["rotor_speed_rad_s"] - rotor_speed_reference
        e2 = t["rotor_acceleration_rad_s2"] - s["alpha1_rad_s2"]
        if not (s["e1_lower_rad_s"] < e1 < s["e1_upper_rad_s"] and s["e2_lower_rad_s2"] < e2 < s["e2_upper_rad_s2"]):
            outside.append(f"{t['sim_time_s']:.2f} s ({who}): e1 {e1:+.4f} in ({s['e1_lower_rad_s']:+.4f}, "
                           f"{s['e1_upper_rad_s']:+.4f}), e2 {e2:+.4f} in ({s['e2_lower_rad_s2']:+.4f}, "
                           f"{s['e2_upper_rad_s2']:+.4f})")
    print(f"samples judged from {JUDGED_FROM_S} s on: {judged}, outside their bounds: {len(outside)}, without the "
          f"flying controller's state: {missing}")
    if outside:
        failures.append(f"{len(outside)} samples outside their bounds, the first: {outside[:3]}")
    if judged < 0.9 * (RUN_S - JUDGED_FROM_S) / SAMPLE_TIME_S:
        failures.append(f"only {judged} samples judged")
    peak = max(t["rotor_speed_rad_s"] for t in truths if t["sim_time_s"] >= JUDGED_FROM_S)
    print(f"peak rotor speed from {JUDGED_FROM_S} s: {peak:.5f} rad/s")

    alarms = [json.loads(line) for line in open(f"{work}/alarms.jsonl")]
    raised = [a for a in alarms if a["state"] == "ALARM_ACTIVE_UNACKED"]
    if not any(a["kind"] == "ALARM_CONTROLLER_CHANGED" and a["changed_sim_time_s"] >= faulted_at - 0.5 for a in raised):
        failures.append("no controller_changed alarm at the takeover")
    for a in raised:
        if a["kind"] in CONSTRAINT_ALARMS and a["changed_sim_time_s"] >= JUDGED_FROM_S:
            failures.append(f"{a['kind']} raised at {a['changed_sim_time_s']:.2f} s: {a['message']}")
    return failures


def bump(state, reference, by_seq, applied, before, at, owner, taker, noise_step, what):
    """The step a change of controller adds to the reference: the new
    controller's command against the old one's at the last sample the old
    one flew (both computed it). The step itself, `at` against `before`, is
    that plus the loop's own step under the noise, printed against the
    largest of the second before (as large one sample in a hundred)."""
    steps = [abs(reference(k) - reference(k - 1)) for k in range(before - 100, before + 1)
             if k in applied and k - 1 in applied and k + 1 in by_seq]
    print(f"{what}'s reference step: {math.degrees(abs(reference(at) - reference(before))):.3f} deg; the largest "
          f"in the second before: {math.degrees(max(steps, default=0)):.3f} deg")
    # A killed owner may have sent its last command but not its state: the
    # latest sample of the last few that has both.
    both = [k for k in range(before, before - 5, -1) if (k, owner) in state and (k, taker) in state]
    if not both:
        return [f"{what}: no state of both controllers in the 5 samples to {before}, the last the {owner} flew"]
    k = both[0]
    added = abs(state[(k, taker)]["pitch_reference_rad"][0] - state[(k, owner)]["pitch_reference_rad"][0])
    print(f"{what}'s bump: the {taker}'s command {math.degrees(added):.3f} deg from the {owner}'s at sample {k} "
          f"(the noise's median step {math.degrees(noise_step):.3f} deg)")
    if added > noise_step:
        return [f"{what} added {math.degrees(added):.3f} deg to the reference, more than the noise's median step "
                f"{math.degrees(noise_step):.3f} deg"]
    return []


CONFIG_DIR = os.path.join(HERE, os.pardir, os.pardir, "config")


def main():
    windpitch, work, primary_vendor, backup_vendor, how, scenarios, seed = sys.argv[1:8]
    repeat = int(sys.argv[8]) if len(sys.argv) > 8 else 1
    scenarios = scenarios.split(",")
    domain = take_domain()
    failures = []
    for i in range(repeat):
        run_dir = os.path.join(work, f"run{i}") if repeat > 1 else work
        scenario = scenarios[i % len(scenarios)]
        print(f"run {i + 1} of {repeat}: {os.path.basename(scenario)}")
        found = one_run(windpitch, run_dir, primary_vendor, backup_vendor, how, scenario, int(seed) + i, domain)
        failures += [f"seed {int(seed) + i}: {f}" for f in found]
        print(f"run {i + 1} of {repeat}: {'ok' if not found else 'FAILED'}", flush=True)
    return verdict(failures, work)


if __name__ == "__main__":
    sys.exit(main())
