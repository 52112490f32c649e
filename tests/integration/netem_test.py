#!/usr/bin/env python3
"""The closed loop on bad networks. Plant (Cyclone DDS), controller (Fast DDS,
MNACC) and monitor (Cyclone DDS) each on a host of its own (network
namespaces, tests/common/test_network.py), in real time, fault-free, for
RUN_S simulated seconds. From IMPAIR_AT_S on, every host's outgoing link is
impaired:

  reference    nothing
  loss_5       5 % of packets dropped
  loss_20      20 % dropped
  delay_5ms    5 ms delay with 2 ms jitter (uniform), packets may reorder
  partition_2s the plant cut off from everyone for 2 s (at PARTITION_AT_S)

This machine's kernel has no netem (CONFIG_NET_SCH_NETEM is not set), so the
impairments are what netem would do, built from netfilter: iptables'
statistic match drops packets at random, and an NFQUEUE stage
(tests/integration/net_delay.cpp) holds each packet for the delay.

What each does is printed as one table row (PM, rotor speed margin, late
answers and how many of them were applied for want of a timely one,
unanswered samples, alarms) and written to WORK_DIR/results.json. Asserted:
in every case the rotor stays below its limit delta_omega_r after the
start-up transient (the loop keeps its constraints; the plant holds, then
feathers, when commands stop coming, so this holds through the partition
too); without the partition no constraint alarm (e1, e2, rotor speed) is
raised after it, the plant never feathers and the worst power deviation
(PM max) stays within PM_MAX_RATIO of the reference run's (a late answer is
still applied: holding the last one instead tripled it on the 5 ms delay,
which makes every answer late); during the partition the
monitor raises measurement_stale, and after it commands are applied again
within RESUME_WITHIN_S and the rotor is back within 2 % of nominal by the
end.

usage: netem_test.py WINDPITCH WORK_DIR CONFIG_DIR NET_DELAY [CASE ...]
(the reference run is always made: the other cases are judged against it)
"""

import json
import os
import signal
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, skip  # noqa: E402
import test_network  # noqa: E402

PREFIX = "wpn"
HOSTS = {"plant": ("10.77.0.1", "cyclonedds"), "controller": ("10.77.0.2", "fastdds"),
         "monitor": ("10.77.0.3", "cyclonedds")}
RUN_S = 25.0
IMPAIR_AT_S = 3.0          # after the start-up transient of x(0)
PARTITION_AT_S, PARTITION_S = 10.0, 2.0
RESUME_WITHIN_S = 1.0
PM_MAX_RATIO = 2.0         # a 10 ms longer round trip costs a few degrees of phase at the loop's ~1 Hz crossover
ROTOR_SPEED_LIMIT = 1.736  # delta_omega_r [rad/s]
NOMINAL = 162.0 / 95.0     # omega_r,d [rad/s]
CONSTRAINT_ALARMS = {"ALARM_E1_CONSTRAINT", "ALARM_E2_CONSTRAINT", "ALARM_ROTOR_SPEED_LIMIT"}
CASES = {
    "reference": {},
    "loss_5": {"loss": 0.05},
    "loss_20": {"loss": 0.20},
    "delay_5ms": {"delay_ms": 5, "jitter_ms": 2},
    "partition_2s": {"partition": True},
}


def iptables(host, *rule):
    test_network.sh(*test_network.in_host(PREFIX, host, ["iptables", *rule]))


def impair(case, net_delay, log):
    """Sets the case's impairment on every host's outgoing link; returns the
    delay stages started (to stop)."""
    stages = []
    for i, host in enumerate(HOSTS):
        if "loss" in case:
            iptables(host, "-A", "OUTPUT", "-o", "wp0", "-m", "statistic", "--mode", "random", "--probability",
                     str(case["loss"]), "-j", "DROP")
        if "delay_ms" in case:
            iptables(host, "-A", "OUTPUT", "-o", "wp0", "-j", "NFQUEUE", "--queue-num", "0", "--queue-bypass")
            stages.append(subprocess.Popen(test_network.in_host(PREFIX, host, [
                net_delay, "--queue", "0", "--delay-ms", str(case["delay_ms"]), "--jitter-ms",
                str(case["jitter_ms"]), "--seed", str(i + 1)]), stdout=log, stderr=log))
    return stages


def partition(on):
    action = "-I" if on else "-D"
    iptables("plant", action, "OUTPUT", "-o", "wp0", "-j", "DROP")
    iptables("plant", action, "INPUT", "-i", "wp0", "-j", "DROP")


