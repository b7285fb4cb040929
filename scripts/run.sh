#!/usr/bin/env bash
# The main job: installs what is missing (Debian packages), builds, and runs.
# For now: Cassie on the gantry under standing PD targets, released on the default terrain;
# prints a summary and writes results/run-<time>/ (summary.yaml, trace.csv).
# Extra arguments go to cassie_run, e.g.  scripts/run.sh --terrain gravel --seed 3
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_deps.sh"
"$root/scripts/build.sh" > "$root/catkin_ws/build.log" 2>&1 || { tail -40 "$root/catkin_ws/build.log"; exit 1; }
exec "$root/catkin_ws/devel/lib/cassie_irl/cassie_run" "$root/config/cassie_run.yaml" "$@"
