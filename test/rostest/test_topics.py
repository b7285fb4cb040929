#!/usr/bin/python3
"""rostest (topics.test): rostopic echo reads one message of every topic the graph publishes."""
import subprocess
import time
import unittest

import rospy
import rostest

EXPECTED = ["/cassie/state", "/cassie/pd_target", "/cassie/joint_states", "/cassie/imu", "/cassie/odom",
            "/cassie/left_foot_wrench", "/cassie/right_foot_wrench", "/cassie/com_marker",
            "/cassie/terrain_marker", "/cassie/sim_bridge/stats", "/cassie/reward_net/reward", "/tf", "/clock"]


class Topics(unittest.TestCase):
    def test_rostopic_echoes_every_topic(self):
        rospy.wait_for_message("/cassie/state", rospy.AnyMsg, timeout=60.0)
        time.sleep(2.0)  # the 1 Hz stats and the latched markers
        published = dict(rospy.get_published_topics())
        for t in EXPECTED:
            self.assertIn(t, published, "%s is not published (published: %s)" % (t, sorted(published)))
        failures = []
        for topic, kind in sorted(published.items()):
            if topic.startswith("/rosout"):
                continue  # ROS's own log topics carry a message only when a node logs
            try:
                r = subprocess.run(["rostopic", "echo", "-n", "1", "--noarr", topic], capture_output=True, text=True,
                                   timeout=30)
                ok, why = r.returncode == 0 and "---" in r.stdout, r.stderr.strip()[-300:]
            except subprocess.TimeoutExpired:
                ok, why = False, "no message within 30 s"
            print("[topics] %-32s %-36s %s" % (topic, kind, "ok" if ok else "FAILED: " + why))
            if not ok:
                failures.append((topic, kind, why))
        self.assertEqual(failures, [])


if __name__ == "__main__":
    rospy.init_node("test_topics")
    rostest.rosrun("cassie_irl", "topics", Topics)
