# Pipeline preset "small" (scripts/reproduce.py --preset small): what the 2-core VM finishes in a
# few hours with results that mean something: the budgets at which the shipped agents first met
# their bars (the expert at 200k samples, the IRL agent walking 10/10 episodes from ~300k; README
# "Status"), three seeds each, the README's evaluation, demonstration and analysis settings, and
# two stage-four runs (r_h and r_h + 0.02 r_theta on gravel) at half the study's 300k budget.
#
# Estimate (README's measured rates on this VM, 2 cores: the expert 200k in 31 min = 107 samples/s,
# IPMD 440k in 44 min = 167 samples/s, the study's gravel runs 300k in ~37 min = 136 samples/s):
#   expert 3 x 200k ~ 93 min, ipmd 3 x 300k ~ 90 min, adaptation 2 x 150k ~ 37 min,
#   evaluations, graph recordings (10 x 400 and 3 x 3 x 400 steps), 3 analyses of 400 epochs and
#   the report ~ 10-15 min: about 3 h 50 min in all. Measured 2026-12-15 with a training job on
#   the other core (20k-sample runs of the shipped configs): train_sac 85 and train_ipmd 80
#   samples/s once the updates run, which makes it about 6 h 20 min.
preset: small
seeds: [0, 1, 2]
rates: {train_sac: 107, train_ipmd: 167, adaptation: 136}   # samples/s, the first ETA before a rate is seen

gait:
  params: config/gait/walk.yaml
  env_config: config/imitation.yaml

expert:
  config: config/sac_imitation.yaml
  samples: 250000                     # per seed; the shipped expert met the bar at 200k (batch 512),
                                      # the batch-256 config at 220k (studies/batch_size/)
  learner: {}                         # the config's: checkpoints every 50k, evaluations every 20k

expert_eval:
  episodes: 10
  seed: 20000

demos:
  expert_seed: best                   # the seed with the highest per-step r_I among those meeting the bar
  episodes: 10                        # the README's demonstrations: 10 episodes of 400 steps
  episode_steps: 400
  timeout_s: 600

ipmd:
  config: config/ipmd_cassie.yaml
  samples: 300000                     # per seed; the shipped IRL agent walked from ~300k
  learner: {}

irl_eval:
  episodes: 10
  seed: 20000

irl_bags:
  episodes: 3                         # the README's analysis bag: 3 episodes of the IRL agent
  episode_steps: 400
  timeout_s: 600

analysis:
  epochs: 400                         # the README's analysis
  baseline: mean
  mixer: qmix
  seed: 0

adaptation:
  config: config/adaptation/sac_adaptation.yaml
  env_config: config/adaptation/base.yaml
  samples: 150000                     # per run (the study's comparisons use 300k)
  reward_seed: best
  learned_weight: 0.02
  runs:
    - {terrain: gravel, reward: hand, seeds: [1]}
    - {terrain: gravel, reward: hand_learned, seeds: [1]}
  evaluation: {episodes: 10, first_map: 0, extra_terrains: [sine]}
  learner: {}

report: {}
