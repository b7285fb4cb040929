# The stage-1 imitation MDP (env/imitation.h).
sim_config: config/sim.yaml
trajectory: config/gait/walk.traj
episode_steps: 400          # control steps (12 s)
min_height: 0.4             # m: pelvis lower than this above the terrain ends the episode
min_reward: 0.3             # a step reward lower than this ends the episode
random_phase: true
action_scale: 0.25          # rad of residual per unit of policy output (tanh)
seed: 0
reward:                     # published Cassie imitation reward
  c_joint: 0.5
  c_com: 0.3
  c_orient: 0.1
  joint_scale: 30.0
  joint_weights: [0.15, 0.15, 0.1, 0.05, 0.05]   # per leg: hip roll, yaw, pitch, knee, foot
  com_scale: 1.0
  orient_scale: 1.0
