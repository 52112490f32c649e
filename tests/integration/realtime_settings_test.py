#!/usr/bin/env python3
"""--realtime-priority, --lock-memory and --cpu, on each vendor, read back
from the kernel while the services run:

- permitted (root): every thread of the plant and of the controller, the DDS
  vendor's own threads included, is on SCHED_FIFO at the priority asked and
  on the CPU asked, and the process's memory is locked (VmLck);
- not permitted (CAP_SYS_NICE and CAP_IPC_LOCK dropped, RLIMIT_RTPRIO 0, a
  CPU that does not exist): one warning for each setting, every thread on
  the default scheduler, and the plant still runs every sample and exits 0.

usage: realtime_settings_test.py WINDPITCH WORK_DIR
"""

import os
import re
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, skip, verdict  # noqa: E402
from test_domains import take_domain  # noqa: E402

RUN_S = 3  # each plant's real-time run; 300 samples at 100 Hz


def threads(pid):
    """(tid, name, policy, priority, cpus) of each thread of `pid`."""
    out = []
    for tid in sorted(int(t) for t in os.listdir(f"/proc/{pid}/task")):
        try:
            with open(f"/proc/{pid}/task/{tid}/comm") as f:
                name = f.read().strip()
            out.append((tid, name, os.sched_getscheduler(tid), os.sched_getparam(tid).sched_priority,
                        os.sched_getaffinity(tid)))
        except (ProcessLookupError, FileNotFoundError):
            pass  # a thread that ended meanwhile
    return out


def locked_kib(pid):
    with open(f"/proc/{pid}/status") as f:
        return int(re.search(r"VmLck:\s+(\d+)", f.read()).group(1))


def service(windpitch, role, vendor, domain, options, work, prefix=()):
    argv = list(prefix) + [windpitch, role, "--dds", vendor, "--domain", str(domain), "--name", f"rt-{role}"]
    argv += ["--duration", str(RUN_S)] + options
    log = open(os.path.join(work, f"{role}_{vendor}_{domain}.log"), "w+")
    return subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT, text=True), log


def ended(p, log, what, failures):
    try:
        p.wait(timeout=30)
    except subprocess.TimeoutExpired:
        p.kill()
        failures.append(f"{what}: still running after 30 s")
    log.seek(0)
    text = log.read()
    if p.returncode != 0:
        failures.append(f"{what}: status {p.returncode}: {text[-400:]}")
    return text


def check_threads(pid, what, policy, priority, cpus, failures):
    seen = threads(pid)
    if len(seen) < 3:
        failures.append(f"{what}: {len(seen)} threads; a DDS participant has its own, so the check could not fail")
    for tid, name, pol, prio, aff in seen:
        if pol != policy or prio != priority or aff != cpus:
            failures.append(f"{what}: thread {tid} ({name}) is on policy {pol} priority {prio} CPUs {sorted(aff)}, "
                            f"not policy {policy} priority {priority} CPUs {sorted(cpus)}")
    print(f"{what}: {len(seen)} threads checked")


def permitted(windpitch, vendor, domain, work, failures):
    cpus = sorted(os.sched_getaffinity(0))
    plant_cpu, controller_cpu = cpus[-1], cpus[0]
    plant, plant_log = service(windpitch, "plant", vendor, domain,
                               ["--realtime-priority", "20", "--lock-memory", "--cpu", str(plant_cpu)], work)
    controller, controller_log = service(windpitch, "controller", vendor, domain,
                                         ["--realtime-priority", "21", "--lock-memory", "--cpu", str(controller_cpu)],
                                         work)
    time.sleep(RUN_S / 2)  # timed: mid-run
    for p, what, prio, cpu in ((plant, "plant", 20, plant_cpu), (controller, "controller", 21, controller_cpu)):
        what = f"{vendor} {what}, permitted"
        if p.poll() is not None:
            failures.append(f"{what}: ended before its threads were read")
            continue
        check_threads(p.pid, what, os.SCHED_FIFO, prio, {cpu}, failures)
        if locked_kib(p.pid) == 0:
            failures.append(f"{what}: no memory locked (VmLck 0)")
    text = ended(plant, plant_log, f"{vendor} plant, permitted", failures)
    ended(controller, controller_log, f"{vendor} controller, permitted", failures)
    said = f"real time: SCHED_FIFO 20, memory locked, CPU {plant_cpu}"
    if said not in text:
        failures.append(f"{vendor} plant, permitted: does not say '{said}': {text[-400:]}")


def refused(windpitch, vendor, domain, work, failures):
    what = f"{vendor} plant, not permitted"
    drop = "-sys_nice,-ipc_lock"
    prefix = ["setpriv", f"--bounding-set={drop}", f"--inh-caps={drop}", "prlimit", "--rtprio=0", "--memlock=65536"]
    missing_cpu = max(os.sched_getaffinity(0)) + 64
    plant, log = service(windpitch, "plant", vendor, domain,
                         ["--realtime-priority", "20", "--lock-memory", "--cpu", str(missing_cpu)], work, prefix)
    time.sleep(RUN_S / 2)  # timed: mid-run
    if plant.poll() is None:
        check_threads(plant.pid, what, os.SCHED_OTHER, 0, os.sched_getaffinity(0), failures)
    else:
        failures.append(f"{what}: ended before its threads were read")
    text = ended(plant, log, what, failures)
    for option in ("--realtime-priority 20", "--lock-memory", f"--cpu {missing_cpu}"):
        if not re.search(rf"warning: {option} not made \(.+\); going on without it", text):
            failures.append(f"{what}: no warning for {option}: {text[-600:]}")
    if not re.search(rf"{RUN_S * 100} samples in [\d.]+ s of loop", text):
        failures.append(f"{what}: did not run its {RUN_S * 100} samples: {text[-400:]}")


def main():
    windpitch, work = sys.argv[1], fresh_directory(sys.argv[2])
    if os.geteuid() != 0:
        return skip("SCHED_FIFO and mlockall are permitted to root here, and the test runs as another user")
    if shutil.which("setpriv") is None or shutil.which("prlimit") is None:
        return skip("setpriv and prlimit (util-linux) are not installed")
    failures = []
    for vendor in ("fastdds", "cyclonedds"):
        permitted(windpitch, vendor, take_domain(), work, failures)
        refused(windpitch, vendor, take_domain(), work, failures)
    return verdict(failures)


if __name__ == "__main__":
    sys.exit(main())
