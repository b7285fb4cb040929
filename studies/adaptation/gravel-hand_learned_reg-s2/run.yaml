run: gravel-hand_learned_reg-s2
hash: f8d0ebaeae27e1e2
terrain: gravel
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
seed: 2
samples: 300000
evaluation:
  episodes: 10
  first_map: 0
  extra_terrains:
  - sine
study: studies/adaptation.yaml
train_seconds_this_sitting: 310.9
commands:
- /work/study_bin/train_sac config/adaptation/sac_adaptation.yaml --env-config results/studies/adaptation/gravel-hand_learned_reg-s2/env.yaml
  --seed 2 --steps 300000 --out results/studies/adaptation/gravel-hand_learned_reg-s2
finished: '2026-12-15 05:47:25'
