run: gravel-hand_learned-s1
hash: 8706f172356f76aa
terrain: gravel
reward: hand_learned
reward_terms:
  hand:
    weight: 1.0
  learned:
    weight: 0.02
    file: results/pipeline/small/ipmd/s0/reward_mlp.yaml
seed: 1
samples: 150000
evaluation:
  episodes: 10
  first_map: 0
  extra_terrains:
  - sine
study: results/pipeline/small/adaptation/study.yaml
train_seconds_this_sitting: 378.0
commands:
- /work/pipe_bin/train_sac results/pipeline/small/adaptation/sac_adaptation.yaml --env-config
  results/pipeline/small/adaptation/work/gravel-hand_learned-s1/env.yaml --seed 1
  --steps 150000 --out results/pipeline/small/adaptation/work/gravel-hand_learned-s1
  --no-resume
finished: '2026-12-15 17:11:27'
