#!/usr/bin/env bash
# A sanitizer build of the ROS-free libraries and their gtests, beside the normal build
# (catkin_ws/build_<mode>, catkin_ws/devel_<mode>), and a run of the tests under it.
#
#   scripts/sanitize.sh thread  [GTEST_FILTER]   TSan: the concurrent learner (updates on their own
#                                                thread) and the VecEnv worker threads
#                                                (test_learn, test_core; default filter below)
#   scripts/sanitize.sh address [GTEST_FILTER]   ASan + UBSan: test_core
#
# LibTorch and MuJoCo are Debian's uninstrumented builds: TSan sees the project's own threads and
# locks, not LibTorch's insides (its intra-op threads are off: torch_threads 1). Exit status: 0
# when the tests pass with no sanitizer report, 1 otherwise; reports go to catkin_ws/build_<mode>/
# sanitizer.log.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
mode="${1:-}"
case "$mode" in
  thread)
    flags="-fsanitize=thread"
    targets="test_learn test_core"
    filter="${2:-Sac.LearnsPendulumWithConcurrentUpdates:VecEnv*:*Vec*}"
    export TSAN_OPTIONS="halt_on_error=0 second_deadlock_stack=1 report_signal_unsafe=0 log_path=$root/catkin_ws/build_thread/tsan"
    ;;
  address)
    flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined"
    targets="test_core"
    filter="${2:-*}"
    export ASAN_OPTIONS="detect_leaks=1 log_path=$root/catkin_ws/build_address/asan"
    export UBSAN_OPTIONS="print_stacktrace=1 log_path=$root/catkin_ws/build_address/asan"
    ;;
  *) echo "usage: scripts/sanitize.sh thread|address [GTEST_FILTER]" >&2; exit 1 ;;
esac
[ -d "$root/catkin_ws/src/cassie_irl" ] || "$root/scripts/build.sh"  # the workspace links
ws="$root/catkin_ws"
cd "$ws"
catkin_make --build "build_$mode" -DCATKIN_DEVEL_PREFIX="$ws/devel_$mode" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS="$flags -fno-omit-frame-pointer -g" -DCMAKE_EXE_LINKER_FLAGS="$flags" \
  -DCMAKE_SHARED_LINKER_FLAGS="$flags" -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 \
  -j"${CASSIE_IRL_JOBS:-2}" $targets
rm -f "build_$mode"/tsan.* "build_$mode"/asan.*
status=0
cd "$root"
for t in $targets; do
  bin="$ws/devel_$mode/lib/cassie_irl/$t"
  echo "[sanitize] $mode: $t --gtest_filter=$filter"
  "$bin" --gtest_filter="$filter" || status=1
done
reports=$(cat "$ws/build_$mode"/tsan.* "$ws/build_$mode"/asan.* 2> /dev/null | grep -c "^WARNING: ThreadSanitizer\|^==.*ERROR: AddressSanitizer\|^==.*ERROR: LeakSanitizer\|runtime error" || true)
cat "$ws/build_$mode"/tsan.* "$ws/build_$mode"/asan.* 2> /dev/null > "$ws/build_$mode/sanitizer.log" || true
echo "[sanitize] $mode: $reports report(s); tests $([ $status -eq 0 ] && echo passed || echo FAILED); log $ws/build_$mode/sanitizer.log"
[ "$status" -eq 0 ] && [ "$reports" -eq 0 ]
