#!/usr/bin/env python3
"""No allocation on the per-sample path: plant, controller and monitor, each
in its own process, run by `windpitch up` for DURATION_S on one vendor with
tests/alloc's counting allocator preloaded (LD_PRELOAD). Each service counts
what its per-sample loop's thread allocated after start-up and which of it
the DDS vendor's library allocated inside write and take, and says so at
exit: the test asserts that each said it, and that windpitch's own code
allocated nothing. The vendor's count is printed (docs/benchmarks.md).

usage: allocation_test.py WINDPITCH WORK_DIR COUNTER_LIBRARY VENDOR
"""

import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402
from test_domains import take_domain, take_port  # noqa: E402

DURATION_S = 12
SERVICES = ("plant", "controller", "monitor")


def main():
    windpitch, work, counter, vendor = sys.argv[1:5]
    domain, port = str(take_domain()), str(take_port())
    fresh_directory(work)
    env = dict(os.environ, LD_PRELOAD=counter)
    up = subprocess.run([windpitch, "up", "--dds", vendor, "--duration", str(DURATION_S), "--domain", domain,
                         "--port", port, "--run-dir", work], capture_output=True, text=True,
                        timeout=DURATION_S + 60, env=env)
    out = up.stdout + up.stderr
    with open(os.path.join(work, "up.log"), "w") as f:
        f.write(out)
    failures = []
    if up.returncode != 0:
        failures.append(f"windpitch up ended with {up.returncode}")
    for service in SERVICES:
        said = re.search(rf"windpitch {service}: (\d+) allocation\(s\) in the per-sample loop after start-up "
                         rf"by windpitch, (\d+) by the DDS vendor in (\d+) samples", out)
        if not said:
            failures.append(f"the {service} did not count its allocations (is the counter preloaded?)")
            continue
        ours, vendors, samples = (int(said.group(i)) for i in (1, 2, 3))
        if ours != 0:
            failures.append(f"the {service}'s per-sample loop allocated {ours} time(s) after start-up "
                            "(WINDPITCH_ALLOCATION_BACKTRACES=N shows where)")
        else:
            print(f"{service} on {vendor}: no allocation by windpitch in the per-sample loop after start-up; "
                  f"{vendors} by the vendor in {samples} samples ({vendors / max(samples, 1):.2f} a sample)")
    answered = re.search(r"windpitch controller: answered (\d+) measurements", out)
    if not answered or int(answered.group(1)) < 100 * (DURATION_S - 4):
        failures.append("the controller answered too few measurements for the count to mean anything")
    return verdict(failures, f"logs in {work}")


if __name__ == "__main__":
    sys.exit(main())
