#!/usr/bin/env bash
# Fuzzes every reader of outside data (fuzz/: one libFuzzer harness per reader, ASan + UBSan):
# builds the harnesses with clang into fuzz/build, runs each for N seconds on its seed corpus
# (fuzz/corpus/<harness>, read-only; what the run adds goes to fuzz/build/corpus/<harness>) and
# prints a table of executions and findings. A finding (crash, sanitizer report, undocumented
# exception, hang, leak, out-of-memory) is kept under fuzz/findings/<harness>/; exit 1 on any.
#
#   ./scripts/fuzz.sh [--seconds N] [--jobs J] [--only HARNESS]...
#
# The ROS harnesses need the message headers of a catkin build (./scripts/build.sh); without them
# they are skipped with a warning. Reproduce a finding: fuzz/build/fuzz_<harness> FILE
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds=60
jobs=2
only=()
while (($#)); do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --only) only+=("$2"); shift 2 ;;
    -h|--help) sed -n 2,11p "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "fuzz.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
  esac
done

if ! command -v clang++-14 >/dev/null || ! ls /usr/lib/llvm-14/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  "$root/scripts/install_deps.sh"
fi

# ---- build (the catkin builds' lock: one build at a time on a shared machine)
build="$root/fuzz/build"
mkdir -p "$build"
lock=(flock /tmp/cassie_build.lock)
command -v flock >/dev/null || lock=()
t0=$(date +%s)
if [ ! -f "$build/CMakeCache.txt" ]; then
  "${lock[@]}" cmake -S "$root/fuzz" -B "$build" -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE= >"$build/cmake.log" 2>&1 ||
    { cat "$build/cmake.log"; exit 1; }
else
  "${lock[@]}" cmake "$build" >"$build/cmake.log" 2>&1 || { cat "$build/cmake.log"; exit 1; }
fi
grep -A2 "CMake Warning" "$build/cmake.log" || true
"${lock[@]}" make -C "$build" -j"$jobs" >"$build/build.log" 2>&1 || { tail -40 "$build/build.log"; exit 1; }
echo "[fuzz] built the harnesses in $(($(date +%s) - t0)) s ($build)"

# ---- seeds that the project's own writers make (replay files, a checkpoint manifest, a bag)
corpus="$root/fuzz/corpus"
if [ -z "$(ls -A "$corpus/replay_file" 2>/dev/null)" ] || [ -z "$(ls -A "$corpus/checkpoint_manifest" 2>/dev/null)" ]; then
  "$build/make_seeds" "$corpus"
fi
if [ -x "$build/fuzz_demonstration_bag" ] && [ -z "$(ls -A "$corpus/demonstration_bag" 2>/dev/null)" ]; then
  mkdir -p "$corpus/demonstration_bag"
  CASSIE_IRL_FUZZ_WRITE_BAG="$build/seed.bag" "$build/fuzz_demonstration_bag" >/dev/null 2>&1
  # odd first byte: the rest is the bag file itself; even: a bag the harness writes from the rest
  { printf '\001'; cat "$build/seed.bag"; } >"$corpus/demonstration_bag/episode_4_states.bag.bin"
  CASSIE_IRL_FUZZ_BAG_LZ4=1 CASSIE_IRL_FUZZ_WRITE_BAG="$build/seed_lz4.bag" "$build/fuzz_demonstration_bag" >/dev/null 2>&1
  { printf '\001'; cat "$build/seed_lz4.bag"; } >"$corpus/demonstration_bag/episode_4_states_lz4.bag.bin"
  { printf '\000'; head -c 2048 /dev/zero | tr '\0' '\200'; } >"$corpus/demonstration_bag/written_ordinary.bin"
fi

# ---- run each harness
# 2 GB each. (The bag harness once needed 4: rosbag_storage allocates a record header's stated
# length before reading it; the bag check, ros/bag_structure.h, now refuses a length past the
# file's end first, and a chunk that says it holds more than 256 MiB.)
mem_limit() { echo 2048; }
max_len() {
  case "$1" in
    policy_mlp|reward_mlp|trajectory|network_weights) echo 16384 ;;
    replay_file) echo 16384 ;;
    # the seed bag (4 states, 3 targets) is 21.7 KB: a shorter limit cuts its index off
    demonstration_bag) echo 32768 ;;
    *) echo 4096 ;;
  esac
}
mapfile -t harnesses < <(sed 's/^fuzz_//' "$build/harnesses.txt")
if ((${#only[@]})); then harnesses=("${only[@]}"); fi
findings_total=0
rows=()
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
for h in "${harnesses[@]}"; do
  bin="$build/fuzz_$h"
  [ -x "$bin" ] || { echo "fuzz.sh: no harness $bin" >&2; exit 2; }
  work="$build/corpus/$h"
  out="$root/fuzz/findings/$h"
  mkdir -p "$work" "$out" "$corpus/$h"
  # the inputs of fixed findings (test/data/fuzz_findings/<harness>_*.bin) start every run too
  for f in "$root"/test/data/fuzz_findings/"$h"_*.bin; do
    [ -e "$f" ] && cp "$f" "$work/"
  done
  log="$build/$h.log"
  echo "[fuzz] $h: ${seconds} s"
  touch "$log.start"
  set +e
  (cd "$build" && "$bin" "$work" "$corpus/$h" -max_total_time="$seconds" -max_len="$(max_len "$h")" -timeout=10 \
    -rss_limit_mb="$(mem_limit "$h")" -malloc_limit_mb="$(mem_limit "$h")" -print_final_stats=1 -artifact_prefix="$out/" >"$log" 2>&1)
  rc=$?
  set -e
  execs=$(grep -m1 'stat::number_of_executed_units' "$log" | awk '{print $2}')
  rate=$(grep -m1 'stat::average_exec_per_sec' "$log" | awk '{print $2}')
  size=$(find "$work" "$corpus/$h" -type f | wc -l)
  found=$(find "$out" -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' -o -name 'slow-unit-*' \) -newer "$log.start" 2>/dev/null | wc -l)
  if ((rc != 0)) && ((found == 0)); then found=1; fi
  if ((found)); then
    findings_total=$((findings_total + found))
    echo "[fuzz] $h: FINDING (exit $rc); the input is in $out, the report in $log:"
    grep -E -m5 'ERROR|FINDING|runtime error|SUMMARY' "$log" || tail -20 "$log"
  fi
  rows+=("$(printf '%-22s %12s %9s %8s %9s' "$h" "${execs:-?}" "${rate:-?}" "$size" "$found")")
done
echo
printf '%-22s %12s %9s %8s %9s\n' harness executions exec/s corpus findings
printf '%s\n' "${rows[@]}"
if ((findings_total)); then
  echo "[fuzz] $findings_total finding(s); inputs under $root/fuzz/findings/"
  exit 1
fi
echo "[fuzz] no findings"
