#!/usr/bin/env python3
"""rostest: the campaign runs QUICK (3 trials each) on two experiments; summary.json parses, has
every key, and its numbers equal those recomputed here, independently, from the per-trial CSVs."""
import csv
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import unittest

import rostest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "scripts"))
import deck_landing_metrics  # noqa: E402

PKG_DIR = os.path.realpath(os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", ".."))
CAMPAIGN = os.path.join(PKG_DIR, "scripts", "campaign")
HOVER_S = 10.0
SETTLE_S = 5.0


def rows(path):
    with open(path) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def mean_std(values):
    m = sum(values) / len(values)
    return m, math.sqrt(sum((v - m) ** 2 for v in values) / len(values))


class CampaignQuick(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.out = tempfile.mkdtemp(prefix="campaign_test_")
        env = dict(os.environ, QUICK="1")
        cls.result = subprocess.run(
            [sys.executable, CAMPAIGN, "--experiments", "landing_stationary,hover_stationary",
             "--jobs", "2", "--hover-s", str(HOVER_S), "--out", cls.out],
            env=env, capture_output=True, text=True, timeout=600)
        with open(os.path.join(cls.out, "summary.json")) as f:
            cls.summary = json.load(f)

    def test_ran_and_wrote_everything(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr[-2000:])
        self.assertIn("[6/6]", self.result.stdout)  # progress was reported
        for name in ("summary.json", "report.md"):
            self.assertTrue(os.path.exists(os.path.join(self.out, name)), name)
        report = open(os.path.join(self.out, "report.md")).read()
        self.assertIn("Table 1", report)
        self.assertIn("Landing, stationary deck", report)

    def test_summary_has_every_key(self):
        self.assertEqual(set(self.summary), {"landing_stationary", "hover_stationary"})
        landing = self.summary["landing_stationary"]
        self.assertEqual(landing["trials"], 3)
        for key in ("trials", "successes", "failures", "error_cm"):
            self.assertIn(key, landing)
        self.assertEqual(set(landing["error_cm"]), {"mean", "std", "max"})
        hover = self.summary["hover_stationary"]
        self.assertEqual(hover["trials"], 3)
        self.assertEqual(set(hover["error"]),
                         {"x_cm", "y_cm", "z_cm", "roll_deg", "pitch_deg", "yaw_deg"})
        for stat in hover["error"].values():
            self.assertEqual(set(stat), {"mean", "std", "max_abs", "max_abs_trial_median"})

    def test_landing_numbers_recompute_from_the_csvs(self):
        errors = []
        flagged = 0  # trials whose trial.json says landing_succeeded (the recorder's verdict)
        for seed_dir in sorted(os.listdir(os.path.join(self.out, "landing_stationary"))):
            trial = os.path.join(self.out, "landing_stationary", seed_dir)
            outcome = json.load(open(os.path.join(trial, "trial.json")))
            flagged += outcome["landing_succeeded"] is True
            if outcome["status"] != "landed":
                continue
            last = rows(os.path.join(trial, "trial.csv"))[-1]
            offset = [last["true_%s_n" % a] - last["deck_%s_n" % a] for a in "xyz"]
            # The one definition of a success (resting on the plate), here from the CSV's truth.
            if deck_landing_metrics.landing_succeeded(outcome["status"], offset):
                errors.append(100 * math.hypot(offset[0], offset[1]))
        s = self.summary["landing_stationary"]
        self.assertEqual(s["successes"], len(errors))
        self.assertEqual(flagged, s["successes"], "trial.json and the campaign disagree")
        self.assertGreater(len(errors), 0)
        m, sd = mean_std(errors)
        self.assertAlmostEqual(s["error_cm"]["mean"], m, places=9)
        self.assertAlmostEqual(s["error_cm"]["std"], sd, places=9)
        self.assertAlmostEqual(s["error_cm"]["max"], max(errors), places=9)

    def test_hover_numbers_recompute_from_the_csvs(self):
        x_errors, yaw_errors, x_trial_max = [], [], []
        for seed_dir in sorted(os.listdir(os.path.join(self.out, "hover_stationary"))):
            trial = os.path.join(self.out, "hover_stationary", seed_dir)
            if json.load(open(os.path.join(trial, "trial.json")))["status"] != "hovered":
                continue
            data = rows(os.path.join(trial, "trial.csv"))
            start = next(r["t"] for r in data if r["phase"] == 5) + SETTLE_S
            trial_x = []
            for r in data:
                if (r["phase"] == 5 and start <= r["t"] < start + HOVER_S and r["position_valid"]
                        and r["yaw_valid"]):
                    trial_x.append(100 * (r["est_x_l"] - r["true_x_l"]))
                    d = math.remainder(r["est_yaw"] - r["true_yaw"], 2 * math.pi)
                    yaw_errors.append(math.degrees(d))
            x_errors += trial_x
            if trial_x:
                x_trial_max.append(max(map(abs, trial_x)))
        s = self.summary["hover_stationary"]
        self.assertEqual(s["samples"], len(x_errors))
        self.assertGreater(len(x_errors), 100)
        m, sd = mean_std(x_errors)
        self.assertAlmostEqual(s["error"]["x_cm"]["mean"], m, places=6)
        self.assertAlmostEqual(s["error"]["x_cm"]["std"], sd, places=6)
        self.assertAlmostEqual(s["error"]["x_cm"]["max_abs"], max(map(abs, x_errors)), places=6)
        self.assertAlmostEqual(s["error"]["x_cm"]["max_abs_trial_median"],
                               statistics.median(x_trial_max), places=6)
        m, sd = mean_std(yaw_errors)
        self.assertAlmostEqual(s["error"]["yaw_deg"]["mean"], m, places=6)
        self.assertAlmostEqual(s["error"]["yaw_deg"]["max_abs"], max(map(abs, yaw_errors)),
                               places=6)

    def test_a_trial_repeats_row_for_row(self):
        """Lockstep: a trial run again alone, with another trial beside it no more, gives the same
        truth and the same estimates at every stamp both recorded (the recorder's latest-value
        columns, phase and detections, follow TCP arrival; wall_s is the wall clock)."""
        first = os.path.join(self.out, "landing_stationary", "seed_1", "trial.csv")
        again = tempfile.mkdtemp(prefix="campaign_repeat_")
        scenario = os.path.join(PKG_DIR, "config", "scenarios", "landing_stationary.yaml")
        subprocess.run([os.path.join(PKG_DIR, "scripts", "run_trial"), scenario, "1", again,
                        "150", "300", "bag:=true"], check=True, timeout=400,
                       capture_output=True)
        a = {r["t"]: r for r in rows(first)}
        b = {r["t"]: r for r in rows(os.path.join(again, "trial.csv"))}
        common = sorted(set(a) & set(b))
        self.assertGreater(len(common), 100)
        columns = [c for c in a[common[0]] if c.startswith(("true_", "est_", "deck_"))]
        self.assertIn("est_x_l", columns)
        for t in common:
            for c in columns:
                self.assertEqual(a[t][c], b[t][c], "%s at t = %.2f s" % (c, t))


if __name__ == "__main__":
    rostest.rosrun("deck_landing", "campaign_quick", CampaignQuick)