def stop(processes):
    for p in processes:
        if p.poll() is None:
            p.send_signal(signal.SIGTERM)
    for p in processes:
        try:
            p.wait(timeout=15)
        except subprocess.TimeoutExpired:
            p.kill()


def plant_counts(report_path):
    """commands late, late applied and samples without an answer of turbine 1, from the plant's run report."""
    turbine = json.load(open(report_path))["turbines"][0]
    return {"late": turbine["late"], "late_applied": turbine["late_applied"],
            "unanswered": turbine["samples_without_answer"]}


def run_case(name, case, windpitch, work, net_delay, env, reference):
    """One run; returns (row, failures). reference: the reference run's row (None for itself)."""
    here = fresh_directory(os.path.join(work, name))
    log = open(os.path.join(here, "services.log"), "w")
    journal, report = os.path.join(here, "alarms.jsonl"), os.path.join(here, "report.json")
    test_network.teardown(PREFIX)
    test_network.build(PREFIX, {h: a for h, (a, _) in HOSTS.items()})
    failures = test_network.escapes(PREFIX, HOSTS)

    def start(host, args, **kw):
        argv = [windpitch, *args, "--dds", HOSTS[host][1], "--domain", "0"]
        return subprocess.Popen(test_network.in_host(PREFIX, host, argv), env=env, **kw)

    services = [start("monitor", ["monitor", "--journal", journal, "--report", report], stdout=log, stderr=log),
                start("controller", ["controller", "--law", "mnacc"], stdout=log, stderr=log)]
    echo = start("monitor", ["echo", "PlantTruth", "--turbine", "1"], stdout=subprocess.PIPE, stderr=log, text=True)
    plant_log, plant_report = os.path.join(here, "plant.log"), os.path.join(here, "plant-report.json")
    # Readiness across the network: the plant starts once the controller and
    # both PlantTruth readers (monitor, echo) are matched.
    plant = start("plant", ["plant", "--scenario", "scenarios/fault_free.yaml", "--duration", str(RUN_S),
                            "--await-controllers", "--wait-for-truth-readers", "2", "--report", plant_report],
                  stdout=open(plant_log, "w"), stderr=subprocess.STDOUT)
    stages, truths, impaired, cut = [], [], False, None
    healed = []  # the simulation time the partition ended (nothing arrives during it: a timer ends it)
    cut_at = {}  # the simulation and monotonic times the partition began

    def heal():
        partition(False)
        # The plant runs in real time: the partition ends at its start's
        # simulation time plus the wall time it lasted. (The last truth heard
        # is the one before the partition until the network delivers again,
        # which on a loaded machine can take longer than removing the rule.)
        healed.append(cut_at["sim_time_s"] + time.monotonic() - cut_at["monotonic_s"])
    try:
        for line in echo.stdout:
            t = json.loads(line)
            truths.append(t)
            if not impaired and t["sim_time_s"] >= IMPAIR_AT_S:
                stages = impair(case, net_delay, log)
                impaired = True
            if case.get("partition") and cut is None and t["sim_time_s"] >= PARTITION_AT_S:
                partition(True)
                cut_at.update(sim_time_s=t["sim_time_s"], monotonic_s=time.monotonic())
                cut = threading.Timer(PARTITION_S, heal)
                cut.start()
            if t["sim_time_s"] >= RUN_S - 0.02:
                break
        plant.wait(timeout=30)
    finally:
        if cut is not None:
            cut.join()
        stop([echo] + stages + services + [plant])
        test_network.teardown(PREFIX)

    if not truths or truths[-1]["sim_time_s"] < RUN_S - 1:
        return None, failures + [f"{name}: the run did not reach its end ({len(truths)} samples heard)"]
    after = [t for t in truths if t["sim_time_s"] >= IMPAIR_AT_S]
    peak = max(t["rotor_speed_rad_s"] for t in after)
    turbine = json.load(open(report))["turbines"][0]
    alarms = [json.loads(x) for x in open(journal)]
    # Raised while impaired (at the end the plant stops: its streams go stale, then it is lost).
    raised = sorted({a["kind"] for a in alarms if a["state"] == "ALARM_ACTIVE_UNACKED"
                     and IMPAIR_AT_S <= a["changed_sim_time_s"] < RUN_S - 0.5})
    row = {"case": name, "pm_max_percent": turbine["pm_percent"]["max"], "pm_mean_percent": turbine["pm_percent"]["mean"],
           "peak_rotor_rad_s": peak, "rotor_margin_rad_s": ROTOR_SPEED_LIMIT - peak,
           "safe_mode_samples": sum(1 for t in after if t["mode"] == "PLANT_SAFE_FEATHERING"),
           **plant_counts(plant_report), "alarms_raised": raised}

    if peak >= ROTOR_SPEED_LIMIT:
        failures.append(f"{name}: rotor {peak:.4f} rad/s reached its limit {ROTOR_SPEED_LIMIT} rad/s")
    if not case.get("partition"):
        if CONSTRAINT_ALARMS & set(raised):
            failures.append(f"{name}: constraint alarms raised: {sorted(CONSTRAINT_ALARMS & set(raised))}")
        if row["safe_mode_samples"]:
            failures.append(f"{name}: the plant feathered for {row['safe_mode_samples']} samples")
        if reference and row["pm_max_percent"] > PM_MAX_RATIO * reference["pm_max_percent"]:
            failures.append(f"{name}: PM max {row['pm_max_percent']:.3f} % is more than {PM_MAX_RATIO} times the "
                            f"reference run's {reference['pm_max_percent']:.3f} %")
        return row, failures
    if not healed:
        return row, failures + ["the partition never ended"]
    healed = healed[0]
    stale = [a for a in alarms if a["kind"] == "ALARM_MEASUREMENT_STALE" and a["state"] == "ALARM_ACTIVE_UNACKED"
             and PARTITION_AT_S <= a["changed_sim_time_s"] <= healed + 0.5]
    if not stale:
        failures.append(f"{name}: the monitor did not raise measurement_stale during the partition")

    def applied(t):
        return t["commands_applied"] + t["commands_clamped"]
    later = [t for t in truths if t["sim_time_s"] >= healed]
    resumed = next((b["sim_time_s"] for a, b in zip(later, later[1:]) if applied(b) > applied(a)), None)
    row["commands_again_after_s"] = None if resumed is None else resumed - healed
    if resumed is None or resumed - healed > RESUME_WITHIN_S:
        failures.append(f"{name}: commands were not applied again within {RESUME_WITHIN_S} s of the partition's end")
    if abs(truths[-1]["rotor_speed_rad_s"] / NOMINAL - 1) > 0.02 or truths[-1]["mode"] != "PLANT_NORMAL":
        failures.append(f"{name}: not regulating at the end: {truths[-1]['rotor_speed_rad_s']:.4f} rad/s, "
                        f"{truths[-1]['mode']}")
    return row, failures


