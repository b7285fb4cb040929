#!/usr/bin/env bash
# The zero-shot row of the adaptation table: the shipped flat-ground policies (stage-one expert,
# stage-two IRL agent) evaluated with eval_adaptation on the held-out maps of every terrain
# (10 episodes of 600 steps, evaluation maps 0-9, the study's settings), written to
# studies/zero_shot/<policy>_<terrain>.yaml.
#   scripts/eval_zero_shot.sh [EPISODES]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$root/catkin_ws/devel/lib/cassie_irl"
episodes="${1:-10}"
[ -x "$bin/eval_adaptation" ] || { echo "eval_adaptation not built: run scripts/build.sh first" >&2; exit 1; }
mkdir -p "$root/studies/zero_shot"
for policy in expert irl; do
  file=config/policies/expert_mlp.yaml
  [ "$policy" = irl ] && file=config/policies/irl_policy_mlp.yaml
  for terrain in random gradual gravel sine; do
    "$bin/eval_adaptation" "$file" --env config/adaptation/base.yaml --terrain "$terrain" \
      --episodes "$episodes" --first-map 0 --out "$root/studies/zero_shot/${policy}_${terrain}.yaml" | tail -1
  done
done
