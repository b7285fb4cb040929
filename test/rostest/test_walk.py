#!/usr/bin/python3
"""rostest (walk.test): a shipped policy walks in launch/walk.launch: no fall, the pelvis advances."""
import threading
import unittest

import rospy
import rostest
from cassie_irl.msg import CassieState


class Walk(unittest.TestCase):
    def test_walks_without_a_fall(self):
        steps = int(rospy.get_param("~steps", 300))
        min_speed = float(rospy.get_param("~min_speed", 0.5))
        seen = {}
        done = threading.Event()
        fell = []

        def on_state(m):
            if m.episode != 0:
                done.set()
                return
            seen[m.step] = (m.pelvis_pose.position.x, m.episode_time)
            if m.done:
                if m.done_reason == CassieState.DONE_FELL:
                    fell.append((m.step, m.done_message))
                done.set()

        sub = rospy.Subscriber("/cassie/state", CassieState, on_state, queue_size=1000)
        self.assertTrue(done.wait(timeout=90.0), "the first episode did not end within 90 s")
        sub.unregister()
        self.assertEqual(fell, [], "the policy fell: %s" % fell)
        self.assertGreaterEqual(max(seen), steps - 1, "the episode ended after %d steps" % max(seen))
        first, last = min(seen), max(seen)
        (x0, t0), (x1, t1) = seen[first], seen[last]
        speed = (x1 - x0) / (t1 - t0)
        print("[walk] %d states of episode 0 (steps %d-%d), pelvis %.2f -> %.2f m: %.3f m/s" %
              (len(seen), first, last, x0, x1, speed))
        self.assertGreater(speed, min_speed)


if __name__ == "__main__":
    rospy.init_node("test_walk")
    rostest.rosrun("cassie_irl", "walk", Walk)
