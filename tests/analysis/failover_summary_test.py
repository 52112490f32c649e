#!/usr/bin/env python3
"""tools/analysis/failover_summary.py reads what failover_test.py prints: two
tests, interleaved as ctest -j prints them, one run of them failed; the row
of each counts its own runs only, and takes the worst of each figure.

usage: failover_summary_test.py WINDPITCH WORK_DIR
"""

import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402

TOOL = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, os.pardir, "tools", "analysis",
                    "failover_summary.py")

LOG = """\
7: Test command: /usr/bin/python3 "failover_test.py" "windpitch" "build/tests/failover_stress_stop_a_to_b" "a"
9: Test command: /usr/bin/python3 "failover_test.py" "windpitch" "build/tests/failover_stress_kill_a_to_b" "a"
7: run 1 of 2: fault_free.yaml
7: takeover: primary's last applied command at sample 773, backup's first at 774: 1 control period(s)
9: run 1 of 1: fault_free.yaml
9: takeover: primary's last applied command at sample 700, backup's first at 703: 3 control period(s)
7: the takeover's bump: the backup's command 0.062 deg from the primary's at sample 773 (the noise's median step 0.613 deg)
7: the backup's command against the primary's in the second before the fault (100 samples): at most 0.092 deg (sample 699); x
7: the primary took command back at sample 1200 (4.27 s after the stop)
7: the failback's bump: the primary's command 0.250 deg from the backup's at sample 1199 (the noise's median step 0.6 deg)
7: samples judged from 4.0 s on: 1997, outside their bounds: 0, without the flying controller's state: 0
7: run 1 of 2: ok
9: samples judged from 4.0 s on: 1990, outside their bounds: 4, without the flying controller's state: 0
9: run 1 of 1: FAILED
7: run 2 of 2: failover_bias.yaml
7: takeover: primary's last applied command at sample 991, backup's first at 993: 2 control period(s)
7: the takeover's bump: the backup's command 0.000 deg from the primary's at sample 991 (the noise's median step 0.620 deg)
7: the backup's command against the primary's in the second before the fault (100 samples): at most 0.400 deg (sample 921); x
7: the primary took command back at sample 1400 (5.10 s after the stop)
7: samples judged from 4.0 s on: 1996, outside their bounds: 0, without the flying controller's state: 0
7: run 2 of 2: ok
"""

EXPECTED = {
    "failover_stress_stop_a_to_b": "| failover_stress_stop_a_to_b | 2 of 2 | 1 to 2 | 0.250 deg | 0.400 deg | 3 993, 0 | "
                                   "4.27 s to 5.10 s |",
    "failover_stress_kill_a_to_b": "| failover_stress_kill_a_to_b | 0 of 1 | 3 | 0.000 deg | 0.000 deg | 1 990, 4 | - |",
}


def main():
    work = fresh_directory(sys.argv[2])
    log = os.path.join(work, "ctest.log")
    with open(log, "w") as f:
        f.write(LOG)
    out = subprocess.run([sys.executable, TOOL, log], capture_output=True, text=True, check=True).stdout
    rows = {line.split("|")[1].strip(): line for line in out.splitlines()[2:]}
    failures = []
    for name, expected in EXPECTED.items():
        if rows.get(name) != expected:
            failures.append(f"{name}: {rows.get(name)!r}, not {expected!r}")
    if len(rows) != len(EXPECTED):
        failures.append(f"{len(rows)} rows, not {len(EXPECTED)}: {out}")
    return verdict(failures)


if __name__ == "__main__":
    sys.exit(main())
