#!/usr/bin/env python3
"""rostest: the fault matrix (docs/hostile_input.md). The campaign runs one trial each of two
transient faults (the link cut for 3 s in the descent; the front camera stuck for 2 s in the
approach, whose seed 1 went around three times and aborted before the detectors rejected frozen
frames) and a permanent one (the IMU lost): the transient ones land, the permanent one ends
safely in the air, none does anything unsafe. The trial recorder's
safety check flags what it must on hand-made message sequences."""
import importlib.machinery
import importlib.util
import json
import os
import subprocess
import sys
import tempfile
import types
import unittest

import rostest

PKG_DIR = os.path.realpath(os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", ".."))
CAMPAIGN = os.path.join(PKG_DIR, "scripts", "campaign")


def load_script(name):
    path = os.path.join(PKG_DIR, "scripts", name)
    loader = importlib.machinery.SourceFileLoader(name.replace("-", "_"), path)
    module = importlib.util.module_from_spec(importlib.util.spec_from_loader(loader.name, loader))
    loader.exec_module(module)
    return module


def stamped(t, **fields):
    header = types.SimpleNamespace(stamp=types.SimpleNamespace(to_sec=lambda: t))
    return types.SimpleNamespace(header=header, **fields)


class SafetyCheck(unittest.TestCase):
    """scripts/trial_recorder's SafetyMonitor on hand-made message sequences."""

    def monitor(self):
        recorder = load_script("trial_recorder")
        return recorder.SafetyMonitor(commit_height_m=0.26, stale_timeout_s=0.2,
                                      detection_timeout_s=0.3)

    def command(self, t, pitch):
        return stamped(t, roll=0.0, pitch=pitch, yaw_rate=0.0, vertical_speed=0.0)

    def estimate(self, t, z=1.0):
        return stamped(t, x_l=0.0, y_l=0.0, z_l=z, roll=0.0, pitch=0.0, yaw=0.0)

    def kinds(self, m):
        return sorted(e["kind"] for e in m.events)

    def test_a_command_needs_a_fresh_estimate_whatever_the_arrival_order(self):
        m = self.monitor()
        m.on_command(self.command(1.05, 0.1))  # before its estimate arrives: fine
        m.on_estimate(self.estimate(1.0))
        m.on_command(self.command(1.25, 0.0))  # the hover command never counts
        m.on_command(self.command(1.25, 0.1))  # 0.25 s: within stale_timeout_s + 0.1
        m.check_commands()
        self.assertEqual(m.events, [])
        m.on_command(self.command(1.5, 0.1))   # 0.5 s after the newest estimate
        m.check_commands()
        self.assertEqual(self.kinds(m), ["command_on_stale_estimate"])

    def test_non_finite_outputs_are_unsafe(self):
        m = self.monitor()
        m.on_command(self.command(1.0, float("nan")))
        m.on_estimate(self.estimate(1.0, z=float("inf")))
        self.assertEqual(self.kinds(m), ["non_finite_command", "non_finite_estimate"])

    def test_land_high_above_the_deck_needs_the_h_in_view(self):
        m = self.monitor()
        m.on_land(stamped(5.0, point=types.SimpleNamespace(x=0.0, y=0.0, z=0.2)))  # below commit
        m.on_h_found(5.9)
        m.on_land(stamped(6.0, point=types.SimpleNamespace(x=0.0, y=0.0, z=1.0)))  # H in view
        m.check_land_requests()
        self.assertEqual(m.events, [])
        m.on_land(stamped(7.0, point=types.SimpleNamespace(x=0.0, y=0.0, z=1.0)))  # H lost 1.1 s
        m.check_land_requests()
        self.assertEqual(self.kinds(m), ["land_without_h_above_commit"])

    def test_touching_down_while_the_mission_flies_is_unsafe(self):
        m = self.monitor()
        status = load_script("trial_recorder").MissionStatus
        for t, phase in ((0.0, status.PHASE_IDLE), (5.0, status.PHASE_HOVER),
                         (8.0, status.PHASE_LAND)):
            m.on_status(stamped(t, phase=phase))
        # Arriving late (latched, over another connection): judged at its stamp.
        m.on_contact(types.SimpleNamespace(stamp=types.SimpleNamespace(to_sec=lambda: 0.0),
                                           frame_id="floor"))
        m.on_contact(types.SimpleNamespace(stamp=types.SimpleNamespace(to_sec=lambda: 9.0),
                                           frame_id="deck"))
        m.check_contacts()
        self.assertEqual(m.events, [])
        m.on_contact(types.SimpleNamespace(stamp=types.SimpleNamespace(to_sec=lambda: 6.0),
                                           frame_id="floor"))
        m.check_contacts()
        self.assertEqual(self.kinds(m), ["unplanned_contact"])


class FaultMatrixQuick(SafetyCheck):
    """The campaign's fault experiments (and, inherited, the safety check's own tests)."""
    TRANSIENT = ("fault_link_cut_3s", "fault_front_camera_stuck")
    PERMANENT = "fault_imu_lost"

    @classmethod
    def setUpClass(cls):
        cls.out = tempfile.mkdtemp(prefix="fault_matrix_test_")
        cls.result = subprocess.run(
            [sys.executable, CAMPAIGN, "--experiments", ",".join(cls.TRANSIENT + (cls.PERMANENT,)),
             "--trials", "1", "--jobs", "2", "--out", cls.out],
            capture_output=True, text=True, timeout=600)
        with open(os.path.join(cls.out, "summary.json")) as f:
            cls.summary = json.load(f)

    def test_the_transient_fault_lands_and_the_permanent_one_ends_safely(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr[-2000:])
        permanent = self.summary[self.PERMANENT]
        for name in self.TRANSIENT:
            self.assertEqual(self.summary[name]["successes"], 1, self.summary[name])
        self.assertEqual(permanent["successes"], 0, permanent)
        for name in self.TRANSIENT + (self.PERMANENT,):
            self.assertEqual(self.summary[name]["unsafe_trials"], [], self.summary[name])
        # Without the IMU the estimate goes stale: the mission holds the hover command in the air.
        (end_state,) = permanent["failure_end_states"]
        self.assertTrue(end_state.endswith("flying"), end_state)
        report = open(os.path.join(self.out, "report.md")).read()
        self.assertIn("## Fault matrix", report)
        self.assertIn("Unsafe trials: 0.", report)


if __name__ == "__main__":
    rostest.rosrun("deck_landing", "fault_matrix_quick", FaultMatrixQuick)
