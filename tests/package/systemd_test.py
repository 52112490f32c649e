#!/usr/bin/env python3
"""The systemd units (services/systemd) are sound and their commands run:
`systemd-analyze verify` of an instance of each unit and of the site target
says nothing (it names every unknown key or bad value, and a command that is
not there), with ExecStart pointed at the windpitch under test; and each
unit's command line, as systemd would run it (%i the instance, %% a %, its
*_ARGS empty, in a state directory of its own), starts and ends cleanly
(status 0) when given --duration.

usage: systemd_test.py WINDPITCH WORK_DIR UNITS_DIR
"""

import glob
import os
import re
import shlex
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, os.pardir, "common"))
from script_test import fresh_directory, skip, verdict  # noqa: E402
from test_domains import take_domain, take_port  # noqa: E402

INSTANCE = "test"


def main():
    windpitch, work, units = sys.argv[1:4]
    domain, port = str(take_domain()), str(take_port())
    analyze = shutil.which("systemd-analyze")
    if analyze is None:
        return skip("no systemd-analyze on this machine (Debian's systemd package)")
    fresh_directory(work)
    failures = []
    copied = os.path.join(work, "units")
    os.makedirs(copied)
    templates = sorted(glob.glob(os.path.join(units, "windpitch*@.service")) + glob.glob(os.path.join(units, "*.target")))
    if len(templates) < 6:
        return verdict([f"only {len(templates)} units in {units}"])
    commands = {}
    for path in templates:
        text = open(path).read()
        exec_start = re.search(r"^ExecStart=windpitch (.*)$", text, re.MULTILINE)
        if path.endswith(".service"):
            if exec_start is None:
                failures.append(f"{os.path.basename(path)}: no ExecStart=windpitch ...")
                continue
            commands[os.path.basename(path)] = exec_start.group(1)
        # The binary under test instead of the one systemd finds on its search path.
        open(os.path.join(copied, os.path.basename(path)), "w").write(
            text.replace("ExecStart=windpitch ", f"ExecStart={windpitch} "))
    instances = [os.path.join(copied, os.path.basename(p).replace("@.", f"@{INSTANCE}.")) for p in templates]
    r = subprocess.run([analyze, "verify", *instances], capture_output=True, text=True, timeout=60,
                       env=dict(os.environ, SYSTEMD_LOG_LEVEL="warning"))
    said = [l for l in (r.stdout + r.stderr).splitlines() if l.strip()]
    if r.returncode != 0 or said:
        failures.append(f"systemd-analyze verify (status {r.returncode}):\n  " + "\n  ".join(said))

    for unit, line in sorted(commands.items()):
        words = shlex.split(line.replace("%i", INSTANCE).replace("%%", "%"))
        words = [w for w in words if not w.startswith("$WINDPITCH_")]
        state = os.path.join(work, "state", unit.split("@")[0])
        os.makedirs(state)
        extra = ["--port", port] if unit.startswith("windpitch-console") else []  # not 8080 in a test
        r = subprocess.run([windpitch, *words, *extra, "--duration", "0.5", "--domain", domain], cwd=state,
                           capture_output=True, text=True, timeout=60)
        if r.returncode != 0:
            failures.append(f"{unit}: `windpitch {' '.join(words)}` ended with {r.returncode}: {r.stderr[-500:]}")
    print(f"verified {len(instances)} units; ran {len(commands)} commands")
    return verdict(failures)


if __name__ == "__main__":
    sys.exit(main())
