#!/usr/bin/env bash
# Runs the benchmarks and keeps their figures as files (bench/bench_record.h: the figures, the
# command, the commit, the machine, the time and the load average before and after), one YAML per
# run in OUT (default docs/bench/, which the report, scripts/make_report.py, reads).
#   scripts/record_benchmarks.sh                   every bench, into docs/bench/
#   scripts/record_benchmarks.sh --only bench_sac  one of them (repeatable)
#   scripts/record_benchmarks.sh --out DIR --quick short runs (a check that each one records)
# Run it on a quiet machine: a training job beside it shows in load_before / load_after, and its
# figures are then not the machine's. bench_graph runs through launch/bench_graph.launch (its own
# roscore on a free loopback port). Exit status: 0 when every chosen bench wrote its file, 1 else.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$root/docs/bench" quick=0 only=()
while (($#)); do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --only) only+=("$2"); shift 2 ;;
    --quick) quick=1; shift ;;
    -h|--help) sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "record_benchmarks: unknown option '$1' (see --help)" >&2; exit 1 ;;
  esac
done
bin="$root/catkin_ws/devel/lib/cassie_irl"
setup="$root/catkin_ws/devel/setup.bash"
[ -f "$setup" ] || { echo "record_benchmarks: $setup is missing: build first (scripts/build.sh)" >&2; exit 1; }
mkdir -p "$out"
out="$(cd "$out" && pwd)"
cd "$root"

# name | command line (the bench's own options; --out is added)
if ((quick)); then
  benches=(
    "bench_sim|$bin/bench_sim --seconds 0.3"
    "bench_env|$bin/bench_env --seconds 0.3"
    "bench_policy|$bin/bench_policy --steps 50 --repeats 5"
    "bench_sac|$bin/bench_sac --updates 8 --rounds 2"
    "bench_attribution|$bin/bench_attribution --seconds 0.3"
    "bench_driver|$bin/bench_driver --seconds 1"
    "bench_graph_tcpros|roslaunch cassie_irl bench_graph.launch transport:=tcpros steps:=300"
  )
else
  benches=(
    "bench_sim|$bin/bench_sim --seconds 3"
    "bench_env|$bin/bench_env --seconds 3"
    "bench_policy|$bin/bench_policy"
    "bench_sac|$bin/bench_sac --updates 400 --rounds 8"
    "bench_attribution|$bin/bench_attribution --seconds 3"
    "bench_driver|$bin/bench_driver --seconds 10"
    "bench_graph_tcpros|roslaunch cassie_irl bench_graph.launch transport:=tcpros"
    "bench_graph_nodelet|roslaunch cassie_irl bench_graph.launch transport:=nodelet"
    "bench_graph_realtime|roslaunch cassie_irl bench_graph.launch mode:=realtime transport:=nodelet"
  )
fi

chosen() {
  ((${#only[@]} == 0)) && return 0
  local o
  for o in "${only[@]}"; do [[ "$1" == "$o" || "$1" == "$o"_* ]] && return 0; done
  return 1
}

failed=()
for entry in "${benches[@]}"; do
  name="${entry%%|*}" cmd="${entry#*|}"
  chosen "$name" || continue
  file="$out/$name.yaml" new="$out/.$name.yaml.new"
  rm -f "$new"
  echo "[record_benchmarks] $name: $cmd"
  if [[ "$cmd" == roslaunch* ]]; then
    # the graph bench: its own master on a free loopback port, the figures through ~out
    (
      # shellcheck source=scripts/own_master.sh
      source "$root/scripts/own_master.sh"
      own_master "$setup" "${TMPDIR:-/tmp}/record_benchmarks_ros"
      # shellcheck disable=SC2086
      timeout 300 $cmd out:="$new" -p "$port"
    ) || true
  else
    # shellcheck disable=SC2086
    timeout 1200 $cmd --out "$new" || true
  fi
  # the previous file is replaced only by a complete new one
  if [ -f "$new" ] && grep -q '^bench_record_v1:' "$new"; then
    # the command as anyone would type it: the file's own name, paths from the package root
    sed -i "s|$out/.$name.yaml.new|$out/$name.yaml|g; s|$root/||g" "$new"
    if [[ "$cmd" == roslaunch* ]]; then  # the node's own argv says nothing of the launch
      sed -i "s|^  command: .*|  command: \"$cmd out:=$out/$name.yaml\"|; s|$root/||g" "$new"
    fi
    mv -f "$new" "$file"
    echo "[record_benchmarks] $name: written $file"
  else
    rm -f "$new"
    echo "[record_benchmarks] $name: FAILED (it wrote no figures; its output is above; $file is unchanged)" >&2
    failed+=("$name")
  fi
done
if ((${#failed[@]})); then
  echo "[record_benchmarks] failed: ${failed[*]}" >&2
  exit 1
fi
echo "[record_benchmarks] every chosen bench recorded into $out"
