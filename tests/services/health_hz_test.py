#!/usr/bin/env python3
"""windpitch health and windpitch hz against running services: with nothing
on the domain, `health monitor` is status 1 ("not heard"); with a plant in
real time (100 Hz) and a monitor, `hz Measurement` gives the plant's rate
(within 5 % of its 100 Hz, the sample time of the benchmark turbine), and
`health plant` and `health monitor` are 0; a monitor stopped with SIGSTOP
while the plant steps is unhealthy (1); an unknown topic is status 2.

usage: health_hz_test.py WINDPITCH WORK_DIR
"""

import os
import re
import signal
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402
from test_domains import take_domain  # noqa: E402

NOMINAL_HZ = 100.0  # the benchmark's sample time, 0.01 s


def main():
    windpitch, work = sys.argv[1:3]
    domain = str(take_domain())
    fresh_directory(work)
    bus = ["--domain", domain]
    failures = []

    def health(name):
        return subprocess.run([windpitch, "health", name, "--timeout", "4", *bus], capture_output=True, text=True,
                              timeout=30)

    r = health("monitor")
    if r.returncode != 1 or "not heard" not in r.stdout:
        failures.append(f"health of a monitor that is not there: {r.returncode} {r.stdout!r}")

    log = open(os.path.join(work, "services.log"), "w")
    plant = subprocess.Popen([windpitch, "plant", "--duration", "40", *bus], stdout=log, stderr=subprocess.STDOUT)
    monitor = subprocess.Popen([windpitch, "monitor", "--duration", "40", "--journal", os.path.join(work, "alarms.jsonl"),
                                "--report", os.path.join(work, "report.json"), *bus], stdout=log, stderr=subprocess.STDOUT)
    try:
        r = subprocess.run([windpitch, "hz", "Measurement", "--duration", "6", "--window", "300", *bus], capture_output=True, text=True,
                           timeout=30)
        rates = [float(x) for x in re.findall(r"^Measurement turbine 1: average rate ([0-9.]+) Hz", r.stdout, re.MULTILINE)]
        if r.returncode != 0 or not rates or abs(rates[-1] - NOMINAL_HZ) > 0.05 * NOMINAL_HZ:
            failures.append(f"hz Measurement: status {r.returncode}, rates {rates}:\n{r.stdout[-500:]}")
        for name in ("plant", "monitor"):
            r = health(name)
            if r.returncode != 0 or "healthy" not in r.stdout:
                failures.append(f"health {name} while running: {r.returncode} {r.stdout!r}")
        monitor.send_signal(signal.SIGSTOP)
        r = health("monitor")
        monitor.send_signal(signal.SIGCONT)
        if r.returncode != 1:
            failures.append(f"health of a stopped monitor: {r.returncode} {r.stdout!r}")
        print(f"hz: {rates[-1] if rates else None} Hz; stopped monitor: {r.stdout.strip()}")
    finally:
        for p in (plant, monitor):
            p.terminate()
            p.wait(timeout=20)
    r = subprocess.run([windpitch, "hz", "NoSuchTopic", *bus], capture_output=True, text=True, timeout=30)
    if r.returncode != 2:
        failures.append(f"hz of an unknown topic: status {r.returncode}")
    return verdict(failures)


if __name__ == "__main__":
    sys.exit(main())
