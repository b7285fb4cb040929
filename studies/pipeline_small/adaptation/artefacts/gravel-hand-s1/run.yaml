run: gravel-hand-s1
hash: 06e659316bcf6452
terrain: gravel
reward: hand
reward_terms:
  hand:
    weight: 1.0
seed: 1
samples: 150000
evaluation:
  episodes: 10
  first_map: 0
  extra_terrains:
  - sine
study: results/pipeline/small/adaptation/study.yaml
train_seconds_this_sitting: 439.0
commands:
- /work/pipe_bin/train_sac results/pipeline/small/adaptation/sac_adaptation.yaml --env-config
  results/pipeline/small/adaptation/work/gravel-hand-s1/env.yaml --seed 1 --steps
  150000 --out results/pipeline/small/adaptation/work/gravel-hand-s1 --no-resume
finished: '2026-12-15 17:05:03'
