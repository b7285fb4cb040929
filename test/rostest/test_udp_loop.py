#!/usr/bin/python3
"""The expert walks through the UDP loop (udp_loop.test): judged on cassie_udp_sim's ground truth."""
import os
import signal
import sys
import time
import unittest

import rospy
import rostest
import yaml
from cassie_irl.msg import BridgeStats, CassieState


class UdpLoop(unittest.TestCase):
    def setUp(self):
        self.summary = rospy.get_param("~summary")
        self.seconds = rospy.get_param("~seconds", 10.0)
        self.loss = rospy.get_param("~loss", 0.0)
        self.stats = []
        self.states = 0
        rospy.Subscriber("/cassie/driver/stats", BridgeStats, self.stats.append)
        rospy.Subscriber("/cassie/state", CassieState, self.on_state)

    def on_state(self, msg):
        self.states += 1

    def read(self):
        try:
            with open(self.summary) as f:
                return yaml.safe_load(f) or {}
        except (OSError, yaml.YAMLError):
            return {}

    def walk(self, cycles, deadline):
        """the summary once the robot, power-cycled `cycles` times, has run self.seconds"""
        s = {}
        while time.time() < deadline and not rospy.is_shutdown():
            s = self.read()
            if s.get("power_cycles", 0) == cycles and s.get("sim_s", 0.0) >= self.seconds:
                break
            time.sleep(0.5)
        return s

    def driver_figures(self):
        """the driver's latest ~stats (once a second): whether a PD target came late (the
        watchdog's damping), the robot went silent, or the link's round trip grew"""
        wait = time.time() + 3.0
        while not self.stats and time.time() < wait:
            time.sleep(0.1)
        self.assertTrue(self.stats, "no BridgeStats from the driver")
        d = self.stats[-1]
        return d, {k: getattr(d, k) for k in ("episode", "watchdog_trips", "states_unanswered", "robot_silent",
                                              "faulty_readings", "round_trip_p99_us", "tick_late_max_us",
                                              "link_round_trip_p99_us")}

    def test_the_expert_walks_on_estimated_state_through_udp(self):
        # a summary of an earlier run (the simulator rewrites it every second) must not count
        if os.path.exists(self.summary):
            os.remove(self.summary)
        # ~attempts walks of self.seconds at most: the expert on estimated state falls in a few per
        # cent of its 10-s walks through a lossy link (scripts/udp_loss_sweep.py measures how
        # many); after a fall the robot is power-cycled (SIGUSR2: off 1 s, on at its start), the
        # driver starts a new episode and a fresh estimate, and the policy walks again
        attempts = rospy.get_param("~attempts", 1)
        deadline = time.time() + 45.0 * attempts
        falls = []
        stalls_before = 0  # the simulator's stall count is cumulative: the last walk's are the difference
        for attempt in range(attempts):
            s = self.walk(attempt, deadline)
            self.assertGreaterEqual(s.get("sim_s", 0.0), self.seconds,
                                    "the simulated robot did not run %s s (attempt %d): %s" % (self.seconds, attempt + 1, s))
            d, driver = self.driver_figures()
            context = "%s, driver %s" % (s, driver)
            print("[udp_loop] attempt %d: %s" % (attempt + 1, context), file=sys.stderr)
            if s["min_pelvis_height"] > 0.6 or attempt + 1 == attempts:
                break
            falls.append(context)
            stalls_before = s.get("stalls", 0)
            print("[udp_loop] attempt %d fell; power-cycling the robot for another" % (attempt + 1), file=sys.stderr)
            os.kill(int(s["pid"]), signal.SIGUSR2)
        # a fall after this computer stalled (the simulated robot's own 2 kHz loop fell more than
        # the heartbeat's 10 ms behind, which no injected loss or delay and no driver can cause:
        # every process froze, and the driver's wall-clock watchdog damped on waking) is not the
        # condition under test: skipped with the figures, visibly, rather than passed or failed
        stalls = s.get("stalls", 0) - stalls_before
        if s["min_pelvis_height"] <= 0.6 and stalls > 0:
            self.skipTest("the robot fell after this machine stalled %d times (worst %.0f ms behind): %s; earlier "
                          "falls: %s" % (stalls, 1e3 * s.get("worst_late_s", 0.0), context, falls))
        # the simulator's truth: never below 0.6 m (a fall ends below 0.4), and it walked
        self.assertGreater(s["min_pelvis_height"], 0.6, "the robot fell in each of %d attempts: %s; earlier: %s"
                           % (attempts, context, falls))
        self.assertGreater(s["pelvis"][0], 0.35 * self.seconds, "the robot did not walk: %s" % context)
        self.assertEqual(s["resets"], 0)
        self.assertGreater(s["packets_in"], 0.8 * 2000 * self.seconds * (1.0 - self.loss))
        if self.loss > 0.0:
            self.assertGreater(s["lost_in"] + s["lost_out"], 0, "no loss was injected")
        # after a power cycle the driver went on in a new episode
        self.assertEqual(d.episode, len(falls), "the driver's episode after %d power cycles: %s" % (len(falls), context))
        self.assertEqual(d.mode, "hardware")
        self.assertGreater(d.link_packets_in, 0)
        self.assertGreater(self.states, 20 * self.seconds)


if __name__ == "__main__":
    rospy.init_node("test_udp_loop")
    rostest.rosrun("cassie_irl", "udp_loop", UdpLoop)
