#!/usr/bin/python3
"""rostest (respawn.test): launch/graph.launch survives the death of a node (issue 20, item 8).

The test starts the graph itself (~launch, a second roslaunch under rostest's master), so that a
node marked required="true" ends that roslaunch and not this test: the failure is then reported
instead of the whole rostest vanishing with "0 tests".
SIGKILL the policy: roslaunch respawns it, sim_bridge keeps publishing states meanwhile (its
watchdog damps the motors), and the new policy's targets flow again. SIGKILL sim_bridge: it is
respawned and states resume, answered by the same policy.
"""
import functools
import os
import signal
import subprocess
import threading
import time
import unittest

import rospy
import rostest
from cassie_irl.msg import BridgeStats, CassieState, PDTarget

import graph_processes  # test/rostest/graph_processes.py

pid_of = functools.partial(graph_processes.pid_of, caller="/test_respawn")
wait_for = functools.partial(graph_processes.wait_for, poll=0.1)


class Stream:
    """arrival times of the messages on a topic and the publisher of each"""

    def __init__(self, topic, kind):
        self.lock = threading.Lock()
        self.seen = []
        self.sub = rospy.Subscriber(topic, kind, self.on, queue_size=1000)

    def on(self, m):
        with self.lock:
            self.seen.append((time.monotonic(), m._connection_header.get("callerid", "")))

    def since(self, t, callerid=None):
        with self.lock:
            return [c for (at, c) in self.seen if at > t and (callerid is None or c == callerid)]






class Respawn(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.launch = subprocess.Popen(["roslaunch", rospy.get_param("~launch")])

    @classmethod
    def tearDownClass(cls):
        if cls.launch.poll() is None:
            cls.launch.send_signal(signal.SIGINT)
            try:
                cls.launch.wait(timeout=20.0)
            except subprocess.TimeoutExpired:
                cls.launch.kill()

    def assertGraphAlive(self):
        self.assertIsNone(self.launch.poll(),
                          "roslaunch of the graph ended (exit %s): a node marked required died and took "
                          "the graph down" % self.launch.poll())

    def setUp(self):
        self.assertGraphAlive()
        self.ns = rospy.get_param("~ns", "/cassie")
        self.states = Stream(self.ns + "/state", CassieState)
        self.targets = Stream(self.ns + "/pd_target", PDTarget)
        self.stats = []
        rospy.Subscriber(self.ns + "/sim_bridge/stats", BridgeStats, self.stats.append, queue_size=10)
        start = time.monotonic()
        self.assertTrue(wait_for(lambda: len(self.targets.since(start)) > 20, 60.0),
                        "the graph did not start (no PD targets on %s/pd_target)" % self.ns)

    def kill(self, name):
        pid = pid_of(name)
        self.assertIsNotNone(pid, "%s is not running" % name)
        os.kill(pid, signal.SIGKILL)
        return pid, time.monotonic()

    def test_a_killed_policy_is_respawned_and_the_graph_keeps_publishing(self):
        policy = self.ns + "/policy"
        old, killed = self.kill(policy)
        self.assertTrue(wait_for(lambda: self.launch.poll() is not None or pid_of(policy) not in (None, old), 30.0),
                        "%s was not respawned within 30 s" % policy)
        self.assertGraphAlive()
        respawned = time.monotonic()
        self.assertGraphAlive()
        self.assertTrue(wait_for(lambda: len(self.targets.since(respawned, policy)) > 20, 30.0),
                        "the respawned policy publishes no targets")
        back = self.targets.since(killed, policy)
        during = self.states.since(killed)
        gap = respawned - killed
        print("[respawn] policy pid %d killed; pid %d up %.2f s later; %d states meanwhile and after, "
              "%d targets from the new policy" % (old, pid_of(policy), gap, len(during), len(back)))
        # realtime mode: a state every 30 ms throughout, whoever answers
        self.assertGreater(len(self.states.since(killed)), 20 * gap)
        time.sleep(1.2)
        self.assertGreaterEqual(self.stats[-1].watchdog_trips, 1,
                                "the bridge did not damp while the policy was gone")

    def test_b_a_killed_sim_bridge_is_respawned_and_states_resume(self):
        bridge = self.ns + "/sim_bridge"
        old, killed = self.kill(bridge)
        self.assertTrue(wait_for(lambda: self.launch.poll() is not None or pid_of(bridge) not in (None, old), 30.0),
                        "%s was not respawned within 30 s" % bridge)
        self.assertGraphAlive()
        respawned = time.monotonic()
        self.assertGraphAlive()
        self.assertTrue(wait_for(lambda: len(self.states.since(respawned)) > 30, 30.0),
                        "no states from the respawned sim_bridge")
        self.assertTrue(wait_for(lambda: len(self.targets.since(respawned, self.ns + "/policy")) > 30, 10.0),
                        "the policy does not answer the respawned sim_bridge")
        print("[respawn] sim_bridge pid %d killed; pid %d up %.2f s later; states and targets resumed" %
              (old, pid_of(bridge), respawned - killed))


if __name__ == "__main__":
    rospy.init_node("test_respawn")
    rostest.rosrun("cassie_irl", "respawn", Respawn)
