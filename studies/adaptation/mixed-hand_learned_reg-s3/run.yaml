run: mixed-hand_learned_reg-s3
hash: ee169537fc765344
terrain: mixed
reward: hand_learned_reg
reward_terms:
  hand:
    weight: 1.0
  learned:
    weight: 0.02
    file: config/rewards/reward_mlp.yaml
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
train_seconds_this_sitting: 1529.7
commands:
- /work/study_bin/train_sac config/adaptation/sac_adaptation.yaml --env-config results/studies/adaptation/mixed-hand_learned_reg-s3/env.yaml
  --seed 3 --steps 300000 --out results/studies/adaptation/mixed-hand_learned_reg-s3
  --no-resume
finished: '2026-12-24 12:24:09'
