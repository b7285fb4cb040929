#!/usr/bin/env bash
# Issue 16, deliverable 4: the stage-one expert at sac.batch 256 against 512, samples and wall time
# to the expert bar. Trains config/sac_imitation.yaml with the batch given (sac_imitation_bB.yaml)
# to 200k samples, then in 20k steps (each a resume of the same run) until eval_imitation says the
# bar is met or UPTO samples are reached; every evaluation is kept as eval_<samples>.yaml.
#   studies/batch_size/run.sh BATCH CPU [UPTO]     (from the package root, after the build)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
batch=$1 cpu=$2 upto=${3:-400000}
bin=catkin_ws/devel/lib/cassie_irl
out=results/batch_size/b$batch
export MALLOC_MMAP_THRESHOLD_=268435456  # as train_sac's own runs: big blocks stay mapped
for steps in $(seq 200000 20000 "$upto"); do
  taskset -c "$cpu" "$bin/train_sac" "studies/batch_size/sac_imitation_b$batch.yaml" --steps "$steps"
  # exit status 2: the bar is missed (the YAML says by how much)
  taskset -c "$cpu" "$bin/eval_imitation" "$out/policy_mlp.yaml" --out "$out/eval_$steps.yaml" || [ $? -eq 2 ]
  if grep -q "meets_bar: true" "$out/eval_$steps.yaml"; then
    echo "[batch_size] batch $batch meets the expert bar at $steps samples"
    exit 0
  fi
done
echo "[batch_size] batch $batch did not meet the expert bar by $upto samples"
