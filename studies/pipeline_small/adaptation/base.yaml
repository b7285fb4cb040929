# the adaptation MDP on the pipeline's reference trajectory
# derived from config/adaptation/base.yaml by scripts/reproduce.py
sim_config: config/sim.yaml
trajectory: results/pipeline/small/gait/walk.traj
episode_steps: 600
min_height: 0.4
min_reward: 0.0
random_phase: true
action_scale: 0.25
seed: 0
terrain: gravel
terrain_maps: per_episode
terrain_mix:
- random
- gradual
- gravel
reward_terms:
  hand:
    weight: 1.0
    speed: 0.125
    alive: 0.5
    control: 0.1
