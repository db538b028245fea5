#!/usr/bin/env python3
"""rostest: one recorded trial (scripts/run_trial, lockstep, seed 1) of a landing on a deck under
way at 0.5 m/s (config/scenarios/deck_underway.yaml). It must land within 4 cm of the H. With land
called at the commit height the firmware's land drops the lean that keeps pace with the deck and
the drone touches down 5 cm behind the H; flying on down to land_call_height_m
(mission/state_machine.h) it lands 2.5 cm off."""
import json
import os
import subprocess
import tempfile
import unittest

import rostest

PKG_DIR = os.path.realpath(os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", ".."))
RUN_TRIAL = os.path.join(PKG_DIR, "scripts", "run_trial")
SCENARIO = os.path.join(PKG_DIR, "config", "scenarios", "deck_underway.yaml")
MAX_ERROR_M = 0.04


class LandingUnderWay(unittest.TestCase):
    def test_lands_on_the_h_of_a_deck_under_way(self):
        out = tempfile.mkdtemp(prefix="landing_under_way_")
        result = subprocess.run([RUN_TRIAL, SCENARIO, "1", out, "60", "300"],
                                capture_output=True, text=True, timeout=400)
        self.assertEqual(result.returncode, 0, result.stderr[-2000:])
        with open(os.path.join(out, "trial.json")) as f:
            trial = json.load(f)
        self.assertEqual(trial["status"], "landed", trial.get("reason"))
        self.assertTrue(trial["landing_succeeded"])  # deck_landing_metrics, the one definition
        self.assertEqual(trial["go_arounds"], 0)
        self.assertLessEqual(trial["landing_error_m"], MAX_ERROR_M)
        print("landing under way: %.1f cm off the H" % (100.0 * trial["landing_error_m"]))


if __name__ == "__main__":
    rostest.rosrun("deck_landing", "landing_under_way", LandingUnderWay)
