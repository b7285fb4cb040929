run: mixed-hand-s2
hash: 1d0a5fa593eea4ec
terrain: mixed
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
train_seconds_this_sitting: 873.7
commands:
- /work/study_bin/train_sac config/adaptation/sac_adaptation.yaml --env-config results/studies/adaptation/mixed-hand-s2/env.yaml
  --seed 2 --steps 300000 --out results/studies/adaptation/mixed-hand-s2 --no-resume
finished: '2026-12-24 10:11:43'
reevaluations:
- date: '2026-12-24 11:11:59'
  commit: 8d1438b+dirty
  commands:
  - /work/main/catkin_ws/devel/lib/cassie_irl/eval_adaptation studies/adaptation/mixed-hand-s2/policy_mlp.yaml
    --env studies/adaptation/mixed-hand-s2/env.yaml --terrain sine --episodes 10 --first-map
    0 --out studies/adaptation/mixed-hand-s2/evaluation.yaml --trace studies/adaptation/mixed-hand-s2/trace.csv
  - /work/main/catkin_ws/devel/lib/cassie_irl/eval_adaptation studies/adaptation/mixed-hand-s2/policy_mlp.yaml
    --env studies/adaptation/mixed-hand-s2/env.yaml --terrain sine --episodes 10 --first-map
    0 --out studies/adaptation/mixed-hand-s2/eval_sine.yaml --trace studies/adaptation/mixed-hand-s2/trace_sine.csv
