run: random-hand-s3
hash: 33e399b71320f1b5
terrain: random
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
train_seconds_this_sitting: 7420.9
commands:
- /work/study_bin/train_sac config/adaptation/sac_adaptation.yaml --env-config results/studies/adaptation/random-hand-s3/env.yaml
  --seed 3 --steps 300000 --out results/studies/adaptation/random-hand-s3 --no-resume
finished: '2026-12-15 13:53:33'
reevaluations:
- date: '2026-12-24 11:10:42'
  commit: 8d1438b+dirty
  commands:
  - /work/main/catkin_ws/devel/lib/cassie_irl/eval_adaptation studies/adaptation/random-hand-s3/policy_mlp.yaml
    --env studies/adaptation/random-hand-s3/env.yaml --terrain random --episodes 10
    --first-map 0 --out studies/adaptation/random-hand-s3/evaluation.yaml --trace
    studies/adaptation/random-hand-s3/trace.csv
  - /work/main/catkin_ws/devel/lib/cassie_irl/eval_adaptation studies/adaptation/random-hand-s3/policy_mlp.yaml
    --env studies/adaptation/random-hand-s3/env.yaml --terrain sine --episodes 10
    --first-map 0 --out studies/adaptation/random-hand-s3/eval_sine.yaml --trace studies/adaptation/random-hand-s3/trace_sine.csv
