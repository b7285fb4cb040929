#!/usr/bin/env bash
# Fault injection on train_sac (the learner every trainer shares), as an operator would meet the
# faults: SIGKILL at random moments and between the renames of a checkpoint, SIGTERM, a full disk,
# a file-size limit and a read-only output folder. After each fault the run must resume from a
# complete checkpoint, lose at most one checkpoint interval, and log every metrics step once.
#
#   scripts/fault_injection.sh [--bin DIR] [--work DIR] [--kills N] [--seed N]
#
# DIR defaults to catkin_ws/devel/lib/cassie_irl. Needs strace (scripts/install_deps.sh installs it);
# the full-disk and read-only cases need mount (root) and are skipped with a message without it.
# Prints one line per case and a summary; exit status 0 when every case held, 1 otherwise.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$root/catkin_ws/devel/lib/cassie_irl"
work="$(mktemp -d /tmp/cassie_irl_faults.XXXXXX)"
kills=5
seed=$$
while [ $# -gt 0 ]; do
  case "$1" in
    --bin) bin="$2"; shift 2 ;;
    --work) work="$2"; mkdir -p "$work"; shift 2 ;;
    --kills) kills="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) echo "fault_injection.sh: unknown argument '$1' (see --help)" >&2; exit 1 ;;
  esac
done
RANDOM=$seed
py=/usr/bin/python3
failures=0
pass() { echo "[faults] ok    $1"; }
fail() { echo "[faults] FAIL  $1"; failures=$((failures + 1)); }
skip() { echo "[faults] skip  $1"; }
for tool in strace "$bin/train_sac"; do
  command -v "$tool" > /dev/null || { echo "[faults] error: $tool not found (run scripts/install_deps.sh and scripts/build.sh)"; exit 1; }
done

# a pendulum run small enough to checkpoint often: 2000-step checkpoints, 250-step metrics rows
cfg="$work/pendulum.yaml"
cat > "$cfg" <<'EOF'
env: pendulum
num_envs: 1
env_threads: 1
sac: {hidden: [64, 64], batch: 128, torch_threads: 1, seed: 1}
learner: {total_steps: 8000, start_steps: 500, update_after: 500, replay_capacity: 20000, eval_every: 0,
          checkpoint_every: 2000, log_every: 250, seed: 1}
EOF

# check.py DIR TOTAL: every generation's manifest verifies, metrics.csv holds each 250-step row once
# in order up to the last one logged, and (when TOTAL > 0) the run finished at TOTAL
check() {
  "$py" - "$1" "$2" <<'EOF'
import os, sys, zlib, yaml
d, total = sys.argv[1], int(sys.argv[2])
problems = []
gens = sorted(g for g in os.listdir(os.path.join(d, "checkpoints")) if g.isdigit()) if os.path.isdir(os.path.join(d, "checkpoints")) else []
for g in gens:
    gd = os.path.join(d, "checkpoints", g)
    m = yaml.safe_load(open(os.path.join(gd, "MANIFEST.yaml")))
    for name, e in m["files"].items():
        data = open(os.path.join(gd, name), "rb").read()
        if len(data) != e["size"] or (zlib.crc32(data) & 0xFFFFFFFF) != e["crc32"]:
            problems.append("generation %s: %s does not match its manifest" % (g, name))
    if len(m["files"]) < 3:
        problems.append("generation %s lists %d files" % (g, len(m["files"])))
if len(gens) > 2:
    problems.append("%d generations kept (2 expected)" % len(gens))
steps = []
with open(os.path.join(d, "metrics.csv")) as f:
    next(f)
    for line in f:
        steps.append(int(line.split(",")[0]))
want = list(range(250, 250 * len(steps) + 1, 250))
if steps != want:
    problems.append("metrics.csv steps %s... are not each 250-step row once in order" % steps[:12])
if total:
    prov = yaml.safe_load(open(os.path.join(d, "provenance.yaml")))
    if prov["samples"] != total or (steps and steps[-1] != total):
        problems.append("finished at %s samples (metrics %s), expected %d" % (prov["samples"], steps[-1:], total))
if problems:
    print("; ".join(problems))
    sys.exit(1)
EOF
}
newest() { ls "$1/checkpoints" 2> /dev/null | grep -E '^[0-9]+$' | sort | tail -1 | sed 's/^0*//'; }

