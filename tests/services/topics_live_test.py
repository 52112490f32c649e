#!/usr/bin/env python3
"""windpitch topics --live against running services, seen from each vendor:
with nothing on the domain it finds nobody (status 4); with a plant and a
monitor on Cyclone DDS, a controller on Fast DDS and a stranger (a
participant of another program, named with a terminal escape sequence), it
lists each participant with its vendor, and each topic with its type, its
writers and its readers, as the services are wired (docs/topics.md); the
stranger's name is shown escaped, never as terminal control; a controller
that stops while a listing watches is gone from it, with its endpoints.

usage: topics_live_test.py WINDPITCH JSON_PUBLISHER WORK_DIR
"""

import json
import os
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402
from test_domains import take_domain  # noqa: E402

FASTDDS, CYCLONE = "eProsima Fast DDS", "Eclipse Cyclone DDS"
STRANGER = "evil\x1b[31mred"


def main():
    windpitch, publisher, work = sys.argv[1:4]
    domain = str(take_domain())
    fresh_directory(work)
    bus = ["--domain", domain]
    failures = []

    def live(vendor, *extra, wait="3"):
        r = subprocess.run([windpitch, "topics", "--live", "--wait", wait, "--dds", vendor, *extra, *bus],
                           capture_output=True, timeout=60)
        return r.returncode, r.stdout

    def graph(vendor, wait="3"):
        status, out = live(vendor, "--json", wait=wait)
        return status, json.loads(out)

    status, empty = graph("fastdds", wait="1")
    if status != 4 or empty["participants"] or empty["topics"]:
        failures.append(f"an empty domain: status {status}, {empty}")

    log = open(os.path.join(work, "services.log"), "w")
    start = lambda *args: subprocess.Popen(list(args) + bus, stdout=log, stderr=subprocess.STDOUT)  # noqa: E731
    children = {
        "plant": start(windpitch, "plant", "--dds", "cyclonedds", "--duration", "60"),
        "controller": start(windpitch, "controller", "--dds", "fastdds", "--duration", "60"),
        "monitor": start(windpitch, "monitor", "--dds", "cyclonedds", "--duration", "60",
                         "--journal", os.path.join(work, "alarms.jsonl"), "--report", os.path.join(work, "report.json")),
        "stranger": start(publisher, "MonitorReport", '{"turbine_id": 99}', "--dds", "fastdds", "--for-s", "60",
                          "--name", STRANGER),
    }
    try:
        everyone = {"plant", "controller", "monitor", STRANGER}
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:
            _, g = graph("cyclonedds", wait="1")
            if everyone <= {p["name"] for p in g["participants"]}:
                break

        for vendor in ("fastdds", "cyclonedds"):
            status, g = graph(vendor)
            seen = f"seen from {vendor}"
            people = {p["name"]: p for p in g["participants"]}
            for name, expected in (("plant", CYCLONE), ("controller", FASTDDS), ("monitor", CYCLONE),
                                   (STRANGER, FASTDDS)):
                if people.get(name, {}).get("vendor") != expected:
                    failures.append(f"{seen}: participant {name!r} {people.get(name)}, expected on {expected}")
            if status != 0 or g["seen_by"] != vendor:
                failures.append(f"{seen}: status {status}, seen_by {g['seen_by']}")
            topics = {t["name"]: t for t in g["topics"]}
            for topic, writers, readers in (("Measurement", {"plant"}, {"controller", "monitor"}),
                                            ("PitchCommand", {"controller"}, {"plant", "monitor"}),
                                            ("PlantTruth", {"plant"}, {"monitor"}),
                                            ("FaultCommand", set(), {"plant"}),
                                            ("MonitorReport", {"monitor", STRANGER}, set()),
                                            ("ServiceStatus", {"plant", "controller", "monitor"}, set())):
                t = topics.get("windpitch/" + topic)
                if t is None or t["type"] != "windpitch::" + topic or set(t["writers"]) != writers or \
                        not readers <= set(t["readers"]):
                    failures.append(f"{seen}: topic {topic} {t}, expected writers {writers}, readers at least {readers}")
            controller = people.get("controller", {})
            if "windpitch/PitchCommand" not in controller.get("writes", []) or \
                    "windpitch/Measurement" not in controller.get("reads", []):
                failures.append(f"{seen}: what the controller writes and reads: {controller}")

            status, text = live(vendor)
            lines = text.decode("ascii", "replace").splitlines()
            measurement = next((l for l in lines if l.startswith("windpitch/Measurement ")), "")
            if status != 0 or "windpitch::Measurement" not in measurement or "plant" not in measurement or \
                    "controller, monitor" not in measurement:
                failures.append(f"{seen}, as text: the Measurement row {measurement!r}")
            if b"\x1b" in text or b"evil\\x1b[31mred" not in text:
                failures.append(f"{seen}, as text: the stranger's name not escaped:\n{text[-600:]!r}")
            print(f"{seen}: {len(g['participants'])} participants, {len(g['topics'])} topics; {measurement}")

        # Observers that were there when the controller stopped: each
        # vendor's discovery must take it, and its endpoints, away.
        observers = {v: subprocess.Popen([windpitch, "topics", "--live", "--json", "--wait", "8", "--dds", v, *bus],
                                         stdout=subprocess.PIPE) for v in ("fastdds", "cyclonedds")}
        time.sleep(3)  # timed: the controller stops in the middle of the observers' 8 s
        children["controller"].send_signal(signal.SIGTERM)
        children["controller"].wait(timeout=20)
        for vendor, observer in observers.items():
            g = json.loads(observer.communicate(timeout=30)[0])
            names = {p["name"] for p in g["participants"]}
            pitch = {t["name"]: t for t in g["topics"]}.get("windpitch/PitchCommand", {"writers": []})
            if "controller" in names or pitch["writers"] or "plant" not in names:
                failures.append(f"seen from {vendor}, a controller stopped while it watched: {sorted(names)}, "
                                f"PitchCommand {pitch}")
    finally:
        for p in children.values():
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
        for p in children.values():
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
        log.close()
    return verdict(failures)


if __name__ == "__main__":
    sys.exit(main())
