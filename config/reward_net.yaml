# reward_net node (include/cassie_irl/ros/reward_node.h), loaded into its private namespace.
reward_file: ""                      # a cassie_irl_mlp_v1 reward (Ipmd::exportReward); empty: wait for weights
weights_topic: /ipmd/reward_weights  # NetworkWeights of kind reward, latched by ipmd_trainer
trajectory: config/gait/walk.traj    # the reference of the imitation MDP (observation, a-hat, r_I)
env_config: config/imitation.yaml    # r_I coefficients and action_scale
start_phase: 0                       # the reference sample episodes start on (sim_bridge reference_phase)
