#!/usr/bin/env python3
"""rostest: sweeps, the Dask engine and the hang watchdog of scripts/campaign.

- Wilson's interval against published values (Newcombe 1998, Table I, method 3).
- A 2x2 sweep (QUICK landings on the stationary deck, 2 seeds per level) on a LocalCluster of two
  workers: summary.json equals what is recomputed here, independently, from the trial files; each
  level's scenario file holds its values; no process of a trial is left running; --resume runs
  nothing again and gives the same summary.
- --scheduler: one trial on the worker of a dask-scheduler started here.
- A trial whose simulated clock stops (trial.launch duration:=1) is ended by the watchdog, run
  once more, and counted as an infrastructure failure, not as a mission failure.
"""
import csv
import json
import math
import os
import socket
import subprocess
import sys
import tempfile
import unittest

import numpy as np
import rostest
import yaml

PKG_DIR = os.path.realpath(os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", ".."))
CAMPAIGN = os.path.join(PKG_DIR, "scripts", "campaign")
SCENARIOS = os.path.join(PKG_DIR, "config", "scenarios")
sys.path.insert(0, os.path.join(PKG_DIR, "scripts"))
import campaign_sweep  # noqa: E402
import deck_landing_metrics  # noqa: E402  (the one definition of a landing's success)

LAND, LANDED = 6, 8
Z = 1.959963984540054


def rows(path):
    with open(path) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def processes_naming(path):
    """The pids of the running processes whose command line names `path` (a plain substring)."""
    found = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open("/proc/%s/cmdline" % pid, "rb") as f:
                if path.encode() in f.read():
                    found.append(int(pid))
        except OSError:
            pass  # ended meanwhile
    return found


def ancestors(pid):
    """The pids of the running process `pid`'s parent, its parent's parent, ..."""
    found = []
    while pid > 1:
        with open("/proc/%d/stat" % pid) as f:
            pid = int(f.read().rsplit(")", 1)[1].split()[1])
        found.append(pid)
    return found


def run_campaign(*args):
    return subprocess.run([sys.executable, CAMPAIGN] + list(args), capture_output=True,
                          text=True, timeout=900)


class WilsonInterval(unittest.TestCase):
    def test_published_values(self):
        # Newcombe (1998), Statistics in Medicine 17:857, Table I, method 3 (score, no correction)
        for successes, trials, lower, upper in ((81, 263, 0.2553, 0.3662),
                                                (15, 148, 0.0624, 0.1605),
                                                (0, 20, 0.0, 0.1611),
                                                (1, 29, 0.0061, 0.1718)):
            lo, hi = campaign_sweep.wilson_interval(successes, trials)
            self.assertAlmostEqual(lo, lower, places=4, msg="%d/%d" % (successes, trials))
            self.assertAlmostEqual(hi, upper, places=4, msg="%d/%d" % (successes, trials))

    def test_trials_needed_for_a_95_percent_lower_bound(self):
        n = campaign_sweep.trials_for_lower_bound(0.95)
        self.assertEqual(n, 73)
        self.assertGreaterEqual(campaign_sweep.wilson_interval(n, n)[0], 0.95)
        self.assertLess(campaign_sweep.wilson_interval(n - 1, n - 1)[0], 0.95)
        self.assertEqual(campaign_sweep.wilson_interval(0, 0), (None, None))


class KeyPaths(unittest.TestCase):
    def test_list_items_and_unknown_keys(self):
        tree = campaign_sweep.full_scenario(os.path.join(SCENARIOS, "landing_moving.yaml"))
        self.assertEqual(campaign_sweep.get_key(tree, "faults.latency_s"), 0.1)  # paper_lab's
        campaign_sweep.set_key(tree, "wind.steady_mps[1]", 2.5)
        self.assertEqual(tree["wind"]["steady_mps"], [0.0, 2.5, 0.0])
        with self.assertRaisesRegex(KeyError, "stedy_mps"):
            campaign_sweep.set_key(tree, "wind.stedy_mps[0]", 1.0)
        with self.assertRaisesRegex(KeyError, r"\[3\]"):
            campaign_sweep.get_key(tree, "wind.steady_mps[3]")
        self.assertEqual(campaign_sweep.parse_sweep("initial.position_m=[0, 1, 2],[1,1,1]"),
                         ("initial.position_m", [[0, 1, 2], [1, 1, 1]]))

    def test_one_at_a_time_flies_the_base_once(self):
        # wind 0 (the base's 0.0) is the base, and so is latency 0.1 (paper_lab's): 3 levels flown
        result = run_campaign("--list", "--one-at-a-time", "--trials", "2", "--sweep",
                              "wind.steady_mps[0]=0,0.5", "--sweep", "faults.latency_s=0.1,0.2",
                              "--out", tempfile.mkdtemp())
        self.assertEqual(result.returncode, 0, result.stderr)
        trials = result.stdout.splitlines()
        self.assertEqual(len(trials), 6, result.stdout)
        self.assertFalse(any("faults.latency_s=0.1/" in t for t in trials), result.stdout)

    def test_an_unknown_key_stops_the_campaign_naming_it(self):
        result = run_campaign("--sweep", "wind.stedy_mps[0]=0,1", "--out", tempfile.mkdtemp())
        self.assertEqual(result.returncode, 2)
        self.assertIn("stedy_mps", result.stderr)


class Sweep2x2(unittest.TestCase):
    KEYS = ("faults.latency_s", "initial.position_m[0]")

    @classmethod
    def setUpClass(cls):
        cls.out = tempfile.mkdtemp(prefix="sweep_test_")
        cls.args = ["--sweep", "faults.latency_s=0.05,0.15", "--sweep",
                    "initial.position_m[0]=0,0.1", "--base",
                    os.path.join(SCENARIOS, "landing_stationary.yaml"), "--trials", "2",
                    "--seed", "3", "--jobs", "2", "--out", cls.out]
        cls.result = run_campaign(*cls.args)
        with open(os.path.join(cls.out, "summary.json")) as f:
            cls.sweep = json.load(f)["sweep"]

    def test_ran_on_two_workers_and_wrote_everything(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr[-3000:])
        self.assertIn("[8/8]", self.result.stdout)
        for name in ("report.md", "sweep_faults_latency_s.png",
                     "sweep_initial_position_m_0_.png", "sweep_heatmap.png", "trials.jsonl"):
            self.assertTrue(os.path.exists(os.path.join(self.out, name)), name)
        self.assertIn("## Operating envelope", open(os.path.join(self.out, "report.md")).read())
        trials = [json.loads(line) for line in open(os.path.join(self.out, "trials.jsonl"))]
        self.assertEqual(len(trials), 8)
        self.assertEqual(len({t["worker_pid"] for t in trials}), 2)  # two LocalCluster workers

    def test_no_process_of_a_trial_outlives_it(self):
        # The level directories' names hold '+', '.' and '=': run_trial finds its processes by
        # them, and once missed every trial's simulator, rosbag and master (a pattern, not text).
        self.assertEqual(processes_naming(self.out + "/"), [])

    def recompute_level(self, level_dir):
        landed, errors, speeds, reasons = 0, [], [], {}
        seeds = sorted(d for d in os.listdir(level_dir) if d.startswith("seed_"))
        for seed_dir in seeds:
            trial = os.path.join(level_dir, seed_dir)
            outcome = json.load(open(os.path.join(trial, "trial.json")))
            data = rows(os.path.join(trial, "trial.csv"))
            last = data[-1]
            offset = [last["true_%s_n" % a] - last["deck_%s_n" % a] for a in "xyz"]
            offset_m = math.hypot(offset[0], offset[1])
            if deck_landing_metrics.landing_succeeded(outcome["status"], offset):
                landed += 1
                errors.append(100 * offset_m)
                # touchdown: the first landing row within 1 cm of the final height above the deck
                rest = last["true_z_n"] - last["deck_z_n"]
                i = next(k for k, r in enumerate(data) if r["phase"] in (LAND, LANDED) and
                         r["true_z_n"] - r["deck_z_n"] <= rest + 0.01)
                j = next(k for k, r in enumerate(data) if r["t"] >= data[i]["t"] - 0.15)
                height = [r["true_z_n"] - r["deck_z_n"] for r in (data[j], data[i])]
                speeds.append((height[0] - height[1]) / (data[i]["t"] - data[j]["t"]))
            else:
                key = outcome["status"] + (": " + outcome["reason"] if outcome.get("reason")
                                           else "")
                reasons[key] = reasons.get(key, 0) + 1
        return len(seeds), landed, errors, speeds, reasons

    def test_summary_recomputes_from_the_trial_files(self):
        self.assertEqual(self.sweep["mode"], "grid")
        self.assertEqual(len(self.sweep["levels"]), 4)
        combos = {(lv["values"][self.KEYS[0]], lv["values"][self.KEYS[1]])
                  for lv in self.sweep["levels"]}
        self.assertEqual(combos, {(0.05, 0), (0.05, 0.1), (0.15, 0), (0.15, 0.1)})
        for lv in self.sweep["levels"]:
            level_dir = os.path.join(self.out, lv["name"])
            scenario = yaml.safe_load(open(os.path.join(level_dir, "scenario.yaml")))
            self.assertEqual(scenario["faults"]["latency_s"], lv["values"][self.KEYS[0]])
            self.assertEqual(scenario["initial"]["position_m"][0], lv["values"][self.KEYS[1]])
            trials, landed, errors, speeds, reasons = self.recompute_level(level_dir)
            self.assertEqual(trials, 2)
            self.assertEqual(lv["trials"] + lv["infrastructure_failures"], trials)
            self.assertEqual(lv["successes"], landed, lv["name"])
            self.assertEqual(lv["failure_reasons"], reasons)
            self.assertEqual(lv["seeds"], [3, 4])
            # Wilson's interval, written out here: (p + z^2/2n -+ z sqrt(p(1-p)/n + z^2/4n^2))
            # / (1 + z^2/n)
            n, p = lv["trials"], landed / lv["trials"]
            half = Z * math.sqrt(p * (1 - p) / n + Z * Z / (4 * n * n))
            self.assertAlmostEqual(lv["wilson95"][0], max(0, (p + Z * Z / (2 * n) - half) /
                                                          (1 + Z * Z / n)), places=12)
            self.assertAlmostEqual(lv["wilson95"][1], min(1, (p + Z * Z / (2 * n) + half) /
                                                          (1 + Z * Z / n)), places=12)
            if errors:
                self.assertAlmostEqual(lv["error_cm"]["mean"], float(np.mean(errors)), places=9)
                self.assertAlmostEqual(lv["error_cm"]["p95"], float(np.percentile(errors, 95)),
                                       places=9)
                self.assertAlmostEqual(lv["contact_speed_mps"]["mean"], float(np.mean(speeds)),
                                       places=9)
                self.assertGreater(lv["contact_speed_mps"]["mean"], 0.0)  # it came down
        self.assertGreater(sum(lv["successes"] for lv in self.sweep["levels"]), 0)

    def test_resume_runs_nothing_again(self):
        before = open(os.path.join(self.out, "summary.json")).read()
        again = run_campaign(*(self.args + ["--resume"]))
        self.assertEqual(again.returncode, 0, again.stderr[-3000:])
        self.assertEqual(again.stdout.count("(resumed)"), 8, again.stdout)
        self.assertEqual(open(os.path.join(self.out, "summary.json")).read(), before)


class DaskScheduler(unittest.TestCase):
    """--scheduler: a dask-scheduler and a dask-worker of their own, the worker started in / with
    no Python path of the package (the engine's code travels with the tasks)."""

    def setUp(self):
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            port = s.getsockname()[1]
        self.address = "tcp://127.0.0.1:%d" % port
        env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
        self.logs = tempfile.mkdtemp(prefix="dask_test_")
        self.processes = []
        for command in (["dask-scheduler", "--host", "127.0.0.1", "--port", str(port)],
                        ["dask-worker", self.address, "--nworkers", "1", "--nthreads", "1"]):
            log = open(os.path.join(self.logs, command[0] + ".log"), "w")
            self.processes.append(subprocess.Popen(command + ["--no-dashboard"], cwd="/",
                                                   env=env, stdout=log, stderr=log))

    def tearDown(self):
        for process in reversed(self.processes):  # the worker first
            process.terminate()
            try:
                process.wait(timeout=60)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()

    def test_trials_run_on_the_schedulers_workers(self):
        out = tempfile.mkdtemp(prefix="scheduler_test_")
        result = run_campaign("--scheduler", self.address, "--sweep", "faults.latency_s=0.1",
                              "--base", os.path.join(SCENARIOS, "landing_stationary.yaml"),
                              "--trials", "1", "--out", out)
        self.assertEqual(result.returncode, 0, result.stderr[-3000:])
        level = json.load(open(os.path.join(out, "summary.json")))["sweep"]["levels"][0]
        self.assertEqual(level["trials"] + level["infrastructure_failures"], 1)
        trial = json.loads(open(os.path.join(out, "trials.jsonl")).readline())
        # It ran in a process the dask-worker started (its nanny's worker), not in a LocalCluster.
        self.assertIn(self.processes[1].pid, ancestors(trial["worker_pid"]))
        self.assertTrue(os.path.exists(os.path.join(out, "faults.latency_s=0.1", "seed_1",
                                                    "trial.json")))


class HangingTrial(unittest.TestCase):
    def test_the_watchdog_ends_retries_and_counts_it_as_infrastructure(self):
        # The watchdog counts from the launch: 8 s leave a loaded machine time to start the
        # clock (at 3 s a CI run's trial was stopped at 0.0 s, before its clock had run).
        out = tempfile.mkdtemp(prefix="hang_test_")
        result = run_campaign("--scenario", os.path.join(SCENARIOS, "landing_stationary.yaml"),
                              "--trials", "1", "--jobs", "1", "--stall-s", "8",
                              "--trial-args", "duration:=1", "--out", out)
        self.assertEqual(result.returncode, 0, result.stderr[-3000:])
        s = json.load(open(os.path.join(out, "summary.json")))["landing_stationary"]
        self.assertEqual(s["trials"], 0)  # no mission outcome: not a mission failure
        self.assertEqual(s["failures"], [])
        self.assertEqual(len(s["infrastructure_failures"]), 1)
        failure = s["infrastructure_failures"][0]
        self.assertEqual((failure["status"], failure["attempts"]), ("hung", 2))
        # Ended by the clock watchdog at the clock's stop (1 s), not by the 900 s wall limit.
        self.assertIn("stood still at 1.0", failure["reason"])
        first = json.load(open(os.path.join(out, "landing_stationary", "seed_1", "attempt_1",
                                            "trial.json")))
        self.assertEqual(first["status"], "hung")
        self.assertIn("Failures of the machinery", open(os.path.join(out, "report.md")).read())


class RefusedScenario(unittest.TestCase):
    def test_a_launch_that_ends_before_the_mission_flies_is_the_machinerys_failure(self):
        """A scenario the simulator refuses: the launch ends while the mission is still idle. That
        is a launch failure, retried and counted apart, named by the simulator's own message; not
        a mission that failed."""
        out = tempfile.mkdtemp(prefix="refused_test_")
        scenario = os.path.join(out, "refused.yaml")
        with open(scenario, "w") as f:
            f.write("include: [%s]\nno_such_key: 1\n" % os.path.join(SCENARIOS,
                                                                       "landing_stationary.yaml"))
        result = run_campaign("--scenario", scenario, "--trials", "1", "--jobs", "1",
                              "--out", out)
        self.assertEqual(result.returncode, 0, result.stderr[-3000:])
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)["refused"]
        self.assertEqual((s["trials"], s["failures"]), (0, []))
        self.assertEqual(len(s["infrastructure_failures"]), 1)
        failure = s["infrastructure_failures"][0]
        self.assertEqual((failure["status"], failure["attempts"]), ("launch_failed", 2))
        self.assertIn("before the mission left idle", failure["reason"])
        self.assertIn("no_such_key", failure["reason"])


if __name__ == "__main__":
    rostest.rosrun("deck_landing", "campaign_envelope", "__main__")  # every class above
