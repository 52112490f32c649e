#!/usr/bin/env python3
"""`cmake --install` gives a windpitch that works without its source tree, and
a CMake package others build against:

- installed into a prefix and then moved elsewhere (a relocated install), the
  installed `windpitch sim` runs a scenario only the installed config/ has,
  and `windpitch console` serves its page and the installed copy of its
  script (marked after the install, so that a binary reading the source
  tree's copies fails);
- a tiny project of its own (tests/package/consumer) does
  find_package(windpitch) and links windpitch::control, with no DDS vendor
  found in its build, and its one MNACC step equals the installed sim's first
  sample (as tests/law_alone's does).

usage: install_test.py WINDPITCH WORK_DIR CMAKE BUILD_DIR
"""

import json
import os
import shutil
import subprocess
import sys
import time
import urllib.request

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, os.pardir, "common"))
sys.path.insert(0, os.path.join(HERE, os.pardir, "law_alone"))
from script_test import fresh_directory, verdict  # noqa: E402
from test_domains import take_domain, take_port  # noqa: E402
from law_alone_test import first_sample_differs  # noqa: E402

DDS_PACKAGES = ("fastrtps_DIR", "fastcdr_DIR", "CycloneDDS_DIR")


def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, **kw)


MARK = "// the installed copy (install_test.py)"


def console_serves(windpitch, port, work):
    """What the installed console fails to serve: its page and the installed
    copy of its script."""
    env = dict(os.environ)
    env.pop("WINDPITCH_CONSOLE_WEB", None)
    log = open(os.path.join(work, "console.log"), "w")
    console = subprocess.Popen([windpitch, "console", "--port", str(port), "--domain", str(take_domain())],
                               stdout=log, stderr=subprocess.STDOUT, env=env)
    failures = []
    try:
        for path in ("/", "/console.js"):
            body = None
            for _ in range(50):
                try:
                    with urllib.request.urlopen(f"http://127.0.0.1:{port}{path}", timeout=2) as r:
                        body = r.read().decode()
                    break
                except OSError:
                    if console.poll() is not None:
                        break
                    time.sleep(0.2)  # poll
            if body is not None and path == "/console.js" and MARK not in body:
                failures.append("the console serves a console.js that is not the installed one")
            if body is None:
                failures.append(f"the installed console does not serve {path} "
                                f"(see {log.name}: {open(log.name).read()[-500:]})")
    finally:
        console.terminate()
        console.wait(timeout=10)
    return failures


def main():
    _, work, cmake, build_dir = sys.argv[1:5]
    port = take_port()
    fresh_directory(work)
    failures = []
    staged, prefix = os.path.join(work, "staged"), os.path.join(work, "moved", "prefix")
    r = run([cmake, "--install", build_dir, "--prefix", staged])
    if r.returncode != 0:
        return verdict([f"cmake --install failed:\n{r.stdout[-2000:]}{r.stderr[-2000:]}"])
    os.makedirs(os.path.dirname(prefix))
    shutil.move(staged, prefix)
    windpitch = os.path.join(prefix, "bin", "windpitch")
    for expected in ("share/windpitch/config/scenarios/fault_free.yaml", "share/windpitch/console/index.html",
                     "share/windpitch/plot/windpitch_plot.py", "lib/cmake/windpitch/windpitchConfig.cmake",
                     "include/windpitch/control/law_config.hpp", "include/windpitch/version.hpp",
                     "share/doc/windpitch/LICENSE"):
        if not os.path.exists(os.path.join(prefix, expected)):
            failures.append(f"not installed: {expected}")

    with open(os.path.join(prefix, "share/windpitch/console/console.js"), "a") as f:
        f.write("\n" + MARK + "\n")
    failures += console_serves(windpitch, port, work)
    scenarios = os.path.join(prefix, "share/windpitch/config/scenarios")
    shutil.copy(os.path.join(scenarios, "fault_free.yaml"), os.path.join(scenarios, "only_installed.yaml"))
    r = run([windpitch, "sim", "--scenario", "scenarios/only_installed.yaml", "--duration", "1",
             "--out", os.path.join(work, "installed_sim")], cwd=work)
    if r.returncode != 0:
        failures.append(f"the installed sim does not run a scenario of the installed config/ ({r.returncode}): "
                        f"{r.stderr[-1000:]}")

    consumer = os.path.join(work, "consumer")
    r = run([cmake, "-S", os.path.join(HERE, "consumer"), "-B", consumer, f"-DCMAKE_PREFIX_PATH={prefix}"])
    if r.returncode != 0:
        return verdict(failures + [f"find_package(windpitch) fails:\n{r.stdout[-3000:]}{r.stderr[-3000:]}"])
    cache = open(os.path.join(consumer, "CMakeCache.txt")).read()
    for package in DDS_PACKAGES:
        if f"{package}:PATH=/" in cache:
            failures.append(f"find_package(windpitch) looked for a DDS vendor ({package})")
    r = run([cmake, "--build", consumer, "-j2"])
    if r.returncode != 0:
        return verdict(failures + [f"windpitch::control does not link:\n{r.stdout[-3000:]}{r.stderr[-3000:]}"])
    step = run([os.path.join(consumer, "one_mnacc_step")], cwd=work)
    if step.returncode != 0:
        return verdict(failures + [f"the consumer's law step failed ({step.returncode}): {step.stderr}"])
    failures += first_sample_differs(json.loads(step.stdout), windpitch, work)
    return verdict(failures)


if __name__ == "__main__":
    sys.exit(main())
