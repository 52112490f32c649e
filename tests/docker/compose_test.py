#!/usr/bin/env python3
"""docker-compose on a real engine: build the image, bring up plant,
controller, monitor and console on one compose network with mixed vendors,
wait until the console's JSON API reports live data from every service, check
that no constraint alarm is raised in steady state, inject a fault from a
container and see its alarm, stop the controller's container and see the
plant's safe mode and the monitor's alarm, take it all down; then the same
with docker-compose.secure.yml on top (DDS Security, every service on
Cyclone DDS, each with its own identity): every service live and healthy
(windpitch health with each service's identity, the plant started once the
controller is healthy), and a fault ordered from inside the compose network
without credentials never active;
and leave nothing running.

Starts dockerd itself where none runs (as root, with Debian's docker.io) and
makes the base image with docker/make-base-image where no registry can be
reached. Skipped, with the reason printed, only where this machine cannot run
an engine at all (not root, no cgroups); an engine that does not come up is a
failure, with the end of its log.

usage: compose_test.py REPO WORK_DIR
"""

import base64
import hashlib
import json
import os
import shutil
import subprocess
import sys
import time
import urllib.request

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, skip, verdict  # noqa: E402
from test_domains import take_port  # noqa: E402

DOCKER = "/usr/bin/docker" if os.path.exists("/usr/bin/docker") else "docker"
PROJECT = "windpitch-test"
ENGINE_START_S = 90


def run(*args, check=True, timeout=600, env=None):
    r = subprocess.run(list(args), capture_output=True, text=True, timeout=timeout, env=env)
    if check and r.returncode != 0:
        raise RuntimeError(f"{' '.join(args)} failed ({r.returncode}): {r.stderr[-2000:]}")
    return r


def engine_up():
    return subprocess.run([DOCKER, "info"], capture_output=True).returncode == 0


def cgroups_mounted():
    root = "/sys/fs/cgroup"
    return os.path.isdir(root) and bool(os.listdir(root))


def machine_cannot_run_containers():
    """Why this machine cannot run a container engine at all, or None."""
    if engine_up():
        return None
    if os.geteuid() != 0:
        return "no Docker engine runs and only root can start one (CI runs scripts/test as root)"
    if not cgroups_mounted():
        return "no cgroup filesystem at /sys/fs/cgroup (a chroot?): no container engine can run here"
    return None


