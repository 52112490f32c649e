#!/usr/bin/env python3
"""DDS Security on one vendor, end to end. scripts/make-security makes a CA
and the identities; then two runs of `windpitch up` (plant, controller,
monitor, console, all on VENDOR, real time), each with the loopback traffic
of its domain captured (tcpdump) and, from 3 s on, three strangers
(tests/security/stranger: copies the owner's PitchCommands at strength 1000
until the plant hands it command, then answers every Measurement with 0 deg;
orders a pitch bias, fakes a turbine 7): one without
credentials, one with valid credentials but no grant for those topics (the
guest), one whose permissions grant it everything but are signed by a CA of
its own (forged).

  open    without --secure: the strangers' commands are applied (the
          controller in command becomes "stranger"), their fault is
          injected and turbine 7 is served, and the capture holds a known
          plaintext (an alarm's message). The checks below can fail. At
          half speed (20 ms a sample): a stranger's copy of the owner's
          answer leaves a hop after the owner's, and the plant hands command
          to a stronger controller only after 100 timely answers in a row;
          at full speed, in one CI run (703ebe0, beside the benchmarks'
          smoke run), no stranger made such a run in 8 s. What security
          refuses does not depend on the speed.
  secure  with --secure: the loop closes (every service alive, the rotor
          regulated, commands applied), the monitor reports and alarms and
          the console shows it; through the strangers' whole time the
          controller in command is always the controller, no fault is
          active and no turbine but 1 exists, asserted on PlantTruth and
          ControllerState as the console hears them; no stranger heard a
          Measurement; the capture (what is sent to the domain's ports)
          holds no plaintext of any sample, and not the stray plaintext
          the test sends from a port of the range to one outside it, as
          another process's traffic can go.

Also: `windpitch up --secure` with mixed vendors is refused (status 2) with
its reason. Skipped (77) without root (tcpdump needs it; CI runs as root).

usage: secure_stack_test.py WINDPITCH WORK_DIR REPO STRANGER VENDOR
"""

import json
import os
import signal
import socket
import subprocess
import sys
import time
import urllib.request

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, skip, verdict  # noqa: E402
from test_domains import domain_ports, take_domain, take_port  # noqa: E402

RUN_S = 14            # wall seconds of each `up`
STRANGERS_AT_S = 3.0  # after discovery and the start-up transient
STRANGERS_FOR_S = 8.0
OPEN_SPEED = 0.5      # of the run without security (the module's docstring says why)
NOMINAL = 162.0 / 95.0
KNOWN_PLAINTEXT = b"above its limit"  # in the monitor's rotor-speed alarm at the start (Alarm.message)


def api(port):
    with urllib.request.urlopen(f"http://127.0.0.1:{port}/api/state", timeout=1) as r:
        return json.load(r)


def send_stray_plaintext(ports):
    """The known plaintext sent as another process's traffic shows: from an
    (ephemeral) port inside the domain's range to one outside it. Not the
    domain's traffic: the secure run's capture must not hold it."""
    # The top of the range: participants take its first ports (ids 0 to ~10).
    for source in reversed(ports[-100:]):
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
            try:
                s.bind(("127.0.0.1", source))
            except OSError:
                continue  # some process's port: the next
            s.sendto(b"stray: " + KNOWN_PLAINTEXT, ("127.0.0.1", ports[0] - 1))
            return
    raise RuntimeError(f"no free port in {ports[-100]}-{ports[-1]} to send the stray plaintext from")


