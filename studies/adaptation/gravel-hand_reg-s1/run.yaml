run: gravel-hand_reg-s1
hash: c2dbd2e7eb0e4bde
terrain: gravel
reward: hand_reg
reward_terms:
  hand:
    weight: 1.0
  regulariser:
    weight: 1.0
    form: paper
seed: 1
samples: 300000
evaluation:
  episodes: 10
  first_map: 0
  extra_terrains:
  - sine
study: studies/adaptation.yaml
train_seconds_this_sitting: 2596.9
commands:
- /work/study_bin/train_sac config/adaptation/sac_adaptation.yaml --env-config results/studies/adaptation/gravel-hand_reg-s1/env.yaml
  --seed 1 --steps 300000 --out results/studies/adaptation/gravel-hand_reg-s1
finished: '2026-12-15 02:08:09'
reevaluations:
- date: '2026-12-24 11:08:48'
  commit: 8d1438b+dirty
  commands:
  - /work/main/catkin_ws/devel/lib/cassie_irl/eval_adaptation studies/adaptation/gravel-hand_reg-s1/policy_mlp.yaml
    --env studies/adaptation/gravel-hand_reg-s1/env.yaml --terrain gravel --episodes
    10 --first-map 0 --out studies/adaptation/gravel-hand_reg-s1/evaluation.yaml --trace
    studies/adaptation/gravel-hand_reg-s1/trace.csv
  - /work/main/catkin_ws/devel/lib/cassie_irl/eval_adaptation studies/adaptation/gravel-hand_reg-s1/policy_mlp.yaml
    --env studies/adaptation/gravel-hand_reg-s1/env.yaml --terrain sine --episodes
    10 --first-map 0 --out studies/adaptation/gravel-hand_reg-s1/eval_sine.yaml --trace
    studies/adaptation/gravel-hand_reg-s1/trace_sine.csv
