run: random-hand-s1
hash: dbfef0e65bdd2c43
terrain: random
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
train_seconds_this_sitting: 6123.4
commands:
- /work/study_bin/train_sac config/adaptation/sac_adaptation.yaml --env-config results/studies/adaptation/random-hand-s1/env.yaml
  --seed 1 --steps 300000 --out results/studies/adaptation/random-hand-s1 --no-resume
finished: '2026-12-15 10:46:24'
