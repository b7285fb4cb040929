# the imitation MDP on the pipeline's reference trajectory
# derived from config/imitation.yaml by scripts/reproduce.py
sim_config: config/sim.yaml
trajectory: results/pipeline/small/gait/walk.traj
episode_steps: 400
min_height: 0.4
min_reward: 0.3
random_phase: true
action_scale: 0.25
seed: 0
reward:
  c_joint: 0.5
  c_com: 0.3
  c_orient: 0.1
  joint_scale: 30.0
  joint_weights:
  - 0.15
  - 0.15
  - 0.1
  - 0.05
  - 0.05
  com_scale: 1.0
  orient_scale: 1.0
