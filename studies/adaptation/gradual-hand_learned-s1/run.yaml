run: gradual-hand_learned-s1
hash: 13f55f6b0e4b5e7f
terrain: gradual
reward: hand_learned
reward_terms:
  hand:
    weight: 1.0
  learned:
    weight: 0.02
    file: config/rewards/reward_mlp.yaml
seed: 1
samples: 300000
evaluation:
  episodes: 10
  first_map: 0
  extra_terrains:
  - sine
study: studies/adaptation.yaml
train_seconds_this_sitting: 1101.3
commands:
- /work/study_bin/train_sac config/adaptation/sac_adaptation.yaml --env-config results/studies/adaptation/gradual-hand_learned-s1/env.yaml
  --seed 1 --steps 300000 --out results/studies/adaptation/gradual-hand_learned-s1
  --no-resume
finished: '2026-12-15 23:11:54'
reevaluations:
- date: '2026-12-24 11:11:35'
  commit: 8d1438b+dirty
  commands:
  - /work/main/catkin_ws/devel/lib/cassie_irl/eval_adaptation studies/adaptation/gradual-hand_learned-s1/policy_mlp.yaml
    --env studies/adaptation/gradual-hand_learned-s1/env.yaml --terrain gradual --episodes
    10 --first-map 0 --out studies/adaptation/gradual-hand_learned-s1/evaluation.yaml
    --trace studies/adaptation/gradual-hand_learned-s1/trace.csv
  - /work/main/catkin_ws/devel/lib/cassie_irl/eval_adaptation studies/adaptation/gradual-hand_learned-s1/policy_mlp.yaml
    --env studies/adaptation/gradual-hand_learned-s1/env.yaml --terrain sine --episodes
    10 --first-map 0 --out studies/adaptation/gradual-hand_learned-s1/eval_sine.yaml
    --trace studies/adaptation/gradual-hand_learned-s1/trace_sine.csv
