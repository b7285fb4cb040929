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
