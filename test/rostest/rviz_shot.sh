#!/usr/bin/env bash
# Run inside xvfb-run: starts rviz with a config, waits, takes a screenshot of the root window.
#   rviz_shot.sh CONFIG OUT.png SETTLE_SECONDS
set -u
config="$1"; out="$2"; settle="$3"
rviz -d "$config" __name:=rviz_screenshot >"${out%.png}.rviz.log" 2>&1 &
pid=$!
sleep "$settle"
import -window root "$out"
rc=$?
kill "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
exit $rc
