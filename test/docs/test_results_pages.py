#!/usr/bin/env python3
"""rostest: the results pages (scripts/results_pages.py). The README's results block is replaced
between its markers and nowhere else; the campaign's table gives each experiment's Wilson 95% lower
bound; every page under docs/results/ carries the mark of the command that wrote it, and the README
links both pages; `campaign --publish` refuses what it cannot publish."""
import os
import subprocess
import sys
import tempfile
import unittest

import rostest

PKG_DIR = os.path.realpath(os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(PKG_DIR, "scripts"))
import results_pages  # noqa: E402

LANDING = {"trials": 20, "successes": 5, "failures": [],
           "error_cm": {"mean": 2.59, "std": 2.2, "max": 6.6}}
HOVER = {"trials": 20, "successes": 20, "failures": [], "samples": 10,
         "error": {k: {"mean": 0.0, "std": 0.5, "max_abs": 2.0} for k in ("x_cm", "y_cm", "z_cm")}}
APPROACH = {"trials": 20, "successes": 20, "failures": [], "time_s": {"mean": 13.6},
            "search_s": {"mean": 77.7, "max": 114.9}}


class ReadmeBlock(unittest.TestCase):
    def text(self, middle):
        return "before\n%s\n%s%s\nafter\n" % (results_pages.RESULTS_BEGIN, middle,
                                             results_pages.RESULTS_END)

    def test_only_the_block_is_replaced(self):
        out = results_pages.replace_block(self.text("old row\n"), ["new row"])
        self.assertEqual(out, self.text("new row\n"))

    def test_publishing_twice_gives_the_same_text(self):
        once = results_pages.replace_block(self.text(""), ["a", "b"])
        self.assertEqual(results_pages.replace_block(once, ["a", "b"]), once)

    def test_a_readme_without_one_block_is_refused(self):
        for text in ("no markers\n", self.text("") + self.text(""),
                     "%s\n%s\n" % (results_pages.RESULTS_END, results_pages.RESULTS_BEGIN)):
            with self.assertRaises(ValueError):
                results_pages.replace_block(text, ["row"])


class CampaignTable(unittest.TestCase):
    def test_each_experiment_has_its_wilson_bound_and_figure(self):
        rows = results_pages.summary_table(
            {"deck_underway": LANDING, "hover_stationary": HOVER, "approach_far": APPROACH})
        self.assertEqual(len(rows), 2 + 3)
        # Wilson 95%: 5/20 -> 11.2%, 20/20 -> 83.9%
        self.assertEqual(rows[2], "| deck_underway | 5/20 | 11% | landing error 2.59 ± 2.20 cm "
                                  "(max 6.60) |")
        self.assertIn("| hover_stationary | 20/20 | 84% | hover error std x, y, z 0.50, 0.50, "
                      "0.50 cm |", rows)
        self.assertIn("| approach_far | 20/20 | 84% | first sight to hover 13.6 s; search "
                      "77.7 s (max 114.9) |", rows)

    def test_no_trial_is_no_bound(self):
        rows = results_pages.summary_table({"x": dict(LANDING, trials=0, successes=0,
                                                      error_cm={"mean": None, "std": None,
                                                                "max": None})})
        self.assertEqual(rows[2], "| x | 0/0 | - | landing error - ± - cm (max -) |")

    def test_bench_table_carries_value_baseline_ratio_goal(self):
        rows = results_pages.bench_table({"loop_rtf": {
            "figure": "loop_rtf", "value": 30.9, "unit": "x", "baseline": "sim_rtf_streaming",
            "baseline_value": 44.0, "ratio": 0.702, "goal": ">= 60"}})
        self.assertEqual(rows[2], "| loop_rtf | 30.9 x | sim_rtf_streaming 44 | 0.702 | >= 60 |")


class Pages(unittest.TestCase):
    def test_a_written_page_says_who_wrote_it(self):
        path = os.path.join(tempfile.mkdtemp(prefix="results_pages_"), "sub", "page.md")
        results_pages.write_page(path, "make bench", results_pages.commit_of(PKG_DIR), "one run",
                                 ["# Title", "", "body"])
        with open(path) as f:
            lines = f.read().splitlines()
        self.assertTrue(lines[0].startswith(results_pages.GENERATED_MARK + " make bench"))
        self.assertRegex(lines[2], r"^_Written by `make bench` on \d{4}-\d\d-\d\d from commit "
                                   r"\S+: one run\._$")
        self.assertEqual(lines[-1], "body")

    def test_the_repository_pages_are_generated_and_linked(self):
        with open(os.path.join(PKG_DIR, "README.md")) as f:
            readme = f.read()
        self.assertEqual(readme.count(results_pages.RESULTS_BEGIN), 1)
        self.assertEqual(readme.count(results_pages.RESULTS_END), 1)
        for page in ("campaign.md", "bench.md"):
            self.assertIn("(docs/results/%s)" % page, readme)
            path = os.path.join(PKG_DIR, "docs", "results", page)
            self.assertTrue(os.path.exists(path), path)
            with open(path) as f:
                first = f.readline()
            self.assertTrue(first.startswith(results_pages.GENERATED_MARK), path)

    def test_publish_refuses_a_sweep(self):
        result = subprocess.run(
            [sys.executable, os.path.join(PKG_DIR, "scripts", "campaign"), "--publish",
             "--sweep", "wind.steady_mps[0]=0,1", "--list"], capture_output=True, text=True)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertIn("--publish", result.stderr)


if __name__ == "__main__":
    rostest.rosrun("deck_landing", "results_pages", "__main__")  # every class above
