#!/usr/bin/env bash
# The soak (issue 15): the realtime graph of launch/soak.launch - sim_bridge at 2 kHz, the policy
# node with the shipped expert, reward_net, feature_attribution and a bag recording - left running
# for --seconds, sampled by scripts/soak_monitor.py: each node's resident memory and CPU, the
# streams' rates, sim_bridge's figures; then scripts/soak_bag_check.py counts the unanswered states
# again from the bag. Writes OUT/soak.csv, OUT/summary.yaml (bag_check: the bag's count), OUT/soak.png.
#   scripts/soak.sh --seconds 3600                 the README's hour
#   scripts/soak.sh --seconds 120 --out DIR        the suite's two minutes (test_soak)
#   scripts/soak.sh --seconds 3600 --fifo          the policy node and sim_bridge's target intake under
#                                                  SCHED_FIFO too (policy 70, intake 60; the loop is at 80)
# feature_attribution needs a value decomposition of r_theta: the script fits one first (a short
# lockstep recording of the expert at realtime pace - faster, rosbag drops states -, analyse_reward)
# into OUT/fit/ unless it is there. Its own
# roscore on a free port, on loopback; everything it starts is stopped on exit.
# Exit status: 0 when the run completed (the verdict is the summary's), 1 on a failure to run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds=3600 out="$root/results/soak" fit_seconds=25 fifo=()
while (($#)); do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --fit-seconds) fit_seconds="$2"; shift 2 ;;
    --fifo) fifo=(policy_priority:=70 io_priority:=60); shift ;;
    *) echo "soak: unknown option $1 (see the comment at the top of $0)" >&2; exit 2 ;;
  esac
done
setup="$root/catkin_ws/devel/setup.bash"
[ -f "$setup" ] || { echo "soak: $setup is missing: build first (scripts/build.sh)" >&2; exit 1; }
mkdir -p "$out/fit"
out="$(cd "$out" && pwd)"
# shellcheck source=scripts/own_master.sh
source "$root/scripts/own_master.sh"
own_master "$setup" "$out/ros_home"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null || true; done
  sleep 3
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null || true; done
}
trap cleanup EXIT
roscore -p "$port" > "$out/roscore.log" 2>&1 &
pids+=($!)
for _ in $(seq 100); do rosnode list > /dev/null 2>&1 && break; sleep 0.2; done
rosnode list > /dev/null 2>&1 || { echo "soak: roscore did not start (see $out/roscore.log)" >&2; exit 1; }

lib="$root/catkin_ws/devel/lib/cassie_irl"
if [ ! -f "$out/fit/vdn.pt" ]; then
  echo "[soak] fitting feature_attribution's model: ${fit_seconds} s of the expert (lockstep at realtime pace), then analyse_reward"
  rm -f "$out/fit/fit.bag"
  roslaunch cassie_irl walk.launch realtime_factor:=1 episode_steps:=300 bag:="$out/fit/fit.bag" \
    > "$out/fit/record.log" 2>&1 &
  rec=$!
  sleep "$fit_seconds"
  kill -INT "$rec"
  wait "$rec" || true
  "$lib/analyse_reward" "$out/fit/fit.bag" --reward "$root/config/rewards/reward_mlp.yaml" --out "$out/fit" \
    > "$out/fit/analyse_reward.log" 2>&1 || { echo "soak: analyse_reward failed (see $out/fit/analyse_reward.log)" >&2; exit 1; }
fi

echo "[soak] the graph for ${seconds} s (log: $out/graph.log)"
rm -f "$out/soak.bag" "$out/soak.bag.active"
roslaunch cassie_irl soak.launch vdn_file:="$out/fit/vdn.pt" bag:="$out/soak.bag" "${fifo[@]}" > "$out/graph.log" 2>&1 &
graph=$!
pids+=("$graph")
# the graph up: a state and an attribution stream
for _ in $(seq 150); do
  rostopic list 2>/dev/null | grep -q /cassie/feature_attribution/attribution && break
  sleep 0.2
done
sleep 5
/usr/bin/python3 "$root/scripts/soak_monitor.py" --seconds "$seconds" --out "$out" --bag "$out/soak.bag" ${fifo[0]:+--fifo} \
  --period "$([ "${seconds%.*}" -ge 600 ] && echo 10 || echo 5)"
# the graph stopped (the recorder closes the bag), then the bag's own count of unanswered states
kill -INT "$graph" 2>/dev/null || true
for _ in $(seq 150); do kill -0 "$graph" 2>/dev/null || break; sleep 0.2; done
/usr/bin/python3 "$root/scripts/soak_bag_check.py" "$out/soak.bag" --summary "$out/summary.yaml"
