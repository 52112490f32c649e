#!/usr/bin/env python3
"""The .deb on a fresh Debian 12: `cpack -G DEB` makes windpitch and
windpitch-dev, every file under /usr; tools/fresh-debian-check debootstraps
a minimal bookworm, installs both with apt-get (their dependencies from
Debian's archive: what dpkg-shlibdeps found must be enough), and there, with
no source or build tree, `windpitch --version` prints the version,
`windpitch sim` runs a scenario of the installed config/ and writes its
time series, and `windpitch console` serves its page and script, Debian's
Chart.js (a Depends) and the limits of the installed monitor.yaml, fetched
from this machine (the chroot shares its loopback).

Skipped, with the reason, only where not root (debootstrap and chroot need
root; CI runs scripts/test as root).

usage: deb_test.py WINDPITCH WORK_DIR CPACK BUILD_DIR REPO VERSION
"""

import csv
import glob
import json
import os
import shutil
import subprocess
import sys
import time
import urllib.request

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, os.pardir, "common"))
from script_test import fresh_directory, skip, verdict  # noqa: E402
from test_domains import take_domain, take_port  # noqa: E402

SIM_S = 5
CONSOLE_S = 25


def fetch(url):
    try:
        with urllib.request.urlopen(url, timeout=2) as r:
            return r.status, r.read().decode()
    except OSError:
        return None, ""


def mounted_under(root):
    """The mounts still inside the chroot (never delete through a bind of /dev)."""
    with open("/proc/mounts") as f:
        return [line.split()[1] for line in f if line.split()[1].startswith(os.path.realpath(root))]


def main():
    _, work, cpack, build_dir, repo, version = sys.argv[1:7]
    port, domain = take_port(), take_domain()
    if os.geteuid() != 0:
        return skip("debootstrap and chroot need root (CI runs scripts/test as root)")
    fresh_directory(work)
    packages, root = os.path.join(work, "packages"), os.path.join(work, "root")
    r = subprocess.run([cpack, "-G", "DEB", "-B", packages, "--config", os.path.join(build_dir, "CPackConfig.cmake")],
                       capture_output=True, text=True, cwd=build_dir)
    if r.returncode != 0:
        return verdict([f"cpack -G DEB failed:\n{r.stdout[-2000:]}{r.stderr[-2000:]}"])
    shutil.rmtree(os.path.join(packages, "_CPack_Packages"), ignore_errors=True)
    debs = sorted(os.path.basename(p) for p in glob.glob(os.path.join(packages, "*.deb")))
    failures = []
    if debs != [f"windpitch-dev_{version}_amd64.deb", f"windpitch_{version}_amd64.deb"]:
        failures.append(f"cpack made {debs}")
    for deb in debs:
        listing = subprocess.run(["dpkg-deb", "-c", os.path.join(packages, deb)], capture_output=True, text=True).stdout
        outside = [line.split()[-1] for line in listing.splitlines() if not line.split()[-1].startswith("./usr/")]
        if [p for p in outside if p != "./"]:
            failures.append(f"{deb} has files outside /usr: {outside[:5]}")

    script = (f"windpitch --version > /tmp/version.txt && "
              f"windpitch sim --scenario scenarios/fault_free.yaml --duration {SIM_S} --out /tmp/sim > /tmp/sim.log 2>&1 && "
              f"exec windpitch console --port {port} --domain {domain} --duration {CONSOLE_S}")
    log = open(os.path.join(work, "fresh-debian-check.log"), "w")
    chroot = subprocess.Popen([os.path.join(repo, "tools", "fresh-debian-check"), "--debs", packages, root,
                               "--", "sh", "-c", script], stdout=log, stderr=subprocess.STDOUT)
    served = {}
    deadline = time.monotonic() + 600
    pages = ("/", "/console.js", "/lib/chart.js", "/api/limits")
    while chroot.poll() is None and time.monotonic() < deadline and len(served) < len(pages):
        if os.path.exists(os.path.join(root, "tmp", "sim", "summary.json")):
            for path in pages:
                status, body = fetch(f"http://127.0.0.1:{port}{path}")
                if status == 200:
                    served[path] = body
        time.sleep(0.5)  # poll
    try:
        chroot.wait(timeout=CONSOLE_S + 60)
    except subprocess.TimeoutExpired:
        chroot.kill()
        failures.append("fresh-debian-check did not end")
    log.close()
    tail = open(log.name).read()[-3000:]
    if chroot.returncode != 0:
        failures.append(f"fresh-debian-check: status {chroot.returncode}:\n{tail}")

    shown = open(os.path.join(root, "tmp", "version.txt")).read() if os.path.exists(os.path.join(root, "tmp", "version.txt")) else ""
    if shown != f"windpitch {version}\n":
        failures.append(f"the installed windpitch --version printed {shown!r}")
    series = os.path.join(root, "tmp", "sim", "timeseries.csv")
    if not os.path.exists(series):
        failures.append("the installed windpitch sim wrote no timeseries.csv")
    else:
        with open(series) as f:
            rows = sum(1 for _ in csv.DictReader(f))
        summary = json.load(open(os.path.join(root, "tmp", "sim", "summary.json")))
        if rows != int(SIM_S / 0.01) or "pm_max_percent" not in json.dumps(summary):
            failures.append(f"the installed sim wrote {rows} samples for {SIM_S} s; summary keys {sorted(summary)}")
    if "<html" not in served.get("/", "").lower():
        failures.append("the installed console did not serve its page")
    if "function" not in served.get("/console.js", ""):
        failures.append("the installed console did not serve console.js")
    if "Chart.js v3" not in served.get("/lib/chart.js", ""):
        failures.append("the installed console did not serve Debian's Chart.js (the package's Depends)")
    if '"rotor_speed_limit_rad_s":1.736' not in served.get("/api/limits", ""):
        failures.append(f"the installed console's limits are not the installed monitor.yaml's: {served.get('/api/limits')}")
    if not failures and not mounted_under(root):
        shutil.rmtree(root, ignore_errors=True)  # ~300 MB; kept when something failed
    print(f"packages {debs}; the console served {sorted(served)}")
    return verdict(failures)


if __name__ == "__main__":
    sys.exit(main())
