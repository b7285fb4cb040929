# The adaptation MDP of the adaptation rostest (test/rostest/adaptation.test): the gradual terrain
# on one static held-out map, episodes of 120 steps from reference phase 0, and the full reward
# sum r_h + 0.02 r_theta + r_v.
sim_config: config/sim.yaml
trajectory: config/gait/walk.traj
episode_steps: 120
min_height: 0.4
min_reward: 0.0
random_phase: false
action_scale: 0.25
terrain: gradual
terrain_maps: static
reward_terms:
  hand: {weight: 1.0}
  learned: {weight: 0.02, file: config/rewards/reward_mlp.yaml}
  regulariser: {weight: 1.0, form: paper}
