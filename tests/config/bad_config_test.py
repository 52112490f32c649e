#!/usr/bin/env python3
"""Every configuration file kind, kept outside config/ as a user would keep
it: the YAML ones (turbine, scenario, law, monitor) and the DDS XML of both
vendors (named by FASTRTPS_DEFAULT_PROFILES_FILE and CYCLONEDDS_URI). A copy
of the shipped file works (a YAML file's references to shipped files are
found in config/), and a missing file, bad YAML or XML, an unknown key or
element, a wrong type and a value out of range each end the command with
status 2 and a message naming the file, the line and the key. A usage error
on the command line is status 2 too. And DDS Security's directory
(--secure): one that lacks its files, and one whose certificate is no
certificate, each status 2 naming the directory (and the missing files), on
both vendors.

usage: bad_config_test.py WINDPITCH WORK_DIR CONFIG_DIR
"""

import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402
from test_domains import take_domain  # noqa: E402

DOMAIN = take_domain()  # every run of a service here, one at a time

# kind: (shipped file, the command that reads it ({} is the file), a key and
# its line's text as shipped, a wrong type for it, a value out of its range)
KINDS = {
    "turbine": ("turbine/benchmark_4p8mw.yaml", ["controller", "--turbine", "{}", "--duration", "0.1"],
                "gear_ratio", "  gear_ratio: 95.0", "  gear_ratio: ninety-five", "  gear_ratio: -95"),
    "scenario": ("scenarios/fault_free.yaml", ["sim", "--scenario", "{}", "--duration", "1", "--out", "OUT"],
                 "duration_s", "duration_s: 1000", "duration_s: [1000]", "duration_s: -5"),
    "law": ("controller/mnacc.yaml", ["sim", "--law", "mnacc", "--law-config", "{}", "--duration", "1", "--out", "OUT"],
            "actuator_observer_pole_rad_s", "actuator_observer_pole_rad_s: 40.0",
            "actuator_observer_pole_rad_s: {pole: 40}", "actuator_observer_pole_rad_s: -40.0"),
    "monitor": ("monitor/monitor.yaml", ["monitor", "--config", "{}", "--duration", "0.1", "--journal", "OUT/j.jsonl",
                                         "--report", "OUT/r.json"],
                "window_s", "window_s: 10.0", "window_s: ten", "window_s: -1"),
}


# vendor: (shipped file, its variable and how it names a file, the command,
# the status of a run that works, then each mistake as (line as shipped, that
# line with the mistake, the element named)). The command listens for one
# Measurement that never comes: status 4 once it has run.
XML_KINDS = {
    "cyclonedds": ("dds/cyclonedds.xml", "CYCLONEDDS_URI", "file://{}", 4, {
        "unknown_key": ("      <AllowMulticast>false</AllowMulticast>",
                        "      <Bogus>1</Bogus><AllowMulticast>false</AllowMulticast>", "Bogus"),
        "wrong_type": ("      <AllowMulticast>false</AllowMulticast>",
                       "      <AllowMulticast>maybe</AllowMulticast>", "AllowMulticast"),
        "out_of_range": ("      <MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>",
                         "      <MaxAutoParticipantIndex>-5</MaxAutoParticipantIndex>", "MaxAutoParticipantIndex"),
    }),
    "fastdds": ("dds/fastdds.xml", "FASTRTPS_DEFAULT_PROFILES_FILE", "{}", 4, {
        "unknown_key": ("        <useBuiltinTransports>false</useBuiltinTransports>",
                        "        <useBuiltinTransports>false</useBuiltinTransports><bogus>1</bogus>", "bogus"),
        "wrong_type": ("        <useBuiltinTransports>false</useBuiltinTransports>",
                       "        <useBuiltinTransports>maybe</useBuiltinTransports>", "useBuiltinTransports"),
        "out_of_range": ("        <useBuiltinTransports>false</useBuiltinTransports>",
                         "        <useBuiltinTransports>false</useBuiltinTransports>"
                         "<port><domainIDGain>70000</domainIDGain></port>", "domainIDGain"),
    }),
}
XML_COMMAND = ["echo", "Measurement", "--count", "1", "--timeout", "0.3"]


def run(windpitch, work, argv, path, env_extra=None):
    out = os.path.join(work, "out")
    os.makedirs(out, exist_ok=True)
    args = [a.replace("{}", path).replace("OUT", out) for a in argv]
    env = dict(os.environ, WINDPITCH_DOMAIN=str(DOMAIN), **(env_extra or {}))
    return subprocess.run([windpitch] + args, capture_output=True, text=True, timeout=120, env=env)


def case_runner(windpitch, outside, extension, command, env_of=lambda path: None):
    """case(name, text): writes text (None: no file) to outside/name.EXT and runs command on it."""
    def case(name, text):
        path = os.path.join(outside, f"{name}.{extension}")
        if text is not None:
            open(path, "w").write(text)
        return path, run(windpitch, outside, command, path, env_of(path))
    return case


def judge(what, path, r, named_key, at_line, needs_line, failures):
    """Status 2, and a message naming the file (and the line, and the key)."""
    said = r.stderr.strip()
    if r.returncode != 2:
        failures.append(f"{what}: status {r.returncode}, not 2: {said[-300:]}")
    if path not in said:
        failures.append(f"{what}: the message does not name the file: {said[-300:]}")
    if needs_line and not re.search(re.escape(path) + r":\d+:", said):
        failures.append(f"{what}: the message does not give the line: {said[-300:]}")
    if named_key and f"{path}:{at_line}: " not in said:
        failures.append(f"{what}: the message does not give line {at_line}: {said[-300:]}")
    if named_key and named_key not in said.split(f"{path}:{at_line}: ", 1)[-1]:
        failures.append(f"{what}: the message does not name the key {named_key}: {said[-300:]}")
    print(f"{what}: {r.returncode}: {said.splitlines()[-1] if said else ''}")


