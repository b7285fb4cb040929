run: gradual-hand_learned-s2
hash: b58e587156ce3455
terrain: gradual
reward: hand_learned
reward_terms:
  hand:
    weight: 1.0
  learned:
    weight: 0.02
    file: config/rewards/reward_mlp.yaml
seed: 2
samples: 300000
evaluation:
  episodes: 10
  first_map: 0
  extra_terrains:
  - sine
study: studies/adaptation.yaml
train_seconds_this_sitting: 471.4
commands:
- /work/study_bin/train_sac config/adaptation/sac_adaptation.yaml --env-config results/studies/adaptation/gradual-hand_learned-s2/env.yaml
  --seed 2 --steps 300000 --out results/studies/adaptation/gradual-hand_learned-s2
finished: '2026-12-24 09:31:36'
reevaluations:
- date: '2026-12-24 11:11:42'
  commit: 8d1438b+dirty
  commands:
  - /work/main/catkin_ws/devel/lib/cassie_irl/eval_adaptation studies/adaptation/gradual-hand_learned-s2/policy_mlp.yaml
    --env studies/adaptation/gradual-hand_learned-s2/env.yaml --terrain gradual --episodes
    10 --first-map 0 --out studies/adaptation/gradual-hand_learned-s2/evaluation.yaml
    --trace studies/adaptation/gradual-hand_learned-s2/trace.csv
  - /work/main/catkin_ws/devel/lib/cassie_irl/eval_adaptation studies/adaptation/gradual-hand_learned-s2/policy_mlp.yaml
    --env studies/adaptation/gradual-hand_learned-s2/env.yaml --terrain sine --episodes
    10 --first-map 0 --out studies/adaptation/gradual-hand_learned-s2/eval_sine.yaml
    --trace studies/adaptation/gradual-hand_learned-s2/trace_sine.csv
