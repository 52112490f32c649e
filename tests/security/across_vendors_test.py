#!/usr/bin/env python3
"""DDS Security across vendors, measured: Fast DDS 2.9.1 and Cyclone DDS
0.10.2 with the builtin plugins, each certificate key type scripts/make-
security makes (EC prime256v1, RSA 2048), two pairs of identities (a guest
writing ServiceStatus read by the operator, and the reverse; the plant writing
Measurement read by a controller) and both ways round (writer on Fast DDS and reader on
Cyclone, and the reverse). A probe is one tests/common/json_publisher and
one `windpitch echo --count 1`, and ends on evidence: it works when the
reader gets the sample, and fails when Cyclone logs "Begin handshake reply
failed" (it cannot read the Diffie-Hellman public key Fast DDS sends when
Fast DDS begins the handshake; a deterministic decoding error, so later
requests fail alike). It prints which and how long it took. A probe with
neither in PROBE_S (60 s, against about 1 s for either here) fails the
test, with both participants' logs in WORK_DIR. (Until 2026-12-22 a probe
was judged after a fixed 12 s, and a failing probe whose handshake had not
begun by then failed the test: docs/security.md.)

Printed as a table and written to WORK_DIR/results.json (docs/security.md
has it). Asserted, as docs/security.md says: every pair of identities works
in exactly one of its two vendor assignments, the same for both key types;
every failure is Cyclone's refusal at the handshake; and which way works is
decided by the two identities, not by which one writes: guest and operator
work with the guest on Cyclone whether the guest writes or reads
(consistent with the handshake being begun by the participant whose GUID
orders first, a GUID DDS Security derives from the certificate). Cyclone's
"Remote secure participant ... not allowed", logged now and then as it
discovers the Fast DDS participant, is recorded but decides nothing: a
later announcement of that participant is accepted. Should a vendor fix the
handshake, this test fails and the docs and `windpitch up --secure`'s
refusal of mixed vendors are to be revisited.

usage: across_vendors_test.py WINDPITCH WORK_DIR REPO JSON_PUBLISHER
"""

import json
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402
from test_domains import take_domain  # noqa: E402

PROBE_S = 60  # either outcome took about 1 s here; a bound for a loaded machine, not a wait
PAIRS = {  # (writer identity, reader identity, topic, sample)
    "guest to operator": ("guest", "operator", "ServiceStatus", {"service_name": "probe"}),
    "plant to controller": ("plant", "controller", "Measurement", {"turbine_id": 9, "sample_sequence": 1}),
    "operator to guest": ("operator", "guest", "ServiceStatus", {"service_name": "probe"}),
}
REFUSAL = "Begin handshake reply failed"
DISCOVERY_REFUSAL = "Remote secure participant"  # of a participant as it is discovered: recorded only


def probe(windpitch, publisher, keys, pair, writer_vendor, reader_vendor, domain, log_dir):
    writer, reader, topic, sample = PAIRS[pair]
    name = f"{os.path.basename(keys)}.{pair.replace(' ', '_')}.{writer_vendor}_to_{reader_vendor}"
    logs = [os.path.join(log_dir, f"{name}.{side}.log") for side in ("writer", "reader")]
    started = time.monotonic()
    with open(logs[0], "w") as w_out, open(logs[1], "w") as r_out:
        w = subprocess.Popen([publisher, topic, json.dumps(sample), "--dds", writer_vendor, "--domain", str(domain),
                              "--secure", os.path.join(keys, writer), "--for-s", str(PROBE_S + 5)],
                             stdout=w_out, stderr=subprocess.STDOUT)
        r = subprocess.Popen([windpitch, "echo", topic, "--count", "1", "--timeout", str(PROBE_S), "--dds",
                              reader_vendor, "--domain", str(domain), "--secure", os.path.join(keys, reader)],
                             stdout=r_out, stderr=subprocess.STDOUT)
        text = ""
        while r.poll() is None and REFUSAL not in text:
            time.sleep(0.05)  # poll: Cyclone's refusal, in whichever log is Cyclone's
            text = "".join(open(p).read() for p in logs)
        seconds = round(time.monotonic() - started, 2)
        for process in (r, w):
            process.terminate()
            process.wait(timeout=10)
    text = "".join(open(p).read() for p in logs)
    works = r.returncode == 0 and '"' in open(logs[1]).read()
    return {"works": works, "refused": REFUSAL if REFUSAL in text else None,
            "discovery_refusal": DISCOVERY_REFUSAL in text, "seconds": seconds}


def main():
    windpitch, work, repo, publisher = sys.argv[1:5]
    fresh_directory(work)
    failures, results = [], []
    for key in ("ec", "rsa"):
        keys = os.path.join(work, key)
        subprocess.run([os.path.join(repo, "scripts", "make-security"), "--key", key, keys], check=True,
                       stdout=subprocess.DEVNULL)
        for pair in PAIRS:
            ways = {}
            for writer_vendor, reader_vendor in (("fastdds", "cyclonedds"), ("cyclonedds", "fastdds")):
                domain = take_domain()
                got = probe(windpitch, publisher, keys, pair, writer_vendor, reader_vendor, domain, work)
                ways[writer_vendor] = got
                results.append({"key": key, "pair": pair, "writer": writer_vendor, "reader": reader_vendor, **got})
                print(f"{key:3s} {pair:20s} writer {writer_vendor:10s} reader {reader_vendor:10s} "
                      f"{'works' if got['works'] else 'fails'}"
                      f"{' (Cyclone: ' + got['refused'] + ')' if got['refused'] and not got['works'] else ''}"
                      f" in {got['seconds']:.2f} s"
                      f"{'; refused once at discovery' if got['discovery_refusal'] else ''}"
                      f" (domain {domain})", flush=True)
                if not got["works"] and not got["refused"]:
                    failures.append(f"{key} {pair} {writer_vendor} to {reader_vendor}: neither the sample nor "
                                    f"Cyclone's refusal at the handshake in {PROBE_S} s "
                                    f"(logs: {work}/{key}.{pair.replace(' ', '_')}.*)")
            if sum(w["works"] for w in ways.values()) != 1:
                failures.append(f"{key} {pair}: works in {sum(w['works'] for w in ways.values())} of its two "
                                "vendor assignments, not in exactly one (docs/security.md)")
    for pair in PAIRS:
        working = {r["key"]: r["writer"] for r in results if r["pair"] == pair and r["works"]}
        if len(set(working.values())) > 1:
            failures.append(f"{pair}: the working way depends on the key type ({working})")
    on_cyclone = {r["pair"]: PAIRS[r["pair"]][0 if r["writer"] == "cyclonedds" else 1]
                  for r in results if r["works"] and r["key"] == "ec"}
    if on_cyclone.get("guest to operator") != on_cyclone.get("operator to guest"):
        failures.append(f"guest and operator work with different identities on Cyclone: {on_cyclone}")
    json.dump(results, open(os.path.join(work, "results.json"), "w"), indent=2)
    return verdict(failures, work)


if __name__ == "__main__":
    sys.exit(main())
