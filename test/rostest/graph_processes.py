"""Helpers the rostests that kill nodes share (test_respawn, test_node_restart, test_trainer_restart,
test_actor_groups, test_actor_groups_local, test_actor_hosts): a node's pid from the master, polling
for a condition, stopping a launch, and a small endless SAC training file."""
import os
import signal
import subprocess
import time
import xmlrpc.client

import rosgraph
import yaml


def pid_of(name, caller):
    """the pid of a running node, or None when it is not registered / not answering; caller: the
    test's own node name, as the master's API wants one"""
    try:
        uri = rosgraph.Master(caller).lookupNode(name)
        code, _, pid = xmlrpc.client.ServerProxy(uri).getPid(caller)
        return pid if code == 1 else None
    except Exception:  # not registered (yet), or the registered URI is the dead process's
        return None


def wait_for(predicate, timeout, poll=0.05):
    """true as soon as predicate() holds, false when it has not within timeout seconds"""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(poll)
    return False


def stop_launch(proc, timeout):
    """ends a roslaunch as Ctrl-C does (its trainers checkpoint), and kills it when it has not exited
    within timeout seconds"""
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
    try:
        proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()


def long_sac_run(pkg, dst, replay_capacity):
    """writes dst: config/sac_imitation.yaml made small and endless for a test that stops the trainer
    itself (batch 64, updates from 300 samples, no evaluations, a metrics row every 300 samples,
    concurrent updates); the actor-group rostests share it"""
    with open(os.path.join(pkg, "config/sac_imitation.yaml")) as f:
        c = yaml.safe_load(f)
    c["sac"]["batch"] = 64
    c["learner"].update({"total_steps": 1000000, "start_steps": 300, "update_after": 300,
                         "replay_capacity": replay_capacity, "eval_every": 0, "eval_episodes": 1,
                         "checkpoint_every": 100000, "log_every": 300, "concurrent": True})
    with open(dst, "w") as f:
        yaml.safe_dump(c, f)
    return dst
