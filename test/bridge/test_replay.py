#!/usr/bin/env python3
"""rostest: a flight recorded from the simulated driver (record_flight.launch, in lockstep),
replayed through launch/replay.launch, gives the estimate that was recorded live: x_l, y_l, z_l
within ~tolerance_m and the angles within ~tolerance_rad, matched by stamp, for at least
~min_matched_fraction of the live estimates. Each launch runs in a ROS master of its own (a free port)."""
import csv
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import unittest

import rosbag
import rospkg
import rospy
import rostest


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def run_launch(args, log_path, wall_limit_s, done=None):
    """roslaunch ARGS in a master of its own until it ends, or until done() holds (then it is
    stopped); its exit code, or None when it was stopped."""
    env = dict(os.environ)
    env["ROS_MASTER_URI"] = "http://127.0.0.1:%d" % free_port()
    env["ROS_HOME"] = os.path.join(os.path.dirname(log_path), "ros_home")
    deadline = time.monotonic() + wall_limit_s
    with open(log_path, "w") as log:
        proc = subprocess.Popen(["roslaunch"] + args, stdout=log, stderr=subprocess.STDOUT, env=env)
        while proc.poll() is None and time.monotonic() < deadline and not (done and done()):
            time.sleep(0.1)
        if proc.poll() is not None:
            return proc.returncode
        proc.send_signal(signal.SIGINT)  # roslaunch stops its nodes and its master
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        return None


class Replay(unittest.TestCase):
    def test_replayed_estimate_matches_the_live_one(self):
        duration = rospy.get_param("~duration", 8.0)
        tolerance_m = rospy.get_param("~tolerance_m", 0.001)
        tolerance_rad = rospy.get_param("~tolerance_rad", 0.001)
        min_fraction = rospy.get_param("~min_matched_fraction", 0.9)
        pkg = rospkg.RosPack().get_path("deck_landing")
        work = tempfile.mkdtemp(prefix="deck_landing_replay_")
        try:
            bag_path = os.path.join(work, "flight.bag")
            code = run_launch([os.path.join(pkg, "test", "bridge", "record_flight.launch"),
                               "bag:=" + bag_path, "duration:=%g" % duration],
                              os.path.join(work, "record.log"), 200.0,
                              done=lambda: os.path.exists(bag_path))
            self.assertTrue(os.path.exists(bag_path), "no bag recorded (exit %s): %s" %
                            (code, open(os.path.join(work, "record.log")).read()[-3000:]))
            live = {}
            images = 0
            with rosbag.Bag(bag_path) as bag:
                for topic, msg, _ in bag.read_messages():
                    if topic == "/state_estimate":
                        live[msg.header.stamp.to_nsec()] = msg
                    elif topic.endswith("image_raw"):
                        images += 1
            rospy.loginfo("replay: recorded %d images and %d live estimates", images, len(live))
            self.assertGreater(images, 10 * duration, "the bag holds too few images")
            # In lockstep every frame is answered by its estimate; a frame without one means the
            # live run lost it (a subscriber that connected late) and the replay cannot match.
            self.assertEqual(len(live), images, "frames recorded without their live estimate")

            out = os.path.join(work, "replay")
            # Strictly in lockstep however loaded the machine, as the recorded flight was.
            code = run_launch(["deck_landing", "replay.launch", "bag:=" + bag_path, "out:=" + out,
                               "answer_timeout:=60"],
                              os.path.join(work, "replay.log"), 150.0)
            estimate_csv = os.path.join(out, "estimate.csv")
            self.assertTrue(os.path.exists(estimate_csv), "no replay output (exit %s): %s" %
                            (code, open(os.path.join(work, "replay.log")).read()[-3000:]))
            with open(estimate_csv) as f:
                replayed = list(csv.DictReader(f))
            matched = 0
            worst_m = worst_rad = 0.0
            for row in replayed:
                e = live.get(int(round(float(row["t"]) * 1e9)))
                if e is None:
                    continue
                matched += 1
                for key in ("x_l", "y_l", "z_l"):
                    worst_m = max(worst_m, abs(float(row[key]) - getattr(e, key)))
                for key in ("roll", "pitch", "yaw"):
                    worst_rad = max(worst_rad, abs(float(row[key]) - getattr(e, key)))
            rospy.loginfo("replay: %d of %d live estimates matched by stamp; worst difference "
                          "%.3g m, %.3g rad", matched, len(live), worst_m, worst_rad)
            self.assertGreaterEqual(matched, min_fraction * len(live))
            self.assertLessEqual(worst_m, tolerance_m)
            self.assertLessEqual(worst_rad, tolerance_rad)
            for plot in ("estimate.png", "commands.png", "trajectory.png", "altitude.png",
                         "heading.png"):
                self.assertTrue(os.path.exists(os.path.join(out, plot)), plot + " not written")
        finally:
            if os.environ.get("DECK_LANDING_KEEP_REPLAY") is None:
                shutil.rmtree(work, ignore_errors=True)
            else:
                print("replay: kept", work, file=sys.stderr)


if __name__ == "__main__":
    rospy.init_node("test_replay")
    rostest.rosrun("deck_landing", "replay", Replay, sys.argv)
