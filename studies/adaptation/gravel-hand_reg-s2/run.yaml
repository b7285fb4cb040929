run: gravel-hand_reg-s2
hash: 9cdcf0d5180d2acc
terrain: gravel
reward: hand_reg
reward_terms:
  hand:
    weight: 1.0
  regulariser:
    weight: 1.0
    form: paper
seed: 2
samples: 300000
evaluation:
  episodes: 10
  first_map: 0
  extra_terrains:
  - sine
study: studies/adaptation.yaml
train_seconds_this_sitting: 2036.3
commands:
- /work/study_bin/train_sac config/adaptation/sac_adaptation.yaml --env-config results/studies/adaptation/gravel-hand_reg-s2/env.yaml
  --seed 2 --steps 300000 --out results/studies/adaptation/gravel-hand_reg-s2
finished: '2026-12-15 03:03:30'