def start_engine(work):
    """True if an engine ran already, else the dockerd this test started. A
    dockerd that is missing or does not come up is a failure (RuntimeError),
    with its log."""
    if engine_up():
        return True
    if shutil.which("dockerd") is None:
        raise RuntimeError("dockerd is not installed (scripts/setup installs docker.io)")
    log_path = os.path.join(work, "dockerd.log")
    log = open(log_path, "w")
    daemon = subprocess.Popen(["dockerd"], stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    for _ in range(ENGINE_START_S):
        if engine_up():
            return daemon
        if daemon.poll() is not None:
            break
        time.sleep(1)  # poll
    how = f"exited with {daemon.returncode}" if daemon.poll() is not None else f"not up after {ENGINE_START_S} s"
    daemon.terminate()
    daemon.wait(timeout=30)
    tail = "".join(open(log_path).readlines()[-40:])
    raise RuntimeError(f"dockerd did not come up ({how}); the end of {log_path}:\n{tail}")


PASSWORD = "compose test password"


def api(port, path="/api/state"):
    """Through the published port, with the operator's password (the console is off loopback in its container)."""
    auth = base64.b64encode(f"operator:{PASSWORD}".encode()).decode()
    request = urllib.request.Request(f"http://127.0.0.1:{port}{path}", headers={"Authorization": "Basic " + auth})
    with urllib.request.urlopen(request, timeout=2) as r:
        return json.load(r)


def wait_for(what, predicate, timeout_s):
    deadline = time.time() + timeout_s
    while time.time() < deadline:
        try:
            if predicate():
                return True
        except OSError:
            pass
        time.sleep(1)  # poll
    return False


def active_alarms(port, kind):
    return [a for a in api(port)["alarms"] if a["kind"] == kind and a["state"].startswith("ALARM_ACTIVE")]


def container(c, service):
    return c("ps", "-q", service).stdout.strip()


def inspect(c, service, template):
    return run(DOCKER, "inspect", "--format", template, container(c, service), check=False).stdout.strip()


SERVICES = ("monitor", "controller", "plant", "console", "recorder")


def every_health_check_passes(c, failures, phase):
    """Every service with a health check healthy (the recorder has none)."""
    healthy = lambda: all(inspect(c, s, "{{.State.Health.Status}}") == "healthy"  # noqa: E731
                          for s in SERVICES if s != "recorder")
    if not wait_for(f"every health check ({phase})", healthy, 90):
        failures.append(f"{phase}: not every service is healthy: " +
                        ", ".join(f"{s} {inspect(c, s, '{{.State.Health.Status}}')}" for s in SERVICES))


def production_checks(c, failures):
    """Health, restart policy, not root."""
    every_health_check_passes(c, failures, "plain")
    for s in SERVICES:
        if inspect(c, s, "{{.HostConfig.RestartPolicy.Name}}") != "unless-stopped":
            failures.append(f"{s}: restart policy {inspect(c, s, '{{.HostConfig.RestartPolicy.Name}}')!r}")
    user = c("exec", "-T", "monitor", "id", "-u", check=False).stdout.strip()
    if user != "10001":
        failures.append(f"the monitor runs as uid {user!r}, not the image's user windpitch (10001)")
    # A monitor that ends is started again (the launcher's "restart nothing" is windpitch up's).
    before = int(inspect(c, "monitor", "{{.RestartCount}}") or 0)
    c("exec", "-T", "monitor", "sh", "-c", "kill -TERM 1", check=False)  # the monitor ends with status 0
    if not wait_for("the monitor restarted", lambda: int(inspect(c, "monitor", "{{.RestartCount}}") or 0) > before and
                    inspect(c, "monitor", "{{.State.Running}}") == "true", 60):
        failures.append("the monitor that ended was not started again")


def journal(c):
    return c("exec", "-T", "monitor", "cat", "/var/lib/windpitch/monitor/alarms.jsonl", check=False).stdout


def volumes_survive(c, port, failures):
    """The journal and the recordings are in named volumes: after `down` and
    `up` the journal still holds the alarms of before, the recording its files."""
    kept = journal(c)
    recordings = c("exec", "-T", "recorder", "ls", "/var/lib/windpitch/recordings", check=False).stdout.split()
    if "ALARM_" not in kept:
        failures.append("the journal holds no alarm before down")
    if not recordings:
        failures.append("the recorder wrote no recording")
    c("down", timeout=120)
    c("up", "-d")
    if not wait_for("the monitor back", lambda: inspect(c, "monitor", "{{.State.Running}}") == "true", 60):
        failures.append("the monitor did not come back after up")
    again = journal(c)
    if kept and not again.startswith(kept.splitlines()[0]):
        failures.append(f"after down and up the journal lost its alarms: {again[:300]!r}")
    after = c("exec", "-T", "recorder", "ls", "/var/lib/windpitch/recordings", check=False).stdout.split()
    if not set(recordings) <= set(after):
        failures.append(f"after down and up the recordings {recordings} are not all there: {after}")
    print(f"kept across down and up: {len(kept.splitlines())} journal lines, recordings {recordings}")
    c("down", "-v", timeout=120)  # the volumes go: the secure phase starts afresh


def secure_phase(c, repo, work, port, failures):
    """docker-compose.secure.yml on top: every service secure on Cyclone DDS;
    an order from a participant without credentials inside the compose
    network changes nothing."""
    run(os.path.join(repo, "scripts", "make-security"), os.path.join(work, "security"), timeout=120)
    run("chown", "-R", "10001:10001", os.path.join(work, "security"))  # the image's user reads its identity
    secure_file = os.path.join(repo, "docker", "docker-compose.secure.yml")

    def cs(*args, **kw):
        return c("-f", secure_file, *args, **kw)
    cs("up", "-d")

    def every_service_secure():
        s = api(port)
        alive = {x["service_name"]: x["vendor"] for x in s["services"] if x["alive"]}
        live = any("truth" in t and "controller" in t and "report" in t for t in s["turbines"])
        return live and all(alive.get(n) == "VENDOR_CYCLONEDDS" for n in ("plant", "controller", "monitor", "console"))
    if not wait_for("every service, secure", every_service_secure, 90):
        failures.append("secure: the console never reported every service live on Cyclone DDS: " +
                        json.dumps(api(port).get("services", []))[:1500])
        return
    # `windpitch health`, with each service's own identity (the plant waited
    # for the controller's to pass: depends_on service_healthy).
    every_health_check_passes(cs, failures, "secure")
    cs("exec", "-T", "-e", "WINDPITCH_SECURE=", "monitor", "windpitch", "inject", "pitch_effectiveness",
       "--effectiveness", "0.05", "--duration", "15", "--dds", "cyclonedds", check=False, timeout=60)
    time.sleep(5)  # timed: the fault acts, refused or not
    truth = api(port)["turbines"][0]["truth"]
    if truth["active_faults"] != 0:
        failures.append(f"secure: a fault ordered without credentials is active ({truth['active_faults']})")


def main():
    repo, work, port = sys.argv[1], sys.argv[2], str(take_port())
    fresh_directory(work)
    why_not = machine_cannot_run_containers()
    if why_not:
        return skip(why_not)
    try:
        engine = start_engine(work)
    except RuntimeError as e:
        return verdict([str(e)])
    failures = []
    compose_file = os.path.join(repo, "docker", "docker-compose.yml")
    hash_file = os.path.join(work, "console-password.hash")
    salt = os.urandom(16)  # the format of `windpitch console --hash-password`, made independently
    digest = hashlib.pbkdf2_hmac("sha256", PASSWORD.encode(), salt, 100000)
    with open(hash_file, "w") as f:
        f.write(f"pbkdf2-sha256:100000:{salt.hex()}:{digest.hex()}\n")
    env = dict(os.environ, WINDPITCH_CONSOLE_PORT=port, WINDPITCH_CONSOLE_PASSWORD_HASH=hash_file,
               WINDPITCH_SECURITY_DIR=os.path.join(work, "security"))
    compose = ["docker-compose", "-p", PROJECT, "-f", compose_file] if shutil.which("docker-compose") else \
              [DOCKER, "compose", "-p", PROJECT, "-f", compose_file]

    def c(*args, check=True, timeout=900):
        return run(*compose, *args, check=check, timeout=timeout, env=env)

    try:
        run(os.path.join(repo, "docker", "make-base-image"), timeout=900)
        c("down", "--remove-orphans", check=False)
        c("build")
        c("up", "-d")
        production_checks(c, failures)

        def every_service_live():
            s = api(port)
            alive = {x["service_name"]: x for x in s["services"] if x["alive"]}
            vendors = {n: alive[n]["vendor"] for n in ("plant", "controller", "monitor", "console") if n in alive}
            live = any("truth" in t and "controller" in t and "report" in t for t in s["turbines"])
            return live and vendors == {"plant": "VENDOR_CYCLONEDDS", "controller": "VENDOR_FASTDDS",
                                        "monitor": "VENDOR_CYCLONEDDS", "console": "VENDOR_FASTDDS"}
        if not wait_for("every service", every_service_live, 90):
            failures.append("the console never reported every service live on its vendor: " +
                            json.dumps(api(port).get("services", []))[:1500])
        else:
            t0 = api(port)["turbines"][0]["truth"]["sim_time_s"]
            time.sleep(10)  # timed: steady state
            s = api(port)
            if s["turbines"][0]["truth"]["sim_time_s"] <= t0:
                failures.append("the turbine's data is not live")
            constraint = [a for a in s["alarms"] if a["kind"] in ("ALARM_E1_CONSTRAINT", "ALARM_E2_CONSTRAINT")]
            if constraint:
                failures.append(f"constraint alarms in steady state: {constraint}")

            # A fault injected from a container.
            c("exec", "-T", "monitor", "windpitch", "inject", "pitch_effectiveness", "--effectiveness", "0.05",
              "--duration", "15", "--dds", "cyclonedds", timeout=60)
            if not wait_for("an alarm", lambda: active_alarms(port, "ALARM_ROTOR_SPEED_LIMIT") or
                            active_alarms(port, "ALARM_PITCH_AT_LIMIT"), 30):
                failures.append("the injected fault raised no alarm on the console")

            # The controller's container goes: safe mode and the monitor's alarm.
            c("stop", "controller", timeout=60)
            if not wait_for("safe mode", lambda: active_alarms(port, "ALARM_PLANT_SAFE_MODE") and
                            active_alarms(port, "ALARM_CONTROLLER_LOST"), 30):
                failures.append("no safe-mode and controller-lost alarms after the controller's container stopped")
            if api(port)["turbines"][0]["truth"]["mode"] != "PLANT_SAFE_FEATHERING":
                failures.append("the plant is not feathering without its controller")
        volumes_survive(c, port, failures)
        secure_phase(c, repo, work, port, failures)
    except (RuntimeError, subprocess.TimeoutExpired) as e:
        failures.append(str(e))
    finally:
        logs = c("logs", "--no-color", check=False, timeout=60)
        open(os.path.join(work, "compose.log"), "w").write(logs.stdout + logs.stderr)
        c("down", "--remove-orphans", "-v", check=False, timeout=120)
        left = run(DOCKER, "ps", "-q", "--filter", f"label=com.docker.compose.project={PROJECT}", check=False).stdout
        if left.strip():
            failures.append(f"containers left running: {left.split()}")
        if engine is not True:  # the engine this test started goes too
            engine.terminate()
            engine.wait(timeout=30)
    return verdict(failures, f"compose logs in {work}/compose.log")


if __name__ == "__main__":
    sys.exit(main())
