#!/usr/bin/env python3
"""Plots a replayed flight (the CSVs of replay_recorder):
  estimate.png  the H centre relative to the drone (x_l, y_l, z_l) and the yaw, over time
  commands.png  the four channels the mission would have sent
  and the demo's figures (trial_plots.py) from the estimate, a recorded flight having no truth:
  trajectory.png (the drone's path relative to the H, north and east of it), altitude.png (z_l
  against the planner's reference) and heading.png (the estimated approach heading).
  usage: replay_plots.py DIR
"""
import bisect
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
import trial_plots  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402  (trial_plots chose the Agg backend)


def load(path, numeric=True):
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return {}
    return {k: [float(r[k]) if numeric else r[k] for r in rows] for k in rows[0]}


def in_approach(phases, t):
    """Whether the mission was approaching at time t (phases.csv: its transitions)."""
    i = bisect.bisect_right(phases.get("t", []), t) - 1
    return i >= 0 and phases["phase"][i] == "approach"


def plot_estimate(out, e, t):
    fig, axes = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
    for key in ("x_l", "y_l", "z_l"):
        axes[0].plot(t, [100 * v for v in e[key]], "-", linewidth=0.8, label=key)
    axes[0].set_ylabel("[cm]")
    axes[0].legend(loc="best")
    axes[0].grid(True)
    axes[0].set_title("Estimate on the replayed flight")
    axes[1].plot(t, [math.degrees(v) for v in e["yaw"]], "-", linewidth=0.8, label="yaw")
    axes[1].set_ylabel("[deg]")
    axes[1].set_xlabel("t [s]")
    axes[1].grid(True)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "estimate.png"), dpi=110)
    plt.close(fig)


def plot_commands(out, c, t0):
    fig, ax = plt.subplots(figsize=(7, 3.6))
    tc = [x - t0 for x in c["t"]]
    for key in ("roll", "pitch", "yaw_rate", "vertical_speed"):
        ax.plot(tc, c[key], "-", linewidth=0.8, label=key)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("[rad], [rad/s], [m/s]")
    ax.grid(True)
    ax.legend(loc="best")
    ax.set_title("Commands the mission would have sent")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "commands.png"), dpi=110)
    plt.close(fig)


def plot_demo_figures(out, e, t, t0):
    # The H centre is (x_l, y_l) north and east of the drone: the drone is (-y_l, -x_l) east and
    # north of the H.
    placed = [i for i, v in enumerate(e["position_valid"]) if v]
    trial_plots.save_trajectory(
        out, [([-e["y_l"][i] for i in placed], [-e["x_l"][i] for i in placed],
               "drone (estimate)")], [([0.0], [0.0], "H centre")],
        "east of the H [m]", "north of the H [m]")
    s = load(os.path.join(out, "altitude_setpoint.csv"))
    heights = [100 * z if ok else float("nan") for z, ok in zip(e["z_l"], e["altitude_valid"])]
    trial_plots.save_altitude(out, t, [(heights, "-", "estimate z_l")],
                              [x - t0 for x in s.get("t", [])],
                              [100 * z for z in s.get("z", [])] if s else None)
    phases = load(os.path.join(out, "phases.csv"), numeric=False)
    phases["t"] = [float(x) for x in phases.get("t", [])]
    idx = [i for i, tt in enumerate(e["t"]) if e["approach_valid"][i] and in_approach(phases, tt)]
    trial_plots.save_heading(out, [([t[i] for i in idx],
                                    [math.degrees(e["approach_heading"][i]) for i in idx], "r.",
                                    "estimate")] if idx else [])


def main():
    out = sys.argv[1]
    e = load(os.path.join(out, "estimate.csv"))
    c = load(os.path.join(out, "commands.csv"))
    if not e:
        print("replay_plots: no estimates", file=sys.stderr)
        return 1
    t0 = e["t"][0]
    t = [x - t0 for x in e["t"]]
    plot_estimate(out, e, t)
    if c:
        plot_commands(out, c, t0)
    plot_demo_figures(out, e, t, t0)
    return 0


if __name__ == "__main__":
    sys.exit(main())
