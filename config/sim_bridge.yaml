# sim_bridge (loaded into its private namespace by launch/sim.launch). CassieSim's own settings
# (model, motor model, terrain generator caps, standing pose) come from sim_config; the keys
# below override it. The node prints every value and marks the defaulted ones.
sim_config: config/sim.yaml    # package-relative
mode: lockstep                 # lockstep (training, replayable) | realtime (hardware look-alike)
terrain: flat                  # flat | random | gradual | gravel | sine
terrain_seed: 0                # map seed (>= 0), or with evaluation_map the index of a held-out map
evaluation_map: false          # true: terrain_seed k is the adaptation stage's evaluation map k (eval_adaptation --first-map)
control_steps: 60              # physics steps of 0.5 ms per control period (33.3 Hz states)
start_on_gantry: true
noise:
  enabled: false
  seed: 1
lockstep:
  realtime_factor: 0.0          # pace simulated time at this x wall time (0: as fast as possible)
  target_timeout: 0.1          # s (wall) to wait for the PD target of a step; then a miss
  wait_for_subscribers: 1      # start once state has this many subscribers and pd_target a
                               # publisher (0: at once)
realtime:
  physics_rate: 2000.0         # Hz, wall clock: the PD loop of Cassie's motor drives
  command_timeout: 0.05        # s, wall clock, without a valid PD target -> damping until targets return
episode:
  max_steps: 0                 # 0: no time limit
  fall_height: 0.55            # m, pelvis height above the terrain under it that ends an episode (off the gantry)
  auto_reset: true
  release_after: -1.0          # s into an episode to let go of the gantry (< 0: never)
  reference_trajectory: ""     # non-empty (e.g. config/gait/walk.traj): episodes start on the reference, off the gantry
  reference_phase: 0           # the reference sample an episode starts on (the policy's start_phase)
max_control_steps: 0           # stop stepping after this many (0: until shutdown)
publish_clock: true            # lockstep: /clock from simulated time
publish_ecosystem: true        # joint_states, imu, odom, foot wrenches, tf, markers
ecosystem_decimation: 1
terrain_marker_stride: 2       # grid points per terrain mesh vertex
