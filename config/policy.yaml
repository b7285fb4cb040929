# policy node (loaded into its private namespace by launch/sim.launch).
mode: stand                    # stand (balancing standing controller) | hold (fixed standing PD targets; the gantry holds the robot) | policy
policy_file: ""                # mode policy: a cassie_irl_mlp_v1 YAML network (package-relative)
sim_config: config/sim.yaml    # the standing posture (standing.motors)
urdf: urdf/cassie.urdf         # joint limits the targets are clamped to
action_scale: 0.1              # rad per unit of network output (residual on the standing targets)
phase_period: 0.8              # s, reference phase clock of the observation
trajectory: config/gait/walk.traj   # mode imitation: the reference the policy was trained on
start_phase: 0                 # mode imitation: the reference sample episodes start on (sim_bridge episode/reference_phase)
stale_timeout: 0.05            # s wall clock without a state -> damping command
watchdog_rate: 200.0           # Hz: staleness check and damping re-send rate
damping_kd_scale: 1.0          # damping command: kd = scale x published kd, kp = 0
realtime_priority: 0           # 1-99: every thread of the node under SCHED_FIFO (a robot's computer, a shared machine); 0: off
weights_topic: ""             # mode imitation: NetworkWeights (kind policy) to pick up, e.g. /ipmd/policy_weights; empty: off
