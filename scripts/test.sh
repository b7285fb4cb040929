#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, runs every gtest (and, as they come,
# rostests) through catkin, and exits non-zero when any test fails.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_deps.sh"
"$root/scripts/build.sh"
cd "$root/catkin_ws"
# the workspace's environment, as a user's shell has it: the graph on loopback (env-hooks/; an
# exported CASSIE_IRL_NETWORK=open or ROS_IP is kept)
set +u
source devel/setup.bash
set -u
export ROS_HOME="$root/catkin_ws/build/ros_home"
mkdir -p "$ROS_HOME"
rm -rf build/test_results
# the test binaries on every core; then the tests one at a time: several are realtime loops (the
# UDP driver at 2 kHz, tf against the simulator, a lockstep graph bit for bit) that fail when two
# heavy tests share the two cores of a small machine. run_tests exits 0 even when a test fails;
# catkin_test_results gives the verdict
catkin_make tests -j"${CASSIE_IRL_JOBS:-2}" -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3
catkin_make run_tests -j1 -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3
rc=0
catkin_test_results build/test_results --verbose || rc=$?
# the whole pipeline at the smoke budget, end to end (scripts/reproduce.py: a second run skips
# every stage, a changed setting re-runs only its stage and those after it, a killed run resumes)
/usr/bin/python3 "$root/test/pipeline/test_reproduce.py" || rc=1
# the report from the artefacts alone, rendered in headless Chromium (scripts/make_report.py)
/usr/bin/python3 "$root/test/report/test_report.py" || rc=1
exit $rc
