#!/usr/bin/env python3
"""Plots one recorded trial (trial.csv from trial_recorder) like the paper's figures:
  trajectory.png  the drone's true path in N from start to touchdown (Fig. 26)
  altitude.png    height above the deck against the altitude planner's reference (Fig. 29)
  heading.png     approach heading, estimate against truth, from first sight of the LEDs (Fig. 21)
  usage: plot_trial.py TRIAL_DIR [OUT_DIR]
"""
import csv
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

APPROACH = 4  # MissionStatus.PHASE_APPROACH


def load(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}


def main():
    trial_dir = sys.argv[1]
    out_dir = sys.argv[2] if len(sys.argv) > 2 else trial_dir
    d = load(os.path.join(trial_dir, "trial.csv"))
    if not d:
        print("plot_trial: no rows in trial.csv", file=sys.stderr)
        return 1
    t0 = d["t"][0]
    t = [x - t0 for x in d["t"]]

    fig, ax = plt.subplots(figsize=(5, 5))
    ax.plot(d["true_x_n"], d["true_y_n"], "-", color="tab:blue", label="drone (truth)")
    ax.plot(d["true_x_n"][0], d["true_y_n"][0], "o", color="tab:blue", label="start")
    ax.plot(d["deck_x_n"], d["deck_y_n"], "r+", markersize=12, label="H centre")
    ax.set_xlabel("x_N east [m]")
    ax.set_ylabel("y_N north [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True)
    ax.legend(loc="best")
    ax.set_title("Trajectory (cf. paper Fig. 26)")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "trajectory.png"), dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 3.6))
    ax.plot(t, [100 * z for z in d["true_z_l"]], ".", markersize=2, label="height above deck (truth)")
    ax.plot(t, [100 * z for z in d["est_z_l"]], "-", linewidth=0.8, label="estimate z_l")
    ref = [100 * z if not math.isnan(z) else float("nan") for z in d["altitude_setpoint"]]
    ax.plot(t, ref, "r-", linewidth=1.0, label="planner reference")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("[cm]")
    ax.grid(True)
    ax.legend(loc="best")
    ax.set_title("Altitude (cf. paper Fig. 29)")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "altitude.png"), dpi=110)
    plt.close(fig)

    idx = [i for i, p in enumerate(d["phase"]) if p == APPROACH and d["approach_valid"][i]]
    fig, ax = plt.subplots(figsize=(7, 3.6))
    if idx:
        ax.plot([t[i] for i in idx], [math.degrees(d["true_heading"][i]) for i in idx], "g--",
                label="truth")
        ax.plot([t[i] for i in idx], [math.degrees(d["est_heading"][i]) for i in idx], "r.",
                markersize=3, label="estimate")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("heading [deg]")
    ax.grid(True)
    ax.legend(loc="best")
    ax.set_title("Approach heading (cf. paper Fig. 21)")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "heading.png"), dpi=110)
    plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