# 1. SIGKILL at random moments (some land inside a checkpoint write), then resume to the end;
#    checkpoints every 500 steps here (about a second), so that most sittings make one
cfg_often="$work/pendulum_often.yaml"
sed 's/checkpoint_every: 2000/checkpoint_every: 500/' "$cfg" > "$cfg_often"
out="$work/random_kills"
for k in $(seq 1 "$kills"); do
  before=$(newest "$out"); before=${before:-0}
  restart=""
  # a sitting killed before the first checkpoint leaves a run that train_sac refuses to overwrite
  # (tested in case 2): start it over
  [ -d "$out" ] && [ -z "$(newest "$out")" ] && restart="--restart"
  "$bin/train_sac" "$cfg_often" --out "$out" $restart > "$out.log.$k" 2>&1 &
  pid=$!
  sleep "$(awk -v r=$RANDOM 'BEGIN { printf "%.2f", 1.0 + 4.0 * r / 32767 }')"
  kill -KILL $pid 2> /dev/null
  wait $pid 2> /dev/null
  [ -d "$out" ] || continue
  msg=$(check "$out" 0) || { fail "random SIGKILL $k: $msg"; continue; }
  resumed=$(grep -o 'at step [0-9]*' "$out.log.$k" | head -1 | awk '{print $3}')
  if [ -n "$resumed" ] && [ "$resumed" -lt "$before" ]; then fail "random SIGKILL $k resumed at $resumed < $before"; fi
done
restart=""
[ -d "$out" ] && [ -z "$(newest "$out")" ] && restart="--restart"
if "$bin/train_sac" "$cfg_often" --out "$out" $restart > "$out.log.final" 2>&1 && msg=$(check "$out" 8000); then
  pass "$kills random SIGKILLs, then resumed to 8000 samples (from $(grep -ho 'at step [0-9]*' "$out".log.* | awk '{print $3}' | tr '\n' ' ')); every metrics row once, every kept checkpoint complete"
else
  fail "after $kills random SIGKILLs: $(tail -2 "$out.log.final") ${msg:-}"
fi

# 2. SIGKILL at the renames of the first checkpoints (inside and between its files); the next
#    start resumes from a complete generation or, before the first one exists, refuses to overwrite
#    and restarts only with --restart
for when in 1 2 3 4 5 6 8; do
  out="$work/kill_rename_$when"
  strace -f -qq -o /dev/null -e trace=rename,renameat,renameat2 -e inject=rename,renameat,renameat2:signal=KILL:when=$when \
    "$bin/train_sac" "$cfg" --out "$out" --steps 6000 > "$out.log" 2>&1
  if "$bin/train_sac" "$cfg" --out "$out" --steps 6000 > "$out.log2" 2>&1; then
    :
  elif grep -q -- "--restart" "$out.log2" && [ -z "$(newest "$out")" ]; then
    "$bin/train_sac" "$cfg" --out "$out" --steps 6000 --restart > "$out.log2" 2>&1
  fi
  if msg=$(check "$out" 6000); then
    pass "SIGKILL at rename $when, then resumed ($(grep -o 'resumed from [^ ]*' "$out.log2" | sed 's|.*/||' || echo restarted))"
  else
    fail "SIGKILL at rename $when: $msg $(tail -1 "$out.log2")"
  fi
done

# 3. SIGTERM ends the run with a checkpoint of the step it reached, exit status 0
out="$work/sigterm"
"$bin/train_sac" "$cfg" --out "$out" > "$out.log" 2>&1 &
pid=$!
sleep 3
kill -TERM $pid
wait $pid
rc=$?
step=$(newest "$out")
samples=$("$py" -c "import yaml,sys; print(yaml.safe_load(open(sys.argv[1]))['samples'])" "$out/provenance.yaml" 2> /dev/null)
# the final checkpoint is of the step the run reached (a multiple of 2000 only when the signal
# landed in a regular checkpoint) and the run ended early
if [ $rc -eq 0 ] && [ -n "$step" ] && [ "$samples" = "$step" ] && [ "$step" -lt 8000 ] && msg=$(check "$out" 0); then
  pass "SIGTERM: exit 0 with a checkpoint at step $step, the step it reached"
