#!/usr/bin/env python3
"""windpitch up with mixed vendors, two turbines and --standby: the console's
JSON API reports live data from every service (the standby controller on
the other vendor) and turbine, the primary in command; every child's lines carry
its name; SIGTERM stops every child cleanly, each reported, and nothing is
left running. A bad --dds is refused before anything starts.

usage: up_test.py WINDPITCH WORK_DIR
"""

import json
import os
import re
import signal
import subprocess
import sys
import time
import urllib.request

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402
from test_domains import take_domain, take_port  # noqa: E402


def state(port):
    with urllib.request.urlopen(f"http://127.0.0.1:{port}/api/state", timeout=1) as r:
        return json.load(r)


def main():
    windpitch, work = sys.argv[1:3]
    domain, port = str(take_domain()), str(take_port())
    fresh_directory(work)
    failures = []

    bad = subprocess.run([windpitch, "up", "--dds", "plant=opendds", "--domain", domain], capture_output=True,
                         text=True, timeout=20)
    if bad.returncode == 0 or "opendds" not in bad.stderr:
        failures.append(f"an unknown vendor was not refused: {bad.returncode} {bad.stderr!r}")

    vendors = {"plant": "cyclonedds", "controller": "fastdds", "monitor": "cyclonedds", "console": "fastdds"}
    expected = dict(vendors, standby="cyclonedds")  # --standby: a second controller on the other vendor
    up = subprocess.Popen([windpitch, "up", "--dds", ",".join(f"{k}={v}" for k, v in vendors.items()),
                           "--turbines", "2", "--standby", "--domain", domain, "--port", port, "--run-dir", work],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    live, pids = False, []
    deadline = time.time() + 30
    while time.time() < deadline and not live:
        time.sleep(0.5)  # poll
        try:
            s = state(port)
        except OSError:
            continue
        services = {x["service_name"]: x for x in s["services"] if x["alive"]}
        turbines = [t for t in s["turbines"] if {"truth", "controller", "report"} <= t.keys()]
        live = set(expected) <= services.keys() and len(turbines) == 2 and all(
            services[n]["vendor"] == "VENDOR_" + v.upper() for n, v in expected.items())
        pids = [x["process_id"] for x in services.values()]
    if not live:
        failures.append("the console never reported every service alive on its vendor with both turbines")
    else:
        t1 = state(port)["turbines"][0]["truth"]["sim_time_s"]
        time.sleep(1)  # timed: one second later, the data has moved on
        truth = state(port)["turbines"][0]["truth"]
        if truth["sim_time_s"] <= t1:
            failures.append("the turbines' data is not live")
        # The primary is in command; on a loaded machine it may miss a
        # deadline and hand over to the standby, and take command back after
        # the plant's --failback-after (1 s) of answers: give it 10 s.
        in_command, until = truth.get("controller_in_command"), time.time() + 10
        while in_command != "controller" and time.time() < until:
            time.sleep(0.2)  # poll
            in_command = state(port)["turbines"][0]["truth"].get("controller_in_command")
        if in_command != "controller":
            failures.append(f"the primary is not in command: {in_command!r}")

    up.send_signal(signal.SIGTERM)
    try:
        out, _ = up.communicate(timeout=20)
    except subprocess.TimeoutExpired:
        up.kill()
        out, _ = up.communicate()
        failures.append("windpitch up did not stop within 20 s")
    if up.returncode != 0:
        failures.append(f"windpitch up ended with {up.returncode}")
    for name in expected:
        service = 'controller' if name == 'standby' else name
        # "[plant] 2026-12-18T15:30:00.123+00:00 info windpitch plant: ...": its log line, time and level
        if not re.search(rf"^\[{name}\] \S+T\S+ (info|warning|error) windpitch {service}: ", out, re.MULTILINE):
            failures.append(f"no log line of {name} (time, level, service) prefixed with its name")
        if not any(l.startswith(f"[up] {name} ") and ("status 0" in l or "as asked" in l) for l in out.splitlines()):
            failures.append(f"how {name} ended is not reported as clean")
    if "console: http://127.0.0.1:" + port not in out:
        failures.append("the console's address is not printed")
    time.sleep(0.5)  # timed: the children are reaped
    for pid in pids:
        try:
            os.kill(pid, 0)
            failures.append(f"process {pid} is still running")
        except ProcessLookupError:
            pass
    if not os.path.exists(os.path.join(work, "monitor-report.json")):
        failures.append("the monitor's run report was not written")

    if failures:
        print(out)
    return verdict(failures)


if __name__ == "__main__":
    sys.exit(main())
