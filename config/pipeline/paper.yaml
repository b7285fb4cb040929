# Pipeline preset "paper" (scripts/reproduce.py --preset paper): the paper's budget, 5e6 samples
# per training run in every stage, three seeds, the README's evaluation, demonstration and analysis
# settings, and the stage-four comparisons on gravel (r_h, r_h + r_theta, r_h + r_v,
# r_h + r_theta + r_v) with three seeds each, zero-shot on sine.
#
# Estimate at the README's measured rates on the 2-core VM (107 / 167 / 136 samples/s for the
# expert / IPMD / adaptation runs): expert 3 x 5e6 ~ 39 h, ipmd 3 x 5e6 ~ 25 h, adaptation
# 12 x 5e6 ~ 123 h: about 8 days (about 12 days at the 85 / 80 samples/s measured with another job
# on the second core); run it on a bigger machine (the runs of a stage are sequential,
# one trainer at a time; every stage resumes after an interruption).
preset: paper
seeds: [0, 1, 2]
rates: {train_sac: 107, train_ipmd: 167, adaptation: 136}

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
