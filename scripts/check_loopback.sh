#!/usr/bin/env bash
# Which addresses a running graph listens on. As a fresh shell would (ROS_IP, ROS_HOSTNAME,
# ROS_MASTER_URI, CASSIE_IRL_NETWORK of the caller dropped), sources catkin_ws/devel/setup.bash,
# starts roscore on a free port (rosout under LD_PRELOAD=$CASSIE_IRL_LOOPBACK_LIB, as the README
# says) and graph.launch (sim_bridge + policy), waits for a state, and prints every listening TCP
# socket (ss -ltnp) of every process it started: rosmaster, rosout, both roslaunch processes,
# sim_bridge, policy.
#   --expect closed   (default) pass when every socket is on 127.0.0.1 or ::1
#   --expect open     pass when the master listens on all interfaces (the opt-out works)
#   --network open    export CASSIE_IRL_NETWORK=open before sourcing (the documented opt-out)
#   --ros-ip ADDR     export ROS_IP=ADDR before sourcing (another host's view: multi-host);
#                     "auto": this host's first non-loopback IPv4 address (skips when there is none)
#   --no-preload      start rosout without the loopback library
# Prints one line per socket and PASS or FAIL; exit 0 on PASS, 1 on FAIL, 77 on a skip.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
expect=closed network="" ros_ip="" preload=1
while (($#)); do
  case "$1" in
    --expect) expect="$2"; shift 2 ;;
    --network) network="$2"; shift 2 ;;
    --ros-ip) ros_ip="$2"; shift 2 ;;
    --no-preload) preload=0; shift ;;
    *) echo "check_loopback: unknown option $1 (see the comment at the top of $0)" >&2; exit 2 ;;
  esac
done
command -v ss >/dev/null || { echo "check_loopback: ss (iproute2) is missing: scripts/install_deps.sh" >&2; exit 2; }
setup="$root/catkin_ws/devel/setup.bash"
[ -f "$setup" ] || { echo "check_loopback: $setup is missing: build first (scripts/build.sh)" >&2; exit 2; }

unset ROS_IP ROS_HOSTNAME ROS_MASTER_URI CASSIE_IRL_NETWORK CASSIE_IRL_NETWORK_SET CASSIE_IRL_LOOPBACK_LIB
[ -n "$network" ] && export CASSIE_IRL_NETWORK="$network"
if [ "$ros_ip" = auto ]; then
  ros_ip="$(ip -4 -o addr show scope global 2>/dev/null | awk '{sub("/.*", "", $4); print $4; exit}')"
  [ -n "$ros_ip" ] || { echo "check_loopback: SKIP, no non-loopback IPv4 address on this host"; exit 77; }
fi
[ -n "$ros_ip" ] && export ROS_IP="$ros_ip"
set +u
# shellcheck disable=SC1090
source "$setup"
set -u
echo "check_loopback: after setup.bash ROS_IP=${ROS_IP:-<unset>} ROS_HOSTNAME=${ROS_HOSTNAME:-<unset>}" \
  "ROS_MASTER_URI=${ROS_MASTER_URI:-<unset>} CASSIE_IRL_LOOPBACK_LIB=${CASSIE_IRL_LOOPBACK_LIB:-<unset>}"

