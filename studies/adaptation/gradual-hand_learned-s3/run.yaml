run: gradual-hand_learned-s3
hash: 2ca62aea72583646
terrain: gradual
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
train_seconds_this_sitting: 690.0
commands:
- /work/study_bin/train_sac config/adaptation/sac_adaptation.yaml --env-config results/studies/adaptation/gradual-hand_learned-s3/env.yaml
  --seed 3 --steps 300000 --out results/studies/adaptation/gradual-hand_learned-s3
  --no-resume
finished: '2026-12-24 09:43:11'
reevaluations:
- date: '2026-12-24 11:11:48'
  commit: 8d1438b+dirty
  commands:
  - /work/main/catkin_ws/devel/lib/cassie_irl/eval_adaptation studies/adaptation/gradual-hand_learned-s3/policy_mlp.yaml
    --env studies/adaptation/gradual-hand_learned-s3/env.yaml --terrain gradual --episodes
    10 --first-map 0 --out studies/adaptation/gradual-hand_learned-s3/evaluation.yaml
    --trace studies/adaptation/gradual-hand_learned-s3/trace.csv
  - /work/main/catkin_ws/devel/lib/cassie_irl/eval_adaptation studies/adaptation/gradual-hand_learned-s3/policy_mlp.yaml
    --env studies/adaptation/gradual-hand_learned-s3/env.yaml --terrain sine --episodes
    10 --first-map 0 --out studies/adaptation/gradual-hand_learned-s3/eval_sine.yaml
    --trace studies/adaptation/gradual-hand_learned-s3/trace_sine.csv
