#!/usr/bin/env python3
"""Plots one recorded trial (trial.csv from trial_recorder) like the paper's figures
(trial_plots.py): the drone's true path in N (Fig. 26), its height above the deck against the
planner's reference (Fig. 29), the approach heading, estimate against truth (Fig. 21).
  usage: plot_trial.py TRIAL_DIR [OUT_DIR]
"""
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
import trial_plots  # noqa: E402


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
    trial_plots.save_trajectory(out_dir, [(d["true_x_n"], d["true_y_n"], "drone (truth)")],
                                [(d["deck_x_n"], d["deck_y_n"], "H centre")],
                                "x_N east [m]", "y_N north [m]")
    trial_plots.save_altitude(
        out_dir, t, [([100 * z for z in d["true_z_l"]], ".", "height above deck (truth)"),
                     ([100 * z for z in d["est_z_l"]], "-", "estimate z_l")],
        t, [100 * z for z in d["altitude_setpoint"]])
    idx = [i for i, p in enumerate(d["phase"]) if p == trial_plots.APPROACH and
           d["approach_valid"][i]]
    ta = [t[i] for i in idx]
    trial_plots.save_heading(out_dir, [
        (ta, [math.degrees(d["true_heading"][i]) for i in idx], "g--", "truth"),
        (ta, [math.degrees(d["est_heading"][i]) for i in idx], "r.", "estimate")] if idx else [])
    return 0


if __name__ == "__main__":
    sys.exit(main())
