"""Helpers the rostests that kill nodes share (test_respawn, test_node_restart, test_trainer_restart):
a node's pid from the master, and polling for a condition."""
import time
import xmlrpc.client

import rosgraph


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
