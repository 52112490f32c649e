#!/usr/bin/env python3
"""The paper's Figures 3 to 10 for a `windpitch sim` run, as PNG files.

usage: windpitch_plot.py RUN_DIR [--compare OTHER_RUN_DIR] [--out DIR]

RUN_DIR holds timeseries.csv and summary.json (windpitch sim --out). Writes
fig3_wind.png, fig4_e1.png, fig5_e2.png, fig6_rotor_speed.png,
fig7_generator_speed.png, fig8_power.png and fig9_reference_pitch.png. With
--compare each has the other run as a second panel, the paper's (a) and (b),
and fig10_pitch_difference.png shows Delta beta = beta(RUN_DIR) -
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


class Run:
    def __init__(self, run_dir):
        self.summary, self.s = load(run_dir)
        m = self.summary
        self.label = f"{m['scenario']}, {m['law']}, noise Set {m['noise_set']}, seed {m['noise_seed']}"
        self.t = self.s["time_s"]


def figure(title, runs, ylabel):
    """One panel per run, stacked as the paper's (a) and (b)."""
    fig, axes = plt.subplots(len(runs), 1, figsize=(8, 3.2 * len(runs)), dpi=90, squeeze=False)
    fig.suptitle(title, fontsize=10)
    for i, (ax, run) in enumerate(zip(axes[:, 0], runs)):
        tag = f"({chr(ord('a') + i)}) " if len(runs) > 1 else ""
        ax.set_title(tag + run.label, fontsize=9)
        ax.set_xlabel("time [s]")
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
    return fig, axes[:, 0]


def save(fig, axes, out_dir, name):
    for ax in axes:
        ax.legend(loc="best", fontsize=7)
    fig.tight_layout()
    path = os.path.join(out_dir, name)
    fig.savefig(path)
    plt.close(fig)
    return path


def has_bounds(s):
    return any(v != 0 for v in s["e1_upper_rad_s"])


def plot_error(ax, run, key, upper, lower, true_values):
    """The law's error (from its estimates) and that of the true state."""
    s, t = run.s, run.t
    ax.plot(t, s[key], color="tab:blue", lw=0.6, label=key + " (the law's estimate)")
    ax.plot(t, true_values, color="tab:orange", lw=0.5, alpha=0.8, label="true state")
    if has_bounds(s):
        ax.plot(t, s[upper], "r--", lw=0.9, label="constructed constraints")
        ax.plot(t, s[lower], "r--", lw=0.9)
    ax.plot([t[0]], [s[key][0]], "o", mfc="none", color="k", label="initial value")


def plot_speed(ax, run, key, bound_scale, value_scale):
    """A speed or the power with the e1 constraints carried to it: omega_r,
    omega_g (x gear ratio) and P_g (proportional to omega_g at the constant
    full-load torque)."""
    s, t, m = run.s, run.t, run.summary
    w_ref = m["rotor_speed_reference_rad_s"]
    ax.plot(t, [v * value_scale for v in s[key]], color="tab:blue", lw=0.6, label=key)
    if has_bounds(s):
        ax.plot(t, [(w_ref + u) * bound_scale for u in s["e1_upper_rad_s"]], "r--", lw=0.9,
                label="constructed constraints")
        ax.plot(t, [(w_ref + u) * bound_scale for u in s["e1_lower_rad_s"]], "r--", lw=0.9)
    ax.axhline(w_ref * bound_scale, color="g", ls="--", lw=0.9, label="nominal")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir")
    parser.add_argument("--compare", help="the other run for Figure 10 (Delta beta = this - other)")
    parser.add_argument("--out", help="where the PNG files go (default: RUN_DIR)")
    args = parser.parse_args()
    out_dir = args.out or args.run_dir
    os.makedirs(out_dir, exist_ok=True)
    try:
        runs = [Run(args.run_dir)]
    except (OSError, KeyError, ValueError) as e:
        sys.exit(f"windpitch_plot: cannot read the run in {args.run_dir}: {e}")
    if args.compare:
        try:
            runs.append(Run(args.compare))
        except (OSError, KeyError, ValueError) as e:
            sys.exit(f"windpitch_plot: cannot read the run in {args.compare}: {e}")
    written = []

    def true_alpha1(r):
        # The theorem's e2 takes the law's alpha_1 at the true e1; series
        # written before that column existed have only the law's own.
        return r.s.get("alpha1_at_true_e1_rad_s2", r.s["alpha1_rad_s2"])

    def draw(name, title, ylabel, plot):
        fig, axes = figure(title, runs, ylabel)
        for ax, run in zip(axes, runs):
            plot(ax, run)
        written.append(save(fig, axes, out_dir, name))

    draw("fig3_wind.png", "Figure 3: free wind speed", "[m/s]",
         lambda ax, r: ax.plot(r.t, r.s["wind_m_s"], lw=0.6, label="hub wind"))
    draw("fig4_e1.png", "Figure 4: tracking error e1", "[rad/s]",
         lambda ax, r: plot_error(ax, r, "e1_rad_s", "e1_upper_rad_s", "e1_lower_rad_s",
                                  [w - r.summary["rotor_speed_reference_rad_s"] for w in r.s["rotor_speed_rad_s"]]))
    draw("fig5_e2.png", "Figure 5: tracking error e2", "[rad/s^2]",
         lambda ax, r: plot_error(ax, r, "e2_rad_s2", "e2_upper_rad_s2", "e2_lower_rad_s2",
                                  [a - a1 for a, a1 in zip(r.s["rotor_acceleration_rad_s2"], true_alpha1(r))]))
    draw("fig6_rotor_speed.png", "Figure 6: rotor speed", "[rad/s]",
         lambda ax, r: plot_speed(ax, r, "rotor_speed_rad_s", 1.0, 1.0))
    draw("fig7_generator_speed.png", "Figure 7: generator speed", "[rad/s]",
         lambda ax, r: plot_speed(ax, r, "generator_speed_rad_s", r.summary["gear_ratio"], 1.0))
    draw("fig8_power.png", "Figure 8: generated power", "[MW]",
         lambda ax, r: plot_speed(ax, r, "power_w",
                                  r.summary["rated_power_w"] / r.summary["rotor_speed_reference_rad_s"] / 1e6, 1e-6))

    def pitch(ax, r):
        ax.plot(r.t, [v * DEG_PER_RAD for v in r.s["pitch_reference_rad"]], lw=0.6, label="reference")
        ax.plot(r.t, [v * DEG_PER_RAD for v in r.s["pitch0_rad"]], lw=0.6, alpha=0.7, label="blade 1")

    draw("fig9_reference_pitch.png", "Figure 9: reference pitch angle", "[deg]", pitch)

    if len(runs) == 2:
        a, b = runs
        n = min(len(a.t), len(b.t))
        if n == 0 or any(abs(a.t[i] - b.t[i]) > 1e-6 for i in (0, n - 1)):
            sys.exit("windpitch_plot: the two runs are not sampled at the same times (same --every and duration?)")
        fig, ax = plt.subplots(figsize=(8, 3.2), dpi=90)
        ax.set_title(f"Figure 10: Delta beta = beta({a.summary['scenario']}) - beta({b.summary['scenario']})",
                     fontsize=10)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("[deg]")
        ax.grid(True, alpha=0.3)
        ax.plot(a.t[:n], [(a.s["pitch0_rad"][i] - b.s["pitch0_rad"][i]) * DEG_PER_RAD for i in range(n)], lw=0.6,
                label="Delta beta, blade 1")
        written.append(save(fig, [ax], out_dir, "fig10_pitch_difference.png"))

    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
