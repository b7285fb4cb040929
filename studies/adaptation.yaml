# The adaptation study (stage four; README "Adaptation"): SAC from scratch on rough terrain with
# the hand-made reward r_h, with r_h + r_theta (the reward learned on flat ground), and with the
# regulariser r_v. Run with  scripts/run_study.py studies/adaptation.yaml  ; finished runs are
# skipped, a killed one resumes from its checkpoints, each finished run's artefacts land in
# studies/adaptation/<terrain>-<reward>-s<seed>/ (commit them). Figures:
#   scripts/plot_adaptation.py studies/adaptation --out docs/figures/adaptation
artefacts: studies/adaptation
work: results/studies/adaptation
sac_config: config/adaptation/sac_adaptation.yaml
env_config: config/adaptation/base.yaml
samples: 300000                 # every run of a comparison has the same budget (~15-20 min on 2 cores)
evaluation:
  episodes: 10                  # held-out maps (evaluation stream), the same for every run
  first_map: 0
  extra_terrains: [sine]        # zero-shot
rewards:
  hand: {hand: {weight: 1.0}}
  hand_learned:                 # r_theta scaled by 0.02: the expert's 16.6 per step -> 0.33, a random agent's -20.6 -> -0.41
    hand: {weight: 1.0}
    learned: {weight: 0.02, file: config/rewards/reward_mlp.yaml}
  hand_learned_x05:             # the second scaling measured (README: choice of the scaling)
    hand: {weight: 1.0}
    learned: {weight: 0.05, file: config/rewards/reward_mlp.yaml}
  hand_reg:
    hand: {weight: 1.0}
    regulariser: {weight: 1.0, form: paper}
  hand_learned_reg:
    hand: {weight: 1.0}
    learned: {weight: 0.02, file: config/rewards/reward_mlp.yaml}
    regulariser: {weight: 1.0, form: paper}
runs:                           # in the order they are run: one seed of each comparison first
  - {terrain: gravel, reward: hand, seeds: [1]}
  - {terrain: gravel, reward: hand_learned, seeds: [1]}
  - {terrain: gravel, reward: hand_learned_x05, seeds: [1]}
  - {terrain: gravel, reward: hand, seeds: [2]}
  - {terrain: gravel, reward: hand_learned, seeds: [2]}
  - {terrain: gravel, reward: hand, seeds: [3]}
  - {terrain: gravel, reward: hand_learned, seeds: [3]}
  - {terrain: gravel, reward: hand_reg, seeds: [1, 2, 3]}
  - {terrain: gravel, reward: hand_learned_reg, seeds: [1, 2, 3]}
  - {terrain: random, reward: hand, seeds: [1, 2, 3]}
  - {terrain: random, reward: hand_learned, seeds: [1, 2, 3]}
  - {terrain: gradual, reward: hand, seeds: [1, 2, 3]}
  - {terrain: gradual, reward: hand_learned, seeds: [1, 2, 3]}
  - {terrain: mixed, reward: hand, seeds: [1, 2, 3]}
  - {terrain: mixed, reward: hand_learned_reg, seeds: [1, 2, 3]}
