#!/usr/bin/env python3
"""Where MNACC's samples outside its constraints meet the pitch actuator's
limits: for each sample of the true state outside (e1 = omega_r - omega_r,d
or e2 = omega_r' - alpha_1(e1, t), the law's alpha_1 at the true e1, on or
past its bound, as `windpitch montecarlo` counts them), whether a blade sat at its lowest pitch, moved at its rate
limit (from consecutive samples), or neither: at the first two the law had
no authority left in that sample, whatever it asked.

usage: actuator_at_violations.py OUT_DIR [--from S] [--to S]
                                 [--min-pitch-deg -2] [--max-rate-deg-s 8]
       OUT_DIR: a `windpitch montecarlo --keep-series --out OUT_DIR` directory
"""

import argparse
import csv
import glob
import math
import os
import sys

NOMINAL_ROTOR_SPEED_RAD_S = 162.0 / 95.0  # omega_r,d: omega_g,N / N_g (benchmark.md)
SAMPLE_TIME_S = 0.01


def outside(r):
    e1 = float(r["rotor_speed_rad_s"]) - NOMINAL_ROTOR_SPEED_RAD_S
    e2 = float(r["rotor_acceleration_rad_s2"]) - float(r["alpha1_at_true_e1_rad_s2"])
    return (e1 >= float(r["e1_upper_rad_s"]) or e1 <= float(r["e1_lower_rad_s"]) or
            e2 >= float(r["e2_upper_rad_s2"]) or e2 <= float(r["e2_lower_rad_s2"]))


def classify(series, start_s, end_s, min_pitch_rad, max_rate_rad_s):
    counts = {"blade at its lowest pitch": 0, "blade at its rate limit": 0, "neither": 0}
    with open(series, newline="") as f:
        previous = None
        for r in csv.DictReader(f):
            t = float(r["time_s"])
            pitch = [float(r[f"pitch{k}_rad"]) for k in range(3)]
            if start_s <= t < end_s and float(r["e1_upper_rad_s"]) != 0 and outside(r):
                rate = max(abs(p - q) for p, q in zip(pitch, previous)) / SAMPLE_TIME_S if previous else 0
                if min(pitch) <= min_pitch_rad + math.radians(0.1):
                    counts["blade at its lowest pitch"] += 1
                elif rate >= 0.95 * max_rate_rad_s:
                    counts["blade at its rate limit"] += 1
                else:
                    counts["neither"] += 1
            previous = pitch
    return counts


def main():
    a = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    a.add_argument("out_dir")
    a.add_argument("--from", dest="start", type=float, default=0.0)
    a.add_argument("--to", dest="end", type=float, default=math.inf)
    a.add_argument("--min-pitch-deg", type=float, default=-2.0)
    a.add_argument("--max-rate-deg-s", type=float, default=8.0)
    args = a.parse_args()
    files = sorted(glob.glob(os.path.join(args.out_dir, "series", "*.csv")))
    if not files:
        print(f"no series in {args.out_dir}/series: run windpitch montecarlo with --keep-series", file=sys.stderr)
        return 2
    print("| series | samples outside | a blade at its lowest pitch | at its rate limit | neither |")
    print("|---|---|---|---|---|")
    total = {}
    for f in files:
        c = classify(f, args.start, args.end, math.radians(args.min_pitch_deg), math.radians(args.max_rate_deg_s))
        for k, v in c.items():
            total[k] = total.get(k, 0) + v
        print(f"| {os.path.basename(f)} | {sum(c.values())} | " + " | ".join(str(v) for v in c.values()) + " |")
    print(f"| all | {sum(total.values())} | " + " | ".join(str(v) for v in total.values()) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
