#!/usr/bin/env python3
"""The monitor and the console killed mid-run (kill -9, both at once) and
started again: the console lists every alarm it listed before, with the same
id and state, and the alarms go on (one acknowledged before the crash is
still acknowledged; acknowledging another through the restarted console
works). With the monitor gone, an acknowledgement is refused (503, "no
monitor is listening"), not reported sent and lost.

A plant with no controller: it holds, then feathers, so plant_safe_mode and
controller_state_missing stay active for the whole run.

usage: console_restart_test.py WINDPITCH WORK_DIR
"""

import json
import os
import signal
import subprocess
import sys
import time
import urllib.error
import urllib.request

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402
from test_domains import take_domain, take_port  # noqa: E402


def get(port, path):
    with urllib.request.urlopen(f"http://127.0.0.1:{port}{path}", timeout=1) as r:
        return json.loads(r.read())


def post(port, path, body, retry_s=10):
    """As the console's page does: with the run's token from /api/session;
    again, as an operator would, while the console answers 503 (a restarted
    console whose acknowledgements no monitor reads yet)."""
    token = get(port, "/api/session")["token"]
    request = urllib.request.Request(f"http://127.0.0.1:{port}{path}", data=json.dumps(body).encode(),
                                     headers={"Content-Type": "application/json", "X-Windpitch-Token": token},
                                     method="POST")
    until = time.monotonic() + retry_s
    while True:
        try:
            with urllib.request.urlopen(request, timeout=2) as r:
                return r.status
        except urllib.error.HTTPError as e:
            if e.code != 503 or time.monotonic() > until:
                raise
            time.sleep(0.2)  # poll


def alarms(port):
    """{kind: (alarm_id, state)} of turbine 1, as the console lists them; {} while it is not up."""
    try:
        return {a["kind"]: (a["alarm_id"], a["state"]) for a in get(port, "/api/alarms") if a["turbine_id"] == 1}
    except OSError:
        return {}


def listed_once(port, ready, timeout_s=15):
    """The console's alarms (as alarms()) once ready(them) holds; None if not within timeout_s."""
    until = time.monotonic() + timeout_s
    while time.monotonic() < until:
        listed = alarms(port)
        if ready(listed):
            return listed
        time.sleep(0.2)  # poll
    return None


def state_of(listed, kind):
    return listed.get(kind, (0, ""))[1]


def main():
    windpitch, work = sys.argv[1:3]
    domain, port = str(take_domain()), str(take_port())
    fresh_directory(work)
    log = open(os.path.join(work, "services.log"), "w")
    dds = ["--domain", domain]
    journal = os.path.join(work, "alarms.jsonl")

    def monitor():
        return subprocess.Popen([windpitch, "monitor", "--dds", "cyclonedds", "--journal", journal, "--report",
                                 os.path.join(work, "report.json")] + dds, stdout=log, stderr=log)

    def console():
        return subprocess.Popen([windpitch, "console", "--dds", "fastdds", "--port", port] + dds,
                                stdout=log, stderr=log)

    plant = subprocess.Popen([windpitch, "plant", "--duration", "40"] + dds, stdout=log, stderr=log)
    services = [monitor(), console()]
    failures = []
    try:
        safe, missing = "ALARM_PLANT_SAFE_MODE", "ALARM_CONTROLLER_STATE_MISSING"
        before = listed_once(port, lambda a: safe in a and missing in a)
        if before is None:
            return verdict(["the console never listed plant_safe_mode and controller_state_missing"], work)
        post(port, "/api/ack", {"turbine_id": 1, "kind": safe, "alarm_id": before[safe][0]})
        before = listed_once(port, lambda a: state_of(a, safe) == "ALARM_ACTIVE_ACKED")
        if before is None:
            return verdict(["acknowledging plant_safe_mode through the console did not take"], work)
        time.sleep(0.5)  # timed: the acknowledged state a moment in the journal
        before = alarms(port)
        print("before the crash:", before)

        for p in services:
            p.send_signal(signal.SIGKILL)
            p.wait(timeout=5)
        time.sleep(1.0)  # timed: down a second
        services = [monitor(), console()]
        after = listed_once(port, lambda a: all(k in a for k in before), 20)
        print("after the restart:", after)
        if after is None:
            return verdict([f"the restarted console did not list every alarm it listed before: {alarms(port)}"], work)
        for kind, (alarm_id, state) in before.items():
            if state == "ALARM_CLEARED":
                continue
            if after[kind][0] != alarm_id:
                failures.append(f"{kind}: id {after[kind][0]} after the restart, {alarm_id} before")
            if after[kind][1] != state and not (state == "ALARM_ACTIVE_UNACKED" and
                                                after[kind][1] == "ALARM_RETURNED_UNACKED"):
                failures.append(f"{kind}: {after[kind][1]} after the restart, {state} before")

        post(port, "/api/ack", {"turbine_id": 1, "kind": missing, "alarm_id": before[missing][0]})
        if listed_once(port, lambda a: state_of(a, missing) == "ALARM_ACTIVE_ACKED", 10) is None:
            failures.append(f"acknowledging {missing} (id {before[missing][0]}) after the restart did not take")

        services[0].send_signal(signal.SIGTERM)  # the monitor goes; the console stays
        services[0].wait(timeout=10)
        refused = None
        until = time.monotonic() + 25  # Fast DDS takes the monitor's reader away at its lease (Cyclone's: 10 s)
        while time.monotonic() < until and refused is None:
            try:
                post(port, "/api/ack", {"turbine_id": 1, "kind": safe, "alarm_id": before[safe][0]}, retry_s=0)
                time.sleep(0.2)  # poll: still matched: the monitor's going not yet seen
            except urllib.error.HTTPError as e:
                refused = (e.code, json.loads(e.read()).get("error", ""))
        if refused != (503, "no monitor is listening"):
            failures.append(f"an acknowledgement with no monitor on the bus: {refused}, not 503 no monitor is listening")
    finally:
        for p in services + [plant]:
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
                p.wait(timeout=10)
    return verdict(failures, work)


if __name__ == "__main__":
    sys.exit(main())
