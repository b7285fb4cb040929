run: mixed-hand-s3
hash: 18c0ffd7eb2a4021
terrain: mixed
reward: hand
reward_terms:
  hand:
    weight: 1.0
seed: 3
samples: 300000
evaluation:
  episodes: 10
  first_map: 0
  extra_terrains:
  - sine
study: studies/adaptation.yaml
train_seconds_this_sitting: 1300.1
commands:
- /work/study_bin/train_sac config/adaptation/sac_adaptation.yaml --env-config results/studies/adaptation/mixed-hand-s3/env.yaml
  --seed 3 --steps 300000 --out results/studies/adaptation/mixed-hand-s3
finished: '2026-12-24 11:06:06'
reevaluations:
- date: '2026-12-24 11:12:05'
  commit: 8d1438b+dirty
  commands:
  - /work/main/catkin_ws/devel/lib/cassie_irl/eval_adaptation studies/adaptation/mixed-hand-s3/policy_mlp.yaml
    --env studies/adaptation/mixed-hand-s3/env.yaml --terrain sine --episodes 10 --first-map
    0 --out studies/adaptation/mixed-hand-s3/evaluation.yaml --trace studies/adaptation/mixed-hand-s3/trace.csv
  - /work/main/catkin_ws/devel/lib/cassie_irl/eval_adaptation studies/adaptation/mixed-hand-s3/policy_mlp.yaml
    --env studies/adaptation/mixed-hand-s3/env.yaml --terrain sine --episodes 10 --first-map
    0 --out studies/adaptation/mixed-hand-s3/eval_sine.yaml --trace studies/adaptation/mixed-hand-s3/trace_sine.csv
