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
  priority: false              # true: the PD loop under SCHED_FIFO 80 (needs CAP_SYS_NICE / rtprio; warned when refused)
  io_priority: 0               # 1-79: the node's other threads (roscpp's target intake, timers) under SCHED_FIFO; 0: off
# target intake (both modes): a PD target is applied only when it comes from accept_targets_from and
# every value lies within these bounds; any other is dropped, counted in ~stats (foreign_targets,
# rejected_targets) and never applied: the last valid target stays (realtime: the command watchdog
# damps when no valid one came for command_timeout)
accept_targets_from: ""        # node name whose targets are applied (relative: in the topics' namespace,
                               # e.g. policy -> /cassie/policy); empty: anyone (warned at start).
                               # launch/graph.launch sets it to its policy node (nodelets: the manager)
target_limits:
  position_margin: 0.1         # rad beyond each motor joint's range (from the MuJoCo model); with kp = 0
                               # the range is widened to 0 (the damping command's placeholder)
  max_velocity: 20.0           # rad/s, |velocity target| (joint-side no-load speeds: 8.5-12.1 rad/s)
  max_kp: 1000.0               # N m/rad (published gains <= 100)
  max_kd: 100.0                # N m s/rad (published gains <= 10)
  max_torque_scale: 3.0        # |feed-forward| <= this x the motor's output torque limit
                               # (112.5/112.5/195.2/195.2/45 N m; the drive clamps to 1x, a saturating
                               # controller is not refused: the standing controller asked 1.7x)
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
