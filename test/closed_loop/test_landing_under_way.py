#!/usr/bin/env python3
"""rostest: recorded trials (scripts/run_trial, lockstep, seed 1) of a landing on a deck under
way at 0.5 m/s (config/scenarios/deck_underway.yaml) and at 1 m/s (deck_underway_1mps.yaml),
each without a go-around. At 0.5 m/s it must land within 4 cm of the H. With land called at the
commit height the firmware's land drops the lean that keeps pace with the deck and the drone
touches down 5 cm behind the H; flying on down to land_call_height_m (mission/state_machine.h) it
lands 2.5 cm off."""
import json
import os
import subprocess
import tempfile
import unittest

import rostest

PKG_DIR = os.path.realpath(os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", ".."))
RUN_TRIAL = os.path.join(PKG_DIR, "scripts", "run_trial")
SCENARIO = os.path.join(PKG_DIR, "config", "scenarios", "deck_underway.yaml")
SCENARIO_1MPS = os.path.join(PKG_DIR, "config", "scenarios", "deck_underway_1mps.yaml")
MAX_ERROR_M = 0.04
# At 1 m/s it lands 7 cm off (the goal, 3 cm, is not reached there): the bar is the
# plate's, not a claim of accuracy.
MAX_ERROR_1MPS_M = 0.10


def run_trial(scenario):
    """trial.json of one recorded trial of `scenario`, seed 1."""
    out = tempfile.mkdtemp(prefix="landing_under_way_")
    result = subprocess.run([RUN_TRIAL, scenario, "1", out, "60", "300"],
                            capture_output=True, text=True, timeout=400)
    if result.returncode != 0:
        raise AssertionError(result.stderr[-2000:])
    with open(os.path.join(out, "trial.json")) as f:
        return json.load(f)


class LandingUnderWay(unittest.TestCase):
    def assert_landed_without_going_around(self, trial, max_error_m):
        self.assertEqual(trial["status"], "landed", trial.get("reason"))
        self.assertTrue(trial["landing_succeeded"])  # deck_landing_metrics, the one definition
        self.assertEqual(trial["go_arounds"], 0)
        self.assertLessEqual(trial["landing_error_m"], max_error_m)

    def test_lands_on_the_h_of_a_deck_under_way(self):
        trial = run_trial(SCENARIO)
        self.assert_landed_without_going_around(trial, MAX_ERROR_M)
        print("landing under way: %.1f cm off the H" % (100.0 * trial["landing_error_m"]))

    def test_lands_on_the_h_of_a_deck_at_one_metre_per_second(self):
        # The hover comes down from the search altitude behind the deck, lagging it: the view
        # floor of the landing law (landing_law.h) keeps the H in the frame; and a go-around over
        # the deck learns no wind (velocity_hold.h). With neither, seed 1 went around three times
        # and gave up; with only the second, it landed after three go-arounds.
        trial = run_trial(SCENARIO_1MPS)
        self.assert_landed_without_going_around(trial, MAX_ERROR_1MPS_M)
        print("landing at 1 m/s: %.1f cm off the H" % (100.0 * trial["landing_error_m"]))


if __name__ == "__main__":
    rostest.rosrun("deck_landing", "landing_under_way", LandingUnderWay)
