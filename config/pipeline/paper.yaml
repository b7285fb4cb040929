# Pipeline preset "paper" (scripts/reproduce.py --preset paper): the paper's budget, 5e6 samples
# per training run in every stage, three seeds, the README's evaluation, demonstration and analysis
# settings, and the stage-four comparisons on gravel (r_h, r_h + r_theta, r_h + r_v,
# r_h + r_theta + r_v) with three seeds each, zero-shot on sine.
#
# Estimate from the rates measured on the 2-core VM on 2026-12-15, one trainer on both cores with
# nothing beside it: the expert ~400 samples/s, IPMD ~200, an adaptation run ~210 on one core
# (the study's), so perhaps ~350 on two. That is the expert 3 x 5e6 ~ 10 h, IPMD 3 x 5e6 ~ 21 h,
# adaptation 12 x 5e6 ~ 48-80 h: about 3.3-4.6 days. Run it on a bigger machine: --jobs N trains
# a stage's seeds side by side, and every stage resumes after an interruption.
preset: paper
seeds: [0, 1, 2]
rates: {train_sac: 400, train_ipmd: 200, adaptation: 300}

gait:
  params: config/gait/walk.yaml
  env_config: config/imitation.yaml

expert:
  config: config/sac_imitation.yaml
  samples: 5000000
  learner: {}

expert_eval:
  episodes: 10
  seed: 20000

demos:
  expert_seed: best
  episodes: 10
  episode_steps: 400
  timeout_s: 600

ipmd:
  config: config/ipmd_cassie.yaml
  samples: 5000000
  learner: {}

irl_eval:
  episodes: 10
  seed: 20000

irl_bags:
  episodes: 3
  episode_steps: 400
  timeout_s: 600

analysis:
  epochs: 400
  baseline: mean
  mixer: qmix
  seed: 0

adaptation:
  config: config/adaptation/sac_adaptation.yaml
  env_config: config/adaptation/base.yaml
  samples: 5000000
  reward_seed: best
  learned_weight: 0.02
  runs:
    - {terrain: gravel, reward: hand, seeds: [1, 2, 3]}
    - {terrain: gravel, reward: hand_learned, seeds: [1, 2, 3]}
    - {terrain: gravel, reward: hand_reg, seeds: [1, 2, 3]}
    - {terrain: gravel, reward: hand_learned_reg, seeds: [1, 2, 3]}
  evaluation: {episodes: 10, first_map: 0, extra_terrains: [sine]}
  learner: {}

report: {}