def main():
    windpitch, work, config, net_delay = sys.argv[1:5]
    chosen = ["reference"] + [c for c in sys.argv[5:] if c != "reference"] if sys.argv[5:] else list(CASES)
    if set(chosen) - set(CASES):
        print(f"unknown case(s) {sorted(set(chosen) - set(CASES))}; the cases: {', '.join(CASES)}", file=sys.stderr)
        return 2
    if os.geteuid() != 0:
        return skip("network namespaces and iptables need root (CI runs scripts/test as root)")
    fresh_directory(work)
    env = test_network.dds_environment(config)
    rows, failures = [], []
    reference = None
    for name in chosen:
        began = time.monotonic()
        try:
            row, found = run_case(name, CASES[name], windpitch, work, net_delay, env, reference)
        except (RuntimeError, OSError, ValueError, KeyError, IndexError) as e:
            row, found = None, [f"{name}: {e}"]
        failures += found
        if row:
            rows.append(row)
            if name == "reference":
                reference = row
            print(f"{name:13s} PM max {row['pm_max_percent']:6.3f} % mean {row['pm_mean_percent']:6.3f} %  "
                  f"rotor margin {row['rotor_margin_rad_s']:+.4f} rad/s  late {row['late']:4d} (applied {row['late_applied']:4d})  "
                  f"unanswered {row['unanswered']:4d}  safe mode {row['safe_mode_samples']:4d}  "
                  f"alarms {','.join(a.replace('ALARM_', '').lower() for a in row['alarms_raised']) or '-'}"
                  f"  ({time.monotonic() - began:.0f} s)", flush=True)
    json.dump(rows, open(os.path.join(work, "results.json"), "w"), indent=2)
    return test_network.verdict_after(PREFIX, failures, work)


if __name__ == "__main__":
    sys.exit(main())
