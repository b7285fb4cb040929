# feature_attribution node (include/cassie_irl/ros/attribution_node.h), loaded into its private namespace.
vdn_file: ""                         # required: a value-decomposition model (analyse_reward --vdn-out)
reward_file: ""                      # the r_theta the model was fitted to (cassie_irl_mlp_v1); empty: r_theta is NaN
groups: []                           # feature groups; []: the vdn file's (a non-empty list must equal them)
ig_steps: 50                         # Integrated Gradients quadrature points
ig_method: gausslegendre             # gausslegendre | riemann_left | riemann_right | riemann_middle | riemann_trapezoid
baseline: zero                       # zero | mean (the mean of the samples the model was fitted on)
trajectory: config/gait/walk.traj    # the reference of the imitation MDP (observation, a-hat)
env_config: config/imitation.yaml    # action_scale (and r_I coefficients)
start_phase: 0                       # the reference sample episodes start on (sim_bridge reference_phase)
torch_threads: 1                     # LibTorch threads (1: leave the other cores to the graph)
gait:                                # touchdown / lift-off detection from the vertical foot force
  touchdown_force: 50.0              # N
  liftoff_force: 20.0                # N
  min_samples: 1                     # steps a new contact state must hold
