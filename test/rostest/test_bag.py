#!/usr/bin/python3
"""rostest (bag.test): record 5 s of the graph, replay with --clock, compare message for message."""
import os
import signal
import subprocess
import sys
import time
import unittest

import rosbag
import rospkg
import rospy
import rostest


class BagRoundTrip(unittest.TestCase):
    def test_replay_equals_recording(self):
        artifacts = rospy.get_param("~artifacts", "/tmp")
        seconds = float(rospy.get_param("~seconds", 5.0))
        os.makedirs(artifacts, exist_ok=True)
        bag_path = os.path.join(artifacts, "record_test.bag")
        for p in (bag_path, bag_path + ".active"):
            if os.path.exists(p):
                os.remove(p)
        pkg = rospkg.RosPack().get_path("cassie_irl")

        # record: the sim graph at realtime factor 1 and rosbag record -a, stopped after `seconds`
        live = subprocess.Popen(
            ["roslaunch", os.path.join(pkg, "launch", "record.launch"), "bag:=" + bag_path,
             "realtime_factor:=1.0"], stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT,
            start_new_session=True)
        try:
            first = rospy.wait_for_message("/cassie/state", rospy.AnyMsg, timeout=60.0)
            self.assertIsNotNone(first)
            time.sleep(seconds)
        finally:
            os.killpg(live.pid, signal.SIGINT)
            try:
                live.wait(timeout=30.0)
            except subprocess.TimeoutExpired:
                os.killpg(live.pid, signal.SIGKILL)
                live.wait()
        deadline = time.time() + 20.0
        while not os.path.exists(bag_path) and time.time() < deadline:
            time.sleep(0.1)
        self.assertTrue(os.path.exists(bag_path), "rosbag record left no closed bag")

        recorded = []
        with rosbag.Bag(bag_path) as bag:
            topics = bag.get_type_and_topic_info().topics
            for topic in ("/cassie/state", "/cassie/pd_target", "/cassie/joint_states", "/tf", "/clock"):
                self.assertIn(topic, topics, "the bag has no %s" % topic)
            for _, msg, _ in bag.read_messages(topics=["/cassie/state"], raw=True):
                recorded.append(bytes(msg[1]))
        self.assertGreater(len(recorded), 0.8 * seconds * 33.3, "about 33 states per second")

        # replay: only the state stream and the clock, into a subscriber of the same topic
        replayed = []
        sub = rospy.Subscriber("/cassie/state", rospy.AnyMsg, lambda m: replayed.append(bytes(m._buff)),
                               queue_size=10000)
        play = subprocess.run(
            ["rosbag", "play", "--clock", "-q", "-d", "2", bag_path, "--topics", "/cassie/state", "/clock"],
            stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT, timeout=120.0)
        self.assertEqual(play.returncode, 0)
        deadline = time.time() + 10.0
        while len(replayed) < len(recorded) and time.time() < deadline:
            time.sleep(0.1)
        time.sleep(0.5)
        sub.unregister()
        print("bag: %d states recorded, %d replayed" % (len(recorded), len(replayed)))
        self.assertEqual(len(replayed), len(recorded))
        for i, (a, b) in enumerate(zip(recorded, replayed)):
            self.assertEqual(a, b, "state %d differs after replay" % i)


if __name__ == "__main__":
    rospy.init_node("test_bag")
    rostest.rosrun("cassie_irl", "bag", BagRoundTrip, sys.argv)
