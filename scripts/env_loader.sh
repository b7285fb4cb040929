#!/bin/bash
# roslaunch's env-loader for the hosts that run actor groups (launch/actor_groups_hosts.launch,
# <machine env-loader="...">): it sources this checkout's workspace and runs the command roslaunch
# gives it, with the ROS address set so that the learner's host can reach the group's nodes.
#
# The address: CASSIE_IRL_ROS_IP when set, else the source address this host uses to reach the
# master (ROS_MASTER_URI, which roslaunch passes on). Without one of them the workspace's hook
# would bind everything to loopback (env-hooks/50.cassie_irl_network.sh), which is right for a
# single host and unreachable from any other. Opening the graph this way exposes it to the
# network between the hosts: ROS 1 has no authentication, so use it only on a network you trust
# (README "Security").
#
# The workspace: CASSIE_IRL_SETUP when set, else catkin_ws/devel/setup.bash beside this script.
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
setup=${CASSIE_IRL_SETUP:-$here/../catkin_ws/devel/setup.bash}
if [ ! -f "$setup" ]; then
  echo "env_loader.sh: no workspace setup at $setup; build the checkout on this host (scripts/build.sh) or set CASSIE_IRL_SETUP" >&2
  exit 1
fi
if [ -z "${CASSIE_IRL_ROS_IP:-}" ] && [ -n "${ROS_MASTER_URI:-}" ]; then
  master_host=$(echo "$ROS_MASTER_URI" | sed -E 's#^[a-z]+://([^:/]+).*#\1#')
  master_ip=$(getent ahostsv4 "$master_host" 2>/dev/null | awk 'NR == 1 { print $1 }')
  if [ -n "$master_ip" ]; then
    CASSIE_IRL_ROS_IP=$(ip -4 route get "$master_ip" 2>/dev/null | sed -nE 's/.* src ([0-9.]+).*/\1/p' | head -1)
  fi
fi
if [ -n "${CASSIE_IRL_ROS_IP:-}" ]; then
  export ROS_IP=$CASSIE_IRL_ROS_IP
  unset ROS_HOSTNAME
fi
# shellcheck disable=SC1090
source "$setup"
exec "$@"
