#!/usr/bin/env bash
# Builds the catkin workspace catkin_ws/ (which holds this package through a symlink).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ws="$root/catkin_ws"
mkdir -p "$ws/src"
[ -e "$ws/src/cassie_irl" ] || ln -s ../.. "$ws/src/cassie_irl"
cd "$ws"
# Debian's ROS Python modules live in /usr/bin/python3, not in a pyenv interpreter on PATH
catkin_make -j"${CASSIE_IRL_JOBS:-2}" -DCMAKE_BUILD_TYPE=Release \
  -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 "$@"
