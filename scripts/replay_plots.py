#!/usr/bin/env python3
"""Plots a replayed flight (the CSVs of replay_recorder):
  estimate.png  the H centre relative to the drone (x_l, y_l, z_l) and the yaw, over time
  commands.png  the four channels the mission would have sent
  usage: replay_plots.py DIR
"""
import csv
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}


def main():
    out = sys.argv[1]
    e = load(os.path.join(out, "estimate.csv"))
    c = load(os.path.join(out, "commands.csv"))
    if not e:
        print("replay_plots: no estimates", file=sys.stderr)
        return 1
    t0 = e["t"][0]
    fig, axes = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
    t = [x - t0 for x in e["t"]]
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
    if c:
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
    return 0


if __name__ == "__main__":
    sys.exit(main())
