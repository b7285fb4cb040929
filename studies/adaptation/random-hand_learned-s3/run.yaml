run: random-hand_learned-s3
hash: 70ccb9d7d1ae58aa
terrain: random
reward: hand_learned
reward_terms:
  hand:
    weight: 1.0
  learned:
    weight: 0.02
    file: config/rewards/reward_mlp.yaml
seed: 3
samples: 300000
evaluation:
  episodes: 10
  first_map: 0
  extra_terrains:
  - sine
study: studies/adaptation.yaml
train_seconds_this_sitting: 717.3
commands:
- /work/study_bin/train_sac config/adaptation/sac_adaptation.yaml --env-config results/studies/adaptation/random-hand_learned-s3/env.yaml
  --seed 3 --steps 300000 --out results/studies/adaptation/random-hand_learned-s3
finished: '2026-12-15 20:46:30'
reevaluations:
- date: '2026-12-24 11:10:59'
  commit: 8d1438b+dirty
  commands:
  - /work/main/catkin_ws/devel/lib/cassie_irl/eval_adaptation studies/adaptation/random-hand_learned-s3/policy_mlp.yaml
    --env studies/adaptation/random-hand_learned-s3/env.yaml --terrain random --episodes
    10 --first-map 0 --out studies/adaptation/random-hand_learned-s3/evaluation.yaml
    --trace studies/adaptation/random-hand_learned-s3/trace.csv
  - /work/main/catkin_ws/devel/lib/cassie_irl/eval_adaptation studies/adaptation/random-hand_learned-s3/policy_mlp.yaml
    --env studies/adaptation/random-hand_learned-s3/env.yaml --terrain sine --episodes
    10 --first-map 0 --out studies/adaptation/random-hand_learned-s3/eval_sine.yaml
    --trace studies/adaptation/random-hand_learned-s3/trace_sine.csv
