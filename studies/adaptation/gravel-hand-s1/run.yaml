run: gravel-hand-s1
hash: 1dc96c3410f1b2ac
terrain: gravel
reward: hand
reward_terms:
  hand:
    weight: 1.0
seed: 1
samples: 300000
evaluation:
  episodes: 10
  first_map: 0
  extra_terrains:
  - sine
study: studies/adaptation.yaml
train_seconds_this_sitting: 2237.3
commands:
- /work/study_bin/train_sac config/adaptation/sac_adaptation.yaml --env-config results/studies/adaptation/gravel-hand-s1/env.yaml
  --seed 1 --steps 300000 --out results/studies/adaptation/gravel-hand-s1
finished: '2026-12-14 21:49:28'
reevaluations:
- date: '2026-12-24 11:07:38'
  commit: 8d1438b+dirty
  commands:
  - /work/main/catkin_ws/devel/lib/cassie_irl/eval_adaptation studies/adaptation/gravel-hand-s1/policy_mlp.yaml
    --env studies/adaptation/gravel-hand-s1/env.yaml --terrain gravel --episodes 10
    --first-map 0 --out studies/adaptation/gravel-hand-s1/evaluation.yaml --trace
    studies/adaptation/gravel-hand-s1/trace.csv
  - /work/main/catkin_ws/devel/lib/cassie_irl/eval_adaptation studies/adaptation/gravel-hand-s1/policy_mlp.yaml
    --env studies/adaptation/gravel-hand-s1/env.yaml --terrain sine --episodes 10
    --first-map 0 --out studies/adaptation/gravel-hand-s1/eval_sine.yaml --trace studies/adaptation/gravel-hand-s1/trace_sine.csv