# the hook's master host on a free port, so that a roscore already on 11311 is left alone
host="$(/usr/bin/python3 -c 'import sys, urllib.parse as u; print(u.urlparse(sys.argv[1]).hostname or "localhost")' "${ROS_MASTER_URI:-http://localhost:11311}")"
port="$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
export ROS_MASTER_URI="http://$host:$port"
ROS_HOME="$(mktemp -d /tmp/cassie_irl_check_loopback.XXXXXX)"
export ROS_HOME
log="$ROS_HOME/launch.log"

core_pid="" graph_pid=""
cleanup() {
  for pid in $graph_pid $core_pid; do kill -INT -- "-$pid" 2>/dev/null || true; done
  for _ in $(seq 50); do
    alive=0
    for pid in $graph_pid $core_pid; do kill -0 -- "-$pid" 2>/dev/null && alive=1; done
    ((alive)) || break
    sleep 0.1
  done
  for pid in $graph_pid $core_pid; do kill -KILL -- "-$pid" 2>/dev/null || true; done
  rm -rf "$ROS_HOME"
}
trap cleanup EXIT

if ((preload)) && [ -n "${CASSIE_IRL_LOOPBACK_LIB:-}" ]; then
  LD_PRELOAD="$CASSIE_IRL_LOOPBACK_LIB" setsid roscore -p "$port" >>"$log" 2>&1 &
else
  setsid roscore -p "$port" >>"$log" 2>&1 &
fi
core_pid=$!
# rosout registered: the core is up
wait_for() {  # wait_for SECONDS COMMAND...
  local deadline=$((SECONDS + $1)); shift
  until "$@" >/dev/null 2>&1; do
    ((SECONDS < deadline)) || return 1
    sleep 0.5
  done
}
wait_for 30 rosnode info /rosout || { echo "check_loopback: FAIL, roscore did not come up"; tail -20 "$log"; exit 1; }
setsid roslaunch cassie_irl graph.launch respawn:=false realtime_factor:=1 >>"$log" 2>&1 &
graph_pid=$!
wait_for 60 timeout 5 rostopic echo -n 1 /state/step ||
  { echo "check_loopback: FAIL, no state from sim_bridge"; tail -20 "$log"; exit 1; }

# every process of both trees, and the node names of those that are nodes
pids="$(ps -e -o pid=,ppid= | awk -v a="$core_pid" -v b="$graph_pid" '
  { parent[$1] = $2 } END { keep[a] = keep[b] = 1
    for (changed = 1; changed;) { changed = 0; for (p in parent) if (!(p in keep) && (parent[p] in keep)) { keep[p] = 1; changed = 1 } }
    for (p in keep) print p }')"
roles="$(/usr/bin/python3 - <<'EOF'
import rosgraph, xmlrpc.client
m = rosgraph.Master('/check_loopback')
print(m.getPid(), 'master', m.getUri())
for node in ('/rosout', '/sim_bridge', '/policy'):
    uri = m.lookupNode(node)
    print(xmlrpc.client.ServerProxy(uri).getPid('/check_loopback')[2], node, uri)
EOF
)"
echo "$roles" | sed 's/^/check_loopback: pid /'

fail=0 master_open=0 count=0
declare -A seen
while read -r addr users; do
  for pid in $(grep -o 'pid=[0-9]*' <<<"$users" | cut -d= -f2 | sort -u); do
    grep -qx "$pid" <<<"$pids" || continue
    name="$(tr '\0' ' ' <"/proc/$pid/cmdline" 2>/dev/null | cut -c1-60)"
    role="$(awk -v p="$pid" '$1 == p { print $2 }' <<<"$roles")"
    seen[${role:-other}]=$((${seen[${role:-other}]:-0} + 1))
    count=$((count + 1))
    case "$addr" in
      127.*:* | "[::1]:"*) verdict=loopback ;;
      *) verdict=OPEN; fail=1; [ "$role" = master ] && master_open=1 ;;
    esac
    printf 'check_loopback: %-8s %-22s pid %-7s %-11s %s\n' "$verdict" "$addr" "$pid" "${role:--}" "$name"
  done
done < <(ss -ltnpH | awk '{ a = $4; $1 = $2 = $3 = $4 = $5 = ""; print a, $0 }')

# each of the four was seen: the master's port, a node's XML-RPC and TCPROS listeners
for r in master /rosout /sim_bridge /policy; do
  need=2; [ "$r" = master ] && need=1
  if ((${seen[$r]:-0} < need)); then
    echo "check_loopback: FAIL, saw ${seen[$r]:-0} listening socket(s) of $r (expected >= $need)"
    exit 1
  fi
done
if [ "$expect" = closed ]; then
  ((fail)) && { echo "check_loopback: FAIL, $count sockets, some listen beyond loopback"; exit 1; }
  echo "check_loopback: PASS, all $count listening sockets on loopback"
else
  ((master_open)) || { echo "check_loopback: FAIL, the master does not listen on all interfaces"; exit 1; }
  if [ -n "$ros_ip" ]; then
    grep -q " /sim_bridge http://$ros_ip:" <<<"$roles" ||
      { echo "check_loopback: FAIL, sim_bridge does not advertise $ros_ip"; exit 1; }
  fi
  echo "check_loopback: PASS, the graph is open as asked ($count listening sockets)"
fi