else
  fail "SIGTERM: exit $rc, newest checkpoint ${step:-none} ${msg:-}"
fi

# 4. a file-size limit (ulimit -f): a message naming the file, exit status 1, the previous
#    checkpoint kept and the run resumable
out="$work/ulimit"
"$bin/train_sac" "$cfg" --out "$out" --steps 2000 > "$out.log" 2>&1
(ulimit -f 300; exec "$bin/train_sac" "$cfg" --out "$out" --steps 4000) > "$out.log2" 2>&1
rc=$?
if [ $rc -eq 1 ] && grep -q "File too large" "$out.log2" && grep -q "$out" "$out.log2" && [ "$(newest "$out")" = 2000 ] &&
   "$bin/train_sac" "$cfg" --out "$out" --steps 4000 > "$out.log3" 2>&1 && msg=$(check "$out" 4000); then
  pass "ulimit -f: exit 1 naming the file ($(grep -o "cannot write '[^']*'" "$out.log2" | head -1 | sed "s|$out/||")), checkpoint 2000 kept, resumed to 4000"
else
  fail "ulimit -f: exit $rc: $(tail -1 "$out.log2") ${msg:-}"
fi

# 5. a full disk (a tmpfs too small for two generations) and a read-only folder
mnt="$work/small_disk"
mkdir -p "$mnt"
if mount -t tmpfs -o size=1400k tmpfs "$mnt" 2> /dev/null; then
  out="$mnt/run"
  "$bin/train_sac" "$cfg" --out "$out" --steps 8000 > "$work/disk_full.log" 2>&1
  rc=$?
  kept=$(newest "$out")
  if [ $rc -eq 1 ] && grep -q "No space left on device" "$work/disk_full.log" && [ -n "$kept" ] && msg=$(check "$out" 0); then
    # the operator frees space (moves the run to a bigger disk) and resumes
    cp -a "$out" "$work/disk_full_moved"
    if "$bin/train_sac" "$cfg" --out "$work/disk_full_moved" --steps 8000 > "$work/disk_full.log2" 2>&1 &&
       msg=$(check "$work/disk_full_moved" 8000); then
      pass "disk full: exit 1 ($(grep -o 'error: .*' "$work/disk_full.log" | cut -c1-90)...), checkpoint $kept kept, resumed elsewhere to 8000"
    else
      fail "disk full: the kept checkpoint did not resume: $(tail -1 "$work/disk_full.log2") ${msg:-}"
    fi
  else
    fail "disk full: exit $rc, kept ${kept:-none}: $(tail -1 "$work/disk_full.log") ${msg:-}"
  fi
  umount "$mnt"
  ro="$work/read_only"
  mkdir -p "$ro"
  if mount -t tmpfs -o size=64k,ro tmpfs "$ro" 2> /dev/null; then
    policy="$root/config/policies/expert_mlp.yaml"
    if [ -x "$bin/eval_imitation" ] && [ -f "$policy" ]; then
      "$bin/eval_imitation" "$policy" --episodes 1 --out "$ro/eval.yaml" > "$work/ro.log" 2>&1
      rc=$?
      if [ $rc -eq 1 ] && grep -q "$ro/eval.yaml" "$work/ro.log" && grep -qi "read-only" "$work/ro.log"; then
        pass "read-only folder: eval_imitation --out exits 1 naming the file"
      else
        fail "read-only folder: eval_imitation exit $rc: $(tail -1 "$work/ro.log")"
      fi
    else
      skip "read-only folder: eval_imitation or $policy missing"
    fi
    umount "$ro"
  else
    skip "read-only folder: cannot mount a read-only tmpfs here"
  fi
else
  skip "disk full and read-only folder: cannot mount a tmpfs here (needs root)"
fi

echo "[faults] $failures failure(s); work files in $work"
[ $failures -eq 0 ] || exit 1
rm -rf "$work"
