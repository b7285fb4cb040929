# written by scripts/run_study.py for run mixed-hand_learned_reg-s3
action_scale: 0.25
episode_steps: 600
min_height: 0.4
min_reward: 0.0
random_phase: true
reward_terms:
  hand:
    weight: 1.0
  learned:
    file: config/rewards/reward_mlp.yaml
    weight: 0.02
  regulariser:
    form: paper
    weight: 1.0
seed: 0
sim_config: config/sim.yaml
terrain: mixed
terrain_maps: per_episode
terrain_mix:
- random
- gradual
- gravel
trajectory: config/gait/walk.traj
