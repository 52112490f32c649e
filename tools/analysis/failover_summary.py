#!/usr/bin/env python3
"""The failover stress table of docs/reliability.md from the output of
`ctest --test-dir build -L stress -R failover -V` (tests/reliability/
failover_test.py prints each run): per test, the runs passed, the takeover
in control periods, the largest step a change of controller added (takeover
and failback: the new controller's command against the old one's), the
backup's largest distance from the primary in the second before the fault,
the samples judged and outside their bounds, and when the primary took
command back.

usage: failover_summary.py CTEST_OUTPUT [...]
"""

import re
import sys
from collections import defaultdict

LINE = re.compile(r"^(\d+): (.*)$")
PATTERNS = {
    "takeover": re.compile(r"^takeover: .*: (\d+) control period"),
    "bump": re.compile(r"'s bump: the \w+'s command ([\d.]+) deg from"),
    "apart": re.compile(r"in the second before the fault \(\d+ samples\): at most ([\d.]+) deg"),
    "judged": re.compile(r"^samples judged from [\d.]+ s on: (\d+), outside their bounds: (\d+)"),
    "back": re.compile(r"^the primary took command back at sample \d+ \(([\d.]+) s after the stop\)"),
    "verdict": re.compile(r"^run \d+ of \d+: (ok|FAILED)$"),
}


def summarize(lines):
    names, runs = {}, defaultdict(list)
    for raw in lines:
        m = LINE.match(raw.rstrip("\n"))
        if not m:
            continue
        test, text = m.groups()
        if text.startswith("Test command:"):
            names[test] = re.search(r"failover_stress_\w+", text).group(0) if "failover_stress" in text else test
        if re.match(r"^run \d+ of \d+: (?!ok$|FAILED$)", text):
            runs[test].append(defaultdict(list))
            continue
        for key, pattern in PATTERNS.items():
            found = pattern.search(text)
            if found and runs[test]:
                runs[test][-1][key].append(found.groups())
    return names, runs


def row(name, runs):
    passed = sum(1 for r in runs if r["verdict"] and r["verdict"][0][0] == "ok")
    values = lambda key, i=0, kind=float: [kind(g[i]) for r in runs for g in r[key]]  # noqa: E731
    takeover, bump, apart = values("takeover", kind=int), values("bump"), values("apart")
    judged, outside, back = values("judged", kind=int), values("judged", 1, int), values("back")

    def span(v, fmt):
        if not v:
            return "-"
        return fmt % min(v) if min(v) == max(v) else (fmt + " to " + fmt) % (min(v), max(v))

    if not judged:
        return f"| {name} | {passed} of {len(runs)} | - | - | - | - | - |"
    samples = f"{sum(judged):,}".replace(",", " ")
    return (f"| {name} | {passed} of {len(runs)} | {span(takeover, '%d')} | {max(bump, default=0):.3f} deg | "
            f"{max(apart, default=0):.3f} deg | {samples}, {sum(outside)} | {span(back, '%.2f s')} |")


def main():
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    lines = [line for path in sys.argv[1:] for line in open(path, errors="replace")]
    names, runs = summarize(lines)
    print("| test | runs passed | takeover (control periods) | step a change added, at most | backup against "
          "primary before the fault, at most | samples judged, outside | command back after the stop |")
    print("|---|---|---|---|---|---|---|")
    for test in sorted(runs, key=lambda t: names.get(t, t)):
        print(row(names.get(test, test), runs[test]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
