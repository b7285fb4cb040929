run: gradual-hand-s2
hash: f83151faeaeaff01
terrain: gradual
reward: hand
reward_terms:
  hand:
    weight: 1.0
seed: 2
samples: 300000
evaluation:
  episodes: 10
  first_map: 0
  extra_terrains:
  - sine
study: studies/adaptation.yaml
train_seconds_this_sitting: 1253.9
commands:
- /work/study_bin/train_sac config/adaptation/sac_adaptation.yaml --env-config results/studies/adaptation/gradual-hand-s2/env.yaml
  --seed 2 --steps 300000 --out results/studies/adaptation/gradual-hand-s2 --no-resume
finished: '2026-12-15 22:37:39'
reevaluations:
- date: '2026-12-24 11:11:20'
  commit: 8d1438b+dirty
  commands:
  - /work/main/catkin_ws/devel/lib/cassie_irl/eval_adaptation studies/adaptation/gradual-hand-s2/policy_mlp.yaml
    --env studies/adaptation/gradual-hand-s2/env.yaml --terrain gradual --episodes
    10 --first-map 0 --out studies/adaptation/gradual-hand-s2/evaluation.yaml --trace
    studies/adaptation/gradual-hand-s2/trace.csv
  - /work/main/catkin_ws/devel/lib/cassie_irl/eval_adaptation studies/adaptation/gradual-hand-s2/policy_mlp.yaml
    --env studies/adaptation/gradual-hand-s2/env.yaml --terrain sine --episodes 10
    --first-map 0 --out studies/adaptation/gradual-hand-s2/eval_sine.yaml --trace
    studies/adaptation/gradual-hand-s2/trace_sine.csv
