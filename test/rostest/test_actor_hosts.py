#!/usr/bin/python3
"""rostest (actor_hosts.test): a learner and an actor group on two hosts (issue 18), the hosts
being two network namespaces this test creates and joins with a veth pair:

  cirl_learner  10.231.7.1/24: roscore, sac_trainer (~groups /g0)
  cirl_actor    10.231.7.2/24: roslaunch actor_group.launch ns:=/g0 through scripts/env_loader.sh,
                which must find the actor's address itself (the source address towards the master)

Nothing else is reachable from the namespaces (no route out, loopback only besides the pair), so
every message crosses the veth link. Checks: the group's sim_bridge registered with the actor's
address (not loopback), and the trainer learned from it: its metrics reach 1500 samples with
updates running. Skipped where the namespaces cannot be made; everything it made is removed."""
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

import rospkg
import rostest

import graph_processes  # test/rostest/graph_processes.py

NS_L, NS_A = "cirl_learner", "cirl_actor"
IP_L, IP_A = "10.231.7.1", "10.231.7.2"
PORT = 11781
MASTER = "http://%s:%d" % (IP_L, PORT)


def sh(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def teardown_net():
    for ns in (NS_L, NS_A):
        sh(["ip", "netns", "del", ns])
    sh(["ip", "link", "del", "cirl_vl"])


def make_net():
    """the two namespaces and the veth pair; None when made, else why not"""
    teardown_net()
    steps = [["ip", "netns", "add", NS_L], ["ip", "netns", "add", NS_A],
             ["ip", "link", "add", "cirl_vl", "type", "veth", "peer", "name", "cirl_va"],
             ["ip", "link", "set", "cirl_vl", "netns", NS_L], ["ip", "link", "set", "cirl_va", "netns", NS_A],
             ["ip", "-n", NS_L, "addr", "add", IP_L + "/24", "dev", "cirl_vl"],
             ["ip", "-n", NS_A, "addr", "add", IP_A + "/24", "dev", "cirl_va"],
             ["ip", "-n", NS_L, "link", "set", "cirl_vl", "up"], ["ip", "-n", NS_A, "link", "set", "cirl_va", "up"],
             ["ip", "-n", NS_L, "link", "set", "lo", "up"], ["ip", "-n", NS_A, "link", "set", "lo", "up"]]
    if shutil.which("ip") is None:
        return "no ip(8) (install iproute2)"
    for s in steps:
        r = sh(s)
        if r.returncode != 0:
            teardown_net()
            return "%s: %s" % (" ".join(s), (r.stderr or r.stdout).strip())
    return None


class ActorHosts(unittest.TestCase):
    def test_group_on_another_host(self):
        why = make_net()
        if why:
            print("[actor_hosts] SKIPPED: network namespaces cannot be made here (%s); run as root" % why, flush=True)
            self.skipTest("network namespaces cannot be made: %s" % why)
        pkg = rospkg.RosPack().get_path("cassie_irl")
        work = tempfile.mkdtemp(prefix="cassie_actor_hosts_")
        setup = os.path.join(pkg, "catkin_ws", "devel", "setup.bash")
        if not os.path.exists(setup):  # the package inside a workspace's src/: the workspace's devel
            setup = os.path.join(os.environ.get("CMAKE_PREFIX_PATH", "").split(":")[0], "setup.bash")
        cfg, run = os.path.join(work, "sac.yaml"), os.path.join(work, "run")
        graph_processes.long_sac_run(pkg, cfg, replay_capacity=50000)
        env = {k: v for k, v in os.environ.items() if not k.startswith("ROS_") and k != "CASSIE_IRL_NETWORK_SET"}
        env.update({"ROS_MASTER_URI": MASTER, "ROS_HOME": os.path.join(work, "ros_home"), "CASSIE_IRL_SETUP": setup})
        procs = []

        def start(ns, script, name, ros_ip=None):
            e = dict(env)
            if ros_ip:
                e["ROS_IP"] = ros_ip
            log = open(os.path.join(work, name + ".log"), "w")
            p = subprocess.Popen(["ip", "netns", "exec", ns, "bash", "-c", script], env=e, stdout=log,
                                 stderr=subprocess.STDOUT, start_new_session=True)
            procs.append((p, log))
            return p

        try:
            start(NS_L, 'source "$CASSIE_IRL_SETUP" && exec roscore -p %d' % PORT, "roscore", IP_L)
            # the actor side: no ROS_IP given, the env-loader finds it (as roslaunch's <machine> uses it)
            start(NS_A, 'sleep 3; exec "%s" roslaunch --wait cassie_irl actor_group.launch ns:=/g0'
                  % os.path.join(pkg, "scripts", "env_loader.sh"), "actor")
            start(NS_L, 'source "$CASSIE_IRL_SETUP" && sleep 3 && exec rosrun cassie_irl sac_trainer __name:=sac_trainer'
                  ' _config:=%s _out_dir:=%s _groups:=/g0 _drop_after:=10' % (cfg, run), "trainer", IP_L)
            uri = None
            deadline = time.time() + 120
            while time.time() < deadline and uri is None:
                r = sh(["ip", "netns", "exec", NS_L, "/usr/bin/python3", "-c",
                        "import xmlrpc.client as x; print(x.ServerProxy('%s').lookupNode('/t', '/g0/sim_bridge')[2])"
                        % MASTER])
                if r.returncode == 0 and r.stdout.strip().startswith("http"):
                    uri = r.stdout.strip()
                else:
                    time.sleep(1.0)
            self.assertIsNotNone(uri, "the actor's sim_bridge never registered with the master (see %s)" % work)
            self.assertIn(IP_A, uri, "the actor's sim_bridge registered as %s, not on the actor's address" % uri)
            steps = 0
            deadline = time.time() + 200
            while time.time() < deadline and steps < 1500:
                time.sleep(2.0)
                path = os.path.join(run, "metrics.csv")
                if os.path.exists(path):
                    with open(path) as f:
                        lines = f.read().splitlines()
                    if len(lines) > 1:
                        head, last = lines[0].split(","), lines[-1].split(",")
                        row = dict(zip(head, last))
                        steps = int(float(row["step"]))
                        ups = float(row["updates_per_s"])
            self.assertGreaterEqual(steps, 1500, "the trainer logged %d samples from the actor host (see %s)"
                                    % (steps, work))
            self.assertGreater(ups, 0.0, "no updates running")
            print("[actor_hosts] learner at %s, group /g0 at %s (%s); %d samples crossed the veth pair, "
                  "%.0f updates/s" % (IP_L, IP_A, uri, steps, ups), flush=True)
        finally:
            for p, log in reversed(procs):
                if p.poll() is None:
                    try:
                        os.killpg(p.pid, signal.SIGINT)
                        p.wait(timeout=20)
                    except (subprocess.TimeoutExpired, ProcessLookupError):
                        try:
                            os.killpg(p.pid, signal.SIGKILL)
                        except ProcessLookupError:
                            pass
                        p.wait()
                log.close()
            # anything still running inside the namespaces
            for ns in (NS_L, NS_A):
                pids = sh(["ip", "netns", "pids", ns]).stdout.split()
                for pid in pids:
                    try:
                        os.kill(int(pid), signal.SIGKILL)
                    except (ProcessLookupError, ValueError):
                        pass
            teardown_net()
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    rostest.rosrun("cassie_irl", "actor_hosts", ActorHosts)
