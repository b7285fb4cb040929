run: gravel-hand-s1
hash: 1dc96c3410f1b2ac
terrain: gravel
reward: hand
reward_terms:
  hand:
    weight: 1.0
seed: 1
samples: 300000
evaluation:
  episodes: 10
  first_map: 0
  extra_terrains:
  - sine
study: studies/adaptation.yaml
train_seconds_this_sitting: 2237.3
commands:
- /work/study_bin/train_sac config/adaptation/sac_adaptation.yaml --env-config results/studies/adaptation/gravel-hand-s1/env.yaml
  --seed 1 --steps 300000 --out results/studies/adaptation/gravel-hand-s1
finished: '2026-12-14 21:49:28'
