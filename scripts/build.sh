#!/usr/bin/env bash
# Builds the catkin workspace catkin_ws/, which holds this package as catkin_ws/src/cassie_irl: a
# folder of links to the repository's top-level entries (all but catkin_ws itself), so that the
# package is found once and roslaunch / rosrun / rostest work with the short package form
# (a link back to the repository root would make their file search loop through catkin_ws).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ws="$root/catkin_ws"
pkg="$ws/src/cassie_irl"
mkdir -p "$ws/src"
# an older checkout's link to the root: replace it with the folder of links
if [ -L "$pkg" ]; then rm "$pkg"; fi
mkdir -p "$pkg" "$root/results"
for entry in "$root"/* "$root"/.clang-format; do
  [ -e "$entry" ] || continue
  name="$(basename "$entry")"
  [ "$name" = catkin_ws ] && continue
  ln -sfn "../../../$name" "$pkg/$name"
done
# links to entries that no longer exist
for link in "$pkg"/* "$pkg"/.clang-format; do
  [ -L "$link" ] && [ ! -e "$link" ] && rm "$link"
done
cd "$ws"
# Debian's ROS Python modules live in /usr/bin/python3, not in a pyenv interpreter on PATH
catkin_make -j"${CASSIE_IRL_JOBS:-2}" -DCMAKE_BUILD_TYPE=Release \
  -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 "$@"
