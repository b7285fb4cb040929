run: gravel-hand_reg-s3
hash: ec08f891667fc858
terrain: gravel
reward: hand_reg
reward_terms:
  hand:
    weight: 1.0
  regulariser:
    weight: 1.0
    form: paper
seed: 3
samples: 300000
evaluation:
  episodes: 10
  first_map: 0
  extra_terrains:
  - sine
study: studies/adaptation.yaml
train_seconds_this_sitting: 3804.8
commands:
- /work/study_bin/train_sac config/adaptation/sac_adaptation.yaml --env-config results/studies/adaptation/gravel-hand_reg-s3/env.yaml
  --seed 3 --steps 300000 --out results/studies/adaptation/gravel-hand_reg-s3 --no-resume
finished: '2026-12-15 04:19:12'
