#!/usr/bin/env python3
"""The paper's Figures 3 to 10 for a `windpitch sim` run, as PNG files.

usage: windpitch_plot.py RUN_DIR [--compare OTHER_RUN_DIR] [--out DIR]

RUN_DIR holds timeseries.csv and summary.json (windpitch sim --out). Writes
fig3_wind.png, fig4_e1.png, fig5_e2.png, fig6_rotor_speed.png,
fig7_generator_speed.png, fig8_power.png and fig9_reference_pitch.png, and
with --compare fig10_pitch_difference.png: Delta beta = beta(RUN_DIR) -
beta(OTHER_RUN_DIR), the paper's single- minus simultaneous-fault pitch.
Called by `windpitch sim --plot`; needs python3-matplotlib (scripts/setup).
"""

import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

DEG_PER_RAD = 180 / math.pi


def load(run_dir):
    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    columns = {}
    with open(os.path.join(run_dir, "timeseries.csv"), newline="") as f:
        for row in csv.DictReader(f):
            for k, v in row.items():
                columns.setdefault(k, []).append(v)
    numeric = {}
    for k, values in columns.items():
        try:
            numeric[k] = [float(v) for v in values]
        except ValueError:
            numeric[k] = values
    return summary, numeric


def figure(title, ylabel):
    fig, ax = plt.subplots(figsize=(8, 3.6), dpi=110)
    ax.set_title(title, fontsize=10)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)
    return fig, ax


def save(fig, ax, out_dir, name, legend=True):
    if legend:
        ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    path = os.path.join(out_dir, name)
    fig.savefig(path)
    plt.close(fig)
    return path


def has_bounds(s):
    return any(v != 0 for v in s["e1_upper_rad_s"])


def error_figure(t, s, key, upper, lower, title, unit, out_dir, name):
    fig, ax = figure(title, f"[{unit}]")
    ax.plot(t, s[key], color="tab:blue", lw=0.6, label=key)
    if has_bounds(s):
        ax.plot(t, s[upper], "r--", lw=0.9, label="constructed constraints")
        ax.plot(t, s[lower], "r--", lw=0.9)
    ax.plot([t[0]], [s[key][0]], "o", mfc="none", color="k", label="initial value")
    return save(fig, ax, out_dir, name)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir")
    parser.add_argument("--compare", help="the other run for Figure 10 (Delta beta = this - other)")
    parser.add_argument("--out", help="where the PNG files go (default: RUN_DIR)")
    args = parser.parse_args()
    out_dir = args.out or args.run_dir
    os.makedirs(out_dir, exist_ok=True)
    try:
        summary, s = load(args.run_dir)
    except (OSError, KeyError, ValueError) as e:
        sys.exit(f"windpitch_plot: cannot read the run in {args.run_dir}: {e}")

    t = s["time_s"]
    label = f"{summary['scenario']}, {summary['law']}, noise Set {summary['noise_set']}, seed {summary['noise_seed']}"
    w_ref = summary["rotor_speed_reference_rad_s"]
    gear = summary["gear_ratio"]
    rated = summary["rated_power_w"]
    written = []

    fig, ax = figure(f"Figure 3: free wind speed ({label})", "[m/s]")
    ax.plot(t, s["wind_m_s"], lw=0.6, label="hub wind")
    written.append(save(fig, ax, out_dir, "fig3_wind.png"))

    written.append(error_figure(t, s, "e1_rad_s", "e1_upper_rad_s", "e1_lower_rad_s",
                                f"Figure 4: tracking error e1 ({label})", "rad/s", out_dir, "fig4_e1.png"))
    written.append(error_figure(t, s, "e2_rad_s2", "e2_upper_rad_s2", "e2_lower_rad_s2",
                                f"Figure 5: tracking error e2 ({label})", "rad/s^2", out_dir, "fig5_e2.png"))

    # Figures 6 to 8: the constraints on e1 carried to the rotor speed, the
    # generator speed (x gear ratio) and the power (proportional to the
    # generator speed at the constant full-load torque).
    def speed_figure(title, unit, scale, key, name, nominal_scale):
        fig, ax = figure(title, f"[{unit}]")
        ax.plot(t, [v * nominal_scale for v in s[key]], color="tab:blue", lw=0.6, label=key)
        if has_bounds(s):
            ax.plot(t, [(w_ref + u) * scale for u in s["e1_upper_rad_s"]], "r--", lw=0.9,
                    label="constructed constraints")
            ax.plot(t, [(w_ref + u) * scale for u in s["e1_lower_rad_s"]], "r--", lw=0.9)
        ax.axhline(w_ref * scale, color="g", ls="--", lw=0.9, label="nominal")
        return save(fig, ax, out_dir, name)

    written.append(speed_figure(f"Figure 6: rotor speed ({label})", "rad/s", 1.0, "rotor_speed_rad_s",
                                "fig6_rotor_speed.png", 1.0))
    written.append(speed_figure(f"Figure 7: generator speed ({label})", "rad/s", gear, "generator_speed_rad_s",
                                "fig7_generator_speed.png", 1.0))
    written.append(speed_figure(f"Figure 8: generated power ({label})", "MW", rated / w_ref / 1e6, "power_w",
                                "fig8_power.png", 1e-6))

    fig, ax = figure(f"Figure 9: reference pitch angle ({label})", "[deg]")
    ax.plot(t, [v * DEG_PER_RAD for v in s["pitch_reference_rad"]], lw=0.6, label="reference")
    ax.plot(t, [v * DEG_PER_RAD for v in s["pitch0_rad"]], lw=0.6, alpha=0.7, label="blade 1")
    written.append(save(fig, ax, out_dir, "fig9_reference_pitch.png"))

    if args.compare:
        try:
            other_summary, o = load(args.compare)
        except (OSError, KeyError, ValueError) as e:
            sys.exit(f"windpitch_plot: cannot read the run in {args.compare}: {e}")
        n = min(len(t), len(o["time_s"]))
        if n == 0 or any(abs(t[i] - o["time_s"][i]) > 1e-6 for i in (0, n - 1)):
            sys.exit("windpitch_plot: the two runs are not sampled at the same times (same --every and duration?)")
        fig, ax = figure(f"Figure 10: Delta beta = beta({summary['scenario']}) - beta({other_summary['scenario']})",
                         "[deg]")
        ax.plot(t[:n], [(s["pitch0_rad"][i] - o["pitch0_rad"][i]) * DEG_PER_RAD for i in range(n)], lw=0.6,
                label="Delta beta, blade 1")
        written.append(save(fig, ax, out_dir, "fig10_pitch_difference.png"))

    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
