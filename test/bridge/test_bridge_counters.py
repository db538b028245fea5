#!/usr/bin/env python3
"""rostest: once the mission has landed through deck_landing/ArdroneBridge, the bridge's counters
(~counters, labelled) show what it handled: at least ~min_toggle_retries toggles retried (the
launch loses the first togglecam call), no rejected driver message and no rejected command."""
import sys
import threading
import unittest

import rospy
import rostest
from std_msgs.msg import UInt64MultiArray

from deck_landing.msg import MissionStatus


class BridgeCounters(unittest.TestCase):
    def test_counters_after_landing(self):
        landed = threading.Event()
        counted = threading.Event()
        latest = {}

        def on_status(msg):
            if msg.phase == MissionStatus.PHASE_LANDED:
                landed.set()

        def on_counters(msg):
            labels = msg.layout.dim[0].label.split(",")
            latest.update(dict(zip(labels, msg.data)))
            if landed.is_set():
                counted.set()  # a message after the landing (the latched one on connection)

        rospy.Subscriber("mission_status", MissionStatus, on_status)
        rospy.Subscriber("ardrone_bridge/counters", UInt64MultiArray, on_counters)
        deadline_s = rospy.get_param("~deadline_wall_s", 240.0)
        self.assertTrue(landed.wait(deadline_s), "the mission did not land")
        # The counters as they stand after the landing: a fresh subscription gets the latched ones.
        rospy.Subscriber("ardrone_bridge/counters", UInt64MultiArray, on_counters)
        self.assertTrue(counted.wait(30.0), "no counters from the bridge")
        rospy.loginfo("bridge counters: %s", latest)
        self.assertGreaterEqual(latest["toggle_retries"], rospy.get_param("~min_toggle_retries", 0))
        self.assertGreaterEqual(latest["toggles"], 2)
        self.assertEqual(latest["rejected_driver_messages"], 0)
        self.assertEqual(latest["rejected_commands"], 0)
        self.assertEqual(latest["callback_exceptions"], 0)


if __name__ == "__main__":
    rospy.init_node("test_bridge_counters")
    rostest.rosrun("deck_landing", "landing_ardrone_counters", BridgeCounters, sys.argv)
