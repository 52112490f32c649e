#!/usr/bin/env python3
"""Several hosts: plant, controller, monitor and console each in a network
namespace of its own, joined by a bridge in a namespace of its own (veth pairs, the
10.77.0.0/24 network; the machine's own interfaces are not touched). They find
each other across it with the DDS configuration in config/dds/network/, on mixed
vendors, and close the loop in lockstep: the plant runs all its samples, the
monitor judges every one of them, and neither sees the other's process by any
other way than that network; the console, on its host, hears them all.

usage: netns_test.py WINDPITCH WORK_DIR CONFIG_DIR
"""

import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, skip  # noqa: E402
import test_network  # noqa: E402

PREFIX = "wpt"  # every namespace this test makes starts with it
HOSTS = {"plant": ("10.77.0.1", "cyclonedds"), "controller": ("10.77.0.2", "fastdds"),
         "monitor": ("10.77.0.3", "cyclonedds"), "console": ("10.77.0.4", "fastdds")}
CONSOLE_PORT = 18491  # outside the pool: on the loopback of the console's own namespace
SAMPLES = 1500


def main():
    windpitch, work, config = sys.argv[1], sys.argv[2], sys.argv[3]
    if os.geteuid() != 0:
        return skip("network namespaces need root (CI runs scripts/test as root)")
    fresh_directory(work)
    failures = []
    test_network.teardown(PREFIX)
    try:
        try:
            test_network.build(PREFIX, {name: address for name, (address, _) in HOSTS.items()})
        except RuntimeError as e:
            failures.append(f"cannot make the test network: {e}")
            test_network.teardown(PREFIX)
            return finish(failures, work)
        failures += test_network.escapes(PREFIX, HOSTS)
        env = test_network.dds_environment(config)
        args = {
            "monitor": ["monitor", "--lockstep", "--wait-for-state-writers", "1", "--journal", os.path.join(work, "alarms.jsonl"),
                        "--report", os.path.join(work, "report.json")],
            "controller": ["controller", "--law", "mnacc", "--wait-for-state-readers", "1"],
            "console": ["console", "--port", str(CONSOLE_PORT)],
            # Two PlantTruth readers, the monitor and the console: waiting for
            # one, the console's match could start the run before the monitor's.
            "plant": ["plant", "--lockstep", "--wait-for-controller", "30", "--wait-for-truth-readers", "2",
                      "--scenario", "scenarios/single_fault.yaml", "--duration", str(SAMPLES / 100),
                      "--report", os.path.join(work, "plant-report.json")],
        }
        procs = {}
        for name in ("console", "monitor", "controller", "plant"):
            log = open(os.path.join(work, name + ".log"), "w")
            procs[name] = subprocess.Popen(test_network.in_host(PREFIX, name, [windpitch, *args[name], "--dds",
                                                                               HOSTS[name][1], "--domain", "0"]),
                                           stdout=log, stderr=subprocess.STDOUT, env=env)
        try:
            plant_rc = procs["plant"].wait(timeout=90)
        except subprocess.TimeoutExpired:
            plant_rc = None
            failures.append("the plant did not finish within 90 s: the hosts did not find each other")
        if plant_rc not in (None, 0):
            failures.append(f"the plant ended with {plant_rc}")
        # The console, on its own host, has heard every service and the turbine.
        query = ("import json, urllib.request; print(json.dumps(json.load(urllib.request.urlopen("
                 f"'http://127.0.0.1:{CONSOLE_PORT}/api/state', timeout=5))))")
        got = subprocess.run(test_network.in_host(PREFIX, "console", [sys.executable, "-c", query]),
                             capture_output=True, text=True)
        try:
            state = json.loads(got.stdout)
            heard = {x["service_name"] for x in state["services"]}
            if not {"plant", "controller", "monitor", "console"} <= heard:
                failures.append(f"the console heard only {sorted(heard)}")
            if not state["turbines"] or "report" not in state["turbines"][0] or "truth" not in state["turbines"][0]:
                failures.append("the console has no truth or monitor report of the turbine")
        except (ValueError, KeyError) as e:
            failures.append(f"the console's API did not answer in its namespace: {e} {got.stderr[-300:]}")
        for name in ("controller", "monitor", "console"):
            procs[name].terminate()
            try:
                procs[name].wait(timeout=15)
            except subprocess.TimeoutExpired:
                procs[name].kill()
        for p in procs.values():
            if p.poll() is None:
                p.kill()
        try:
            plant_run = json.load(open(os.path.join(work, "plant-report.json")))
            if plant_run["samples"] != SAMPLES or plant_run["turbines"][0]["commands_applied"] == 0:
                failures.append(f"the plant's report does not show the lockstep run: {plant_run}")
        except (OSError, ValueError, KeyError, IndexError) as e:
            failures.append(f"no plant report of the lockstep run: {e}")
        try:
            report = json.load(open(os.path.join(work, "report.json")))
            turbine = report["turbines"][0]
            if turbine["samples"] != SAMPLES:
                failures.append(f"the monitor judged {turbine['samples']} samples, not {SAMPLES}")
            if turbine["constraint_checked_samples"] != SAMPLES:
                failures.append(f"the monitor checked the constraints of {turbine['constraint_checked_samples']} "
                                f"samples, not {SAMPLES}")
        except (OSError, KeyError, IndexError, ValueError) as e:
            failures.append(f"no monitor report with the turbine: {e}")
    finally:
        test_network.teardown(PREFIX)
    return finish(failures, work)


def finish(failures, work):
    return test_network.verdict_after(PREFIX, failures, work)


if __name__ == "__main__":
    sys.exit(main())