def run(windpitch, stranger, work, name, vendor, domain, port, secure_dir, speed):
    """One `up` at `speed` with strangers and a capture; returns what was seen."""
    here = os.path.join(work, name)
    os.makedirs(here)
    ports = domain_ports(domain)
    capture_file = os.path.join(here, "loopback.pcap")
    # What the domain's participants receive: every RTPS locator of the
    # domain is a port of its range. Not what is sent from one: a source port
    # may be any process's ephemeral port, and Linux's (32768-60999) lie in
    # the ranges of domains 102 and up (a Fast DDS monitor of another test,
    # domain 86, sent its alarm from port 33772, in domain 105's range).
    capture = subprocess.Popen(["tcpdump", "-i", "lo", "-U", "-s", "0", "-w", capture_file, "udp", "and", "dst",
                                "portrange", f"{ports[0]}-{ports[-1]}"], stdout=subprocess.DEVNULL,
                               stderr=open(os.path.join(here, "tcpdump.log"), "w"))
    # Readiness: tcpdump says when it listens.
    tcpdump_log, until = os.path.join(here, "tcpdump.log"), time.monotonic() + 10
    while "listening on" not in open(tcpdump_log).read() and time.monotonic() < until:
        time.sleep(0.05)  # poll
    if secure_dir:
        send_stray_plaintext(ports)
    secure = ["--secure", secure_dir] if secure_dir else []
    up = subprocess.Popen([windpitch, "up", "--dds", vendor, "--domain", str(domain), "--port", str(port),
                           "--duration", str(RUN_S), "--speed", str(speed), "--run-dir", os.path.join(here, "run"),
                           *secure],
                          stdout=open(os.path.join(here, "up.log"), "w"), stderr=subprocess.STDOUT)
    started = time.monotonic()
    strangers = []
    seen = {"in_command": set(), "faults": set(), "turbines": set(), "states_of": set(), "polls": 0}
    last = None
    while up.poll() is None and time.monotonic() - started < RUN_S + 10:
        t = time.monotonic() - started
        if not strangers and t >= STRANGERS_AT_S:
            for who in ("none", "guest", "forged"):
                sec = ["--secure", os.path.join(secure_dir, who)] if secure_dir and who != "none" else []
                strangers.append((who, subprocess.Popen(
                    [stranger, "--dds", vendor, "--domain", str(domain), "--for-s", str(STRANGERS_FOR_S), *sec],
                    stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)))
        try:
            state = api(port)
        except OSError:
            state = None
        if state and strangers and t < STRANGERS_AT_S + STRANGERS_FOR_S + 1.0:
            seen["polls"] += 1
            for tv in state["turbines"]:
                seen["turbines"].add(tv["turbine_id"])
                if tv.get("controller"):
                    seen["states_of"].add(tv["turbine_id"])
                if tv.get("truth"):
                    seen["in_command"].add(tv["truth"]["controller_in_command"])
                    seen["faults"].add(tv["truth"]["active_faults"])
        if state:
            last = state
        time.sleep(0.2)  # poll
    if up.poll() is None:
        up.kill()
    up.wait()
    said = {}
    for who, p in strangers:
        out, _ = p.communicate(timeout=30)
        said[who] = out
        open(os.path.join(here, f"stranger-{who}.log"), "w").write(out)
    capture.send_signal(signal.SIGINT)
    capture.wait(timeout=10)
    seen["last"] = last
    seen["said"] = said
    seen["up_status"] = up.returncode
    seen["capture_bytes"] = os.path.getsize(capture_file)
    seen["plaintext_in_capture"] = KNOWN_PLAINTEXT in open(capture_file, "rb").read()
    return seen


def heard(said):
    """Measurements a stranger heard, from its last line (0 when it was refused at the door)."""
    for line in said.splitlines():
        if line.startswith("stranger: heard "):
            return int(line.split()[2])
    return 0


def judge_open(seen, failures):
    if "stranger" not in seen["in_command"]:
        failures.append(f"open: the stranger's commands were never applied ({sorted(seen['in_command'])}): "
                        "the secure run's checks could not fail")
    if seen["faults"] == {0}:
        failures.append("open: the stranger's fault was never injected")
    if 7 not in seen["states_of"]:
        failures.append("open: the stranger's turbine 7 was never served")
    if not seen["plaintext_in_capture"]:
        failures.append(f"open: the capture ({seen['capture_bytes']} bytes) lacks the known plaintext: "
                        "the secure run's capture check could not fail")


