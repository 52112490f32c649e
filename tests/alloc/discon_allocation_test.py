#!/usr/bin/env python3
"""No allocation per call after the first in the DISCON library: `windpitch
sim --discon` (our plant as the host) with tests/alloc's counting allocator
preloaded counts what its per-sample loop's thread allocated after the
200th sample, the library's calls included, and which of it the DDS
vendor's library made. Law mode: none at all. Bridge mode (with a
`windpitch controller` of the other vendor): none by windpitch; the
vendor's count is printed.

usage: discon_allocation_test.py WINDPITCH WORK_DIR COUNTER LIBRARY CONFIG_DIR
"""

import os
import re
import signal
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402
from test_domains import take_domain  # noqa: E402

SAID = re.compile(r"windpitch sim: (\d+) allocation\(s\) in the per-sample loop after start-up by windpitch, "
                  r"(\d+) by the DDS vendor in (\d+) samples")


def main():
    windpitch, work, counter, library, config = sys.argv[1:6]
    domain = str(take_domain())
    fresh_directory(work)
    failures = []
    env = dict(os.environ, LD_PRELOAD=counter)

    def counted(name, infile):
        r = subprocess.run([windpitch, "sim", "--duration", "30", "--noise-set", "0", "--discon", library,
                            "--discon-infile", infile, "--out", os.path.join(work, name)],
                           capture_output=True, text=True, env=env, timeout=120)
        said = SAID.search(r.stderr)
        if r.returncode != 0 or not said:
            failures.append(f"{name}: exit {r.returncode}, no count said: {r.stderr[-300:]!r}")
            return None
        ours, vendor, samples = (int(x) for x in said.groups())
        print(f"{name}: {ours} allocation(s) by windpitch, {vendor} by the DDS vendor in {samples} samples")
        if samples < 2500:
            failures.append(f"{name}: counted over {samples} samples only")
        if ours != 0:
            failures.append(f"{name}: windpitch allocated {ours} times in {samples} samples")
        return vendor

    vendor = counted("law", os.path.join(config, "discon", "mnacc.yaml"))
    if vendor not in (None, 0):
        failures.append(f"law mode: {vendor} allocations put down to a DDS vendor, which it does not use")

    log = open(os.path.join(work, "controller.log"), "w")
    controller = subprocess.Popen([windpitch, "controller", "--dds", "cyclonedds", "--domain", domain], stdout=log,
                                  stderr=log)
    # No wait for discovery: the bridge waits for a controller (connect_timeout_s).
    bridge = os.path.join(work, "bridge.yaml")
    with open(bridge, "w") as f:
        f.write(f"turbine: {config}/turbine/benchmark_4p8mw.yaml\n"
                f"bridge: {{dds: fastdds, domain_id: {domain}, timeout_s: 0.5}}\n")
    counted("bridge", bridge)
    controller.send_signal(signal.SIGINT)
    try:
        controller.wait(timeout=15)
    except subprocess.TimeoutExpired:
        controller.kill()
    return verdict(failures, f"logs in {work}")


if __name__ == "__main__":
    sys.exit(main())
