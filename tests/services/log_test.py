#!/usr/bin/env python3
"""The services' log lines: with time, level and service, filtered by
--log-level, as text or as JSON lines (--log-format json, or
WINDPITCH_LOG_FORMAT), the message of each line as it was before; a
domain whose ports are ephemeral warned of. The
monitor is the service (it starts and stops alone): its journal path holds a
double quote and a backslash, which a JSON line must escape.

usage: log_test.py WINDPITCH WORK_DIR
"""

import json
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402
from test_domains import take_domain  # noqa: E402

TEXT = re.compile(r"^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}\+00:00 (trace|debug|info|warning|error) windpitch monitor: ")


def monitor(windpitch, work, domain, *extra, before=(), env=None):
    journal = os.path.join(work, 'alarms "quoted" \\ back.jsonl')
    args = [windpitch, *before, "monitor", "--domain", domain, "--duration", "0.5", "--journal", journal,
            "--report", os.path.join(work, "report.json"), *extra]
    r = subprocess.run(args, capture_output=True, text=True, timeout=60, env={**os.environ, **(env or {})})
    return r, journal


def main():
    windpitch, work = sys.argv[1:3]
    domain = str(take_domain())
    fresh_directory(work)
    failures = []

    r, journal = monitor(windpitch, work, domain)
    lines_of_pool_domain = r.stderr
    lines = r.stderr.splitlines()
    if r.returncode != 0 or not lines:
        return verdict([f"the monitor failed ({r.returncode}): {r.stderr}"])
    for line in lines:
        if not TEXT.match(line):
            failures.append(f"a text line without time, level and service: {line!r}")
    if not any(line.endswith(f"info windpitch monitor: checked 0 samples of 0 turbine(s); report "
                              f"{os.path.join(work, 'report.json')}") for line in lines):
        failures.append(f"the monitor's last line lost its content: {lines[-1]!r}")

    for how, kwargs in (("--log-format json", {"extra": ("--log-format", "json")}),
                        ("WINDPITCH_LOG_FORMAT=json", {"env": {"WINDPITCH_LOG_FORMAT": "json"}})):
        r, _ = monitor(windpitch, work, domain, *kwargs.get("extra", ()), env=kwargs.get("env"))
        records = []
        for line in r.stderr.splitlines():
            try:
                records.append(json.loads(line))
            except ValueError:
                failures.append(f"{how}: not a JSON line: {line!r}")
        for rec in records:
            if sorted(rec) != ["level", "message", "service", "time"] or rec["service"] != "monitor" or \
                    not re.match(r"^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{6}Z$", rec["time"]):
                failures.append(f"{how}: a record without its time, level and service: {rec}")
        if not any(rec.get("message") == f"fastdds domain {domain}, journal {journal}" for rec in records):
            failures.append(f"{how}: the first line's message (the journal's path, quoted) is not kept: {records[:1]}")

    # warn: the wait for a controller that never comes is a warning, the start and the end are not.
    for before, extra in (((), ("--log-level", "warn")), (("--log-level", "warn"), ())):
        r, _ = monitor(windpitch, work, domain, "--wait-for-state-writers", "1", "--wait-for-peers", "0.2", *extra,
                       before=before)
        lines = r.stderr.splitlines()
        shown = " ".join(["windpitch", *before, "monitor", *extra])
        if not any(" warning windpitch monitor: fewer than 1 ControllerState writer(s)" in l for l in lines):
            failures.append(f"{shown}: the warning is not logged: {lines}")
        if any(" info " in l for l in lines):
            failures.append(f"{shown}: info lines are logged: {lines}")

    # A domain whose ports lie in the kernel's ephemeral range is warned of, once; no participant is made on it
    # (its Cyclone configuration does not exist), and the pool's domain of the runs above had no such warning.
    first, last = (int(n) for n in open("/proc/sys/net/ipv4/ip_local_port_range").read().split())
    ephemeral = next(d for d in range(1, 233) if first <= 7400 + 250 * d <= last)  # outside the pool: none is made
    r, _ = monitor(windpitch, work, str(ephemeral), "--dds", "cyclonedds",
                   env={"CYCLONEDDS_URI": "file:///nonexistent/cyclonedds.xml"})
    warned = [l for l in r.stderr.splitlines() if f"warning windpitch monitor: DDS domain {ephemeral} uses UDP ports" in l]
    if len(warned) != 1 or f"ephemeral port range {first}-{last}" not in warned[0] or r.returncode == 0:
        failures.append(f"domain {ephemeral}: not warned once of its ephemeral ports: status {r.returncode}, {r.stderr!r}")
    if "ephemeral" in lines_of_pool_domain:
        failures.append(f"domain {domain} of the pool: warned of ephemeral ports: {lines_of_pool_domain}")

    r, _ = monitor(windpitch, work, domain, "--log-level", "loud")
    if r.returncode != 2 or "--log-level" not in r.stderr:
        failures.append(f"--log-level loud: status {r.returncode}, {r.stderr!r}")
    return verdict(failures)


if __name__ == "__main__":
    sys.exit(main())