def judge_secure(seen, failures):
    last = seen["last"]
    if seen["polls"] < 10:
        return failures.append(f"secure: the console answered only {seen['polls']} times during the strangers")
    alive = {s["service_name"] for s in last["services"] if s["alive"]}
    if not {"plant", "controller", "monitor", "console"} <= alive:
        failures.append(f"secure: not every service alive on the console: {sorted(alive)}")
    turbine = next((t for t in last["turbines"] if t["turbine_id"] == 1), None)
    if not turbine or not turbine.get("truth") or not turbine.get("controller") or not turbine.get("report"):
        return failures.append("secure: the console lacks turbine 1's truth, controller state or monitor report")
    truth = turbine["truth"]
    if abs(truth["rotor_speed_rad_s"] / NOMINAL - 1) > 0.02 or truth["mode"] != "PLANT_NORMAL":
        failures.append(f"secure: not regulating: {truth['rotor_speed_rad_s']:.4f} rad/s, {truth['mode']}")
    if truth["commands_applied"] < 500:
        failures.append(f"secure: only {truth['commands_applied']} commands applied")
    if not any(a["kind"] == "ALARM_ROTOR_SPEED_LIMIT" for a in last["alarms"]):
        failures.append("secure: the monitor's start-up alarm is not on the console")
    if seen["in_command"] != {"controller"}:
        failures.append(f"secure: in command during the strangers: {sorted(seen['in_command'])}")
    if seen["faults"] != {0}:
        failures.append(f"secure: active faults during the strangers: {sorted(seen['faults'])}")
    if seen["turbines"] != {1}:
        failures.append(f"secure: turbines heard of: {sorted(seen['turbines'])}")
    for who, out in seen["said"].items():
        if heard(out):
            failures.append(f"secure: the stranger {who} heard {heard(out)} measurements")
    if "refused: writer PitchCommand" not in seen["said"].get("guest", ""):
        failures.append("secure: the guest was not refused a PitchCommand writer by its own plugins")
    if seen["plaintext_in_capture"]:
        failures.append("secure: the capture holds a sample's plaintext")
    if seen["capture_bytes"] < 100000:
        failures.append(f"secure: the capture holds only {seen['capture_bytes']} bytes: nothing was captured?")


def main():
    windpitch, work, repo, stranger, vendor = sys.argv[1:6]
    domain, port = take_domain(), take_port()
    if os.geteuid() != 0:
        return skip("capturing loopback traffic (tcpdump) needs root (CI runs scripts/test as root)")
    fresh_directory(work)
    keys = os.path.join(work, "security")
    subprocess.run([os.path.join(repo, "scripts", "make-security"), keys], check=True, stdout=subprocess.DEVNULL)
    failures = []
    other = "cyclonedds" if vendor == "fastdds" else "fastdds"
    mixed = subprocess.run([windpitch, "up", "--secure", keys, "--dds", f"plant={vendor},controller={other}",
                            "--domain", str(domain), "--duration", "1"], capture_output=True, text=True, timeout=30)
    if mixed.returncode != 2 or "mixed DDS vendors cannot be secured" not in mixed.stderr:
        failures.append(f"up --secure with mixed vendors: status {mixed.returncode}, {mixed.stderr.strip()[:200]}")

    opened = run(windpitch, stranger, work, "open", vendor, domain, port, None, OPEN_SPEED)
    judge_open(opened, failures)
    secured = run(windpitch, stranger, work, "secure", vendor, domain, port, keys, 1.0)
    judge_secure(secured, failures)
    for name, seen in (("open", opened), ("secure", secured)):
        print(f"{name:6s} in command {sorted(seen['in_command'])}, faults {sorted(seen['faults'])}, "
              f"turbines {sorted(seen['turbines'])}, strangers heard "
              f"{ {w: heard(o) for w, o in seen['said'].items()} }, capture {seen['capture_bytes']} bytes, "
              f"known plaintext {'found' if seen['plaintext_in_capture'] else 'absent'}", flush=True)
    return verdict(failures, work)


if __name__ == "__main__":
    sys.exit(main())
