"""The demo's three figures, drawn alike for a simulated trial (plot_trial.py: the truth and the
estimate) and for a replayed flight (replay_plots.py: the estimate only):
  trajectory.png  the drone's path from start to touchdown (cf. paper Fig. 26)
  altitude.png    height above the deck against the altitude planner's reference (Fig. 29)
  heading.png     the approach heading over the approach (Fig. 21)
Each function takes its curves as (values, matplotlib style, label) and writes one PNG."""
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

APPROACH = 4  # MissionStatus.PHASE_APPROACH


def save_trajectory(out_dir, paths, marks, xlabel, ylabel):
    """`paths`: [(xs, ys, label)] in metres, the first one's start marked; `marks`: [(xs, ys,
    label)] drawn as crosses (the H centre)."""
    fig, ax = plt.subplots(figsize=(5, 5))
    for i, (xs, ys, label) in enumerate(paths):
        line, = ax.plot(xs, ys, "-", label=label)
        if i == 0 and xs:
            ax.plot(xs[0], ys[0], "o", color=line.get_color(), label="start")
    for xs, ys, label in marks:
        ax.plot(xs, ys, "r+", markersize=12, label=label)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True)
    ax.legend(loc="best")
    ax.set_title("Trajectory (cf. paper Fig. 26)")
    _save(fig, out_dir, "trajectory.png")


def save_altitude(out_dir, t, curves, reference_t=None, reference_cm=None):
    """`curves`: [(heights_cm, style, label)] over `t` [s]; the planner's reference [cm] over
    `reference_t` (NaN where it has none)."""
    fig, ax = plt.subplots(figsize=(7, 3.6))
    for values, style, label in curves:
        ax.plot(t, values, style, markersize=2, linewidth=0.8, label=label)
    if reference_cm is not None:
        ax.plot(reference_t, reference_cm, "r-", linewidth=1.0,
                label="planner reference")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("[cm]")
    ax.grid(True)
    ax.legend(loc="best")
    ax.set_title("Altitude (cf. paper Fig. 29)")
    _save(fig, out_dir, "altitude.png")


def save_heading(out_dir, curves):
    """`curves`: [(t [s], heading [deg], style, label)] over the approach."""
    fig, ax = plt.subplots(figsize=(7, 3.6))
    for t, values, style, label in curves:
        ax.plot(t, values, style, markersize=3, label=label)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("heading [deg]")
    ax.grid(True)
    if curves:
        ax.legend(loc="best")
    ax.set_title("Approach heading (cf. paper Fig. 21)")
    _save(fig, out_dir, "heading.png")


def _save(fig, out_dir, name):
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, name), dpi=110)
    plt.close(fig)
