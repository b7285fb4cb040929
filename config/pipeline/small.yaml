# Pipeline preset "small" (scripts/reproduce.py --preset small): what the 2-core VM finishes in a
# few hours with results that mean something: three seeds of the expert at 250k samples (the
# batch-256 expert met its bar at 220k) and of IPMD at 200k, the README's evaluation,
# demonstration and analysis settings, and two stage-four runs (r_h and r_h + 0.02 r_theta on
# gravel) at half the study's 300k budget.
#
# Measured 2026-12-15 (README "Reproducing"; the run of studies/pipeline_small), with builds and a
# clean-clone test suite beside it for most of the time: the expert 3 x 250k in 54m47s (228
# samples/s), IPMD 116-130 samples/s. IPMD was 300k per seed until then; at its rate that
# did not fit the session, and 200k is what ran. On a free machine the expert ran at ~400
# samples/s (its first minutes).
preset: small
seeds: [0, 1, 2]
rates: {train_sac: 230, train_ipmd: 125, adaptation: 210}   # samples/s, the first ETA before a rate is seen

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
  samples: 200000                     # per seed (the shipped IRL agent walked 10/10 from ~300k; 300k
                                      # per seed did not fit this machine's session, see above)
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
