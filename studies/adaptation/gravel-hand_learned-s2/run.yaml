run: gravel-hand_learned-s2
hash: 29c4479f201b3824
terrain: gravel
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
train_seconds_this_sitting: 1025.1
commands:
- /work/study_bin/train_sac config/adaptation/sac_adaptation.yaml --env-config results/studies/adaptation/gravel-hand_learned-s2/env.yaml
  --seed 2 --steps 300000 --out results/studies/adaptation/gravel-hand_learned-s2
finished: '2026-12-14 23:33:14'
reevaluations:
- date: '2026-12-24 11:08:14'
  commit: 8d1438b+dirty
  commands:
  - /work/main/catkin_ws/devel/lib/cassie_irl/eval_adaptation studies/adaptation/gravel-hand_learned-s2/policy_mlp.yaml
    --env studies/adaptation/gravel-hand_learned-s2/env.yaml --terrain gravel --episodes
    10 --first-map 0 --out studies/adaptation/gravel-hand_learned-s2/evaluation.yaml
    --trace studies/adaptation/gravel-hand_learned-s2/trace.csv
  - /work/main/catkin_ws/devel/lib/cassie_irl/eval_adaptation studies/adaptation/gravel-hand_learned-s2/policy_mlp.yaml
    --env studies/adaptation/gravel-hand_learned-s2/env.yaml --terrain sine --episodes
    10 --first-map 0 --out studies/adaptation/gravel-hand_learned-s2/eval_sine.yaml
    --trace studies/adaptation/gravel-hand_learned-s2/trace_sine.csv