def check_xml_kinds(windpitch, work, config, failures):
    for vendor, (shipped, variable, naming, works, mistakes) in XML_KINDS.items():
        original = open(os.path.join(config, shipped)).read()
        outside = os.path.join(work, vendor)
        os.makedirs(outside, exist_ok=True)

        case = case_runner(windpitch, outside, "xml", XML_COMMAND + ["--dds", vendor],
                           lambda path, variable=variable, naming=naming: {variable: naming.format(path)})

        path, r = case("copy", original)
        if r.returncode != works:
            failures.append(f"{vendor}: the shipped XML copied to {outside} did not work: {r.returncode} "
                            f"{r.stderr.strip()[-300:]}")
        path, r = case("missing", None)
        judge(f"{vendor} missing", path, r, None, None, False, failures)
        cut = original.index("<Discovery>" if vendor == "cyclonedds" else "<builtin>") + 4
        path, r = case("bad_xml", original[:cut] + original[cut + 2:])
        judge(f"{vendor} bad_xml", path, r, None, None, True, failures)
        for name, (line, mistaken, element) in mistakes.items():
            if original.count(line + "\n") != 1:
                failures.append(f"{vendor}: the line {line!r} is not once in {shipped} (update this test)")
                continue
            at_line = original[:original.index(line)].count("\n") + 1
            path, r = case(name, original.replace(line, mistaken))
            judge(f"{vendor} {name}", path, r, element, at_line, True, failures)


def check_security_dirs(windpitch, work, config, failures):
    keys = os.path.join(work, "security")
    subprocess.run([os.path.join(os.path.dirname(config), "scripts", "make-security"), keys], check=True,
                   stdout=subprocess.DEVNULL)
    broken = os.path.join(work, "broken-identity")
    shutil.copytree(os.path.join(keys, "plant"), broken)
    open(os.path.join(broken, "cert.pem"), "w").write("not a certificate\n")
    for vendor in ("fastdds", "cyclonedds"):
        for what, directory, must_say in (("missing", os.path.join(work, "no-such-dir"), "cert.pem"),
                                          ("no certificate", broken, "refused it")):
            r = run(windpitch, work, ["plant", "--duration", "0.1", "--dds", vendor, "--secure", directory], "")
            said = r.stderr.strip()
            if r.returncode != 2 or directory not in said or must_say not in said:
                failures.append(f"--secure {what} on {vendor}: status {r.returncode}, {said[-300:]}")
            print(f"--secure {what} on {vendor}: {r.returncode}: {said.splitlines()[-1] if said else ''}"[:200])
        r = run(windpitch, work, ["plant", "--duration", "0.1", "--dds", vendor, "--secure",
                                  os.path.join(keys, "plant")], "")
        if r.returncode != 0:
            failures.append(f"--secure with the plant's identity on {vendor}: status {r.returncode}, "
                            f"{r.stderr.strip()[-300:]}")


def main():
    windpitch, work, config = sys.argv[1], sys.argv[2], sys.argv[3]
    fresh_directory(work)
    failures = []
    for kind, (shipped, argv, key, line, wrong_type, out_of_range) in KINDS.items():
        original = open(os.path.join(config, shipped)).read()
        if original.count(line + " ") + original.count(line + "\n") != 1:
            failures.append(f"{kind}: the line {line!r} is not once in {shipped} (update this test)")
            continue
        line_number = original[:original.index(line)].count("\n") + 1
        outside = os.path.join(work, kind)
        os.makedirs(outside, exist_ok=True)

        case = case_runner(windpitch, outside, "yaml", argv)

        path, r = case("copy", original)
        if r.returncode != 0:
            failures.append(f"{kind}: the shipped file copied to {outside} did not work: {r.returncode} "
                            f"{r.stderr.strip()[-300:]}")
        mistakes = {
            "missing": (None, None, None),
            "bad_yaml": (original.replace(line, line + "\n  : - ]["), None, None),
            "unknown_key": (original + "\nmy_typo_key: 1\n", "my_typo_key", original.count("\n") + 2),
            "wrong_type": (original.replace(line, wrong_type), key, line_number),
            "out_of_range": (original.replace(line, out_of_range), key, line_number),
        }
        for name, (text, named_key, at_line) in mistakes.items():
            path, r = case(name, text)
            judge(f"{kind} {name}", path, r, named_key and named_key + ":", at_line, name == "bad_yaml", failures)
    check_xml_kinds(windpitch, work, config, failures)
    check_security_dirs(windpitch, work, config, failures)

    for argv in (["sim", "--no-such-option"], ["sim", "--law", "nope"], ["no-such-command"], ["plant", "--speed", "x"]):
        r = subprocess.run([windpitch] + argv, capture_output=True, text=True, timeout=30)
        if r.returncode != 2:
            failures.append(f"usage error {argv}: status {r.returncode}, not 2")
    if subprocess.run([windpitch, "sim", "--help"], capture_output=True, timeout=30).returncode != 0:
        failures.append("--help is not status 0")
    shutil.rmtree(os.path.join(work, "scenario", "out"), ignore_errors=True)
    return verdict(failures, work)


if __name__ == "__main__":
    sys.exit(main())
