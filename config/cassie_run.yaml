# The main job (scripts/run.sh): Cassie hangs on the gantry, is released, and balances under the
# standing controller while it is pushed at the pelvis.
sim_config: config/sim.yaml
controller: stand              # stand: balancing standing controller | fixed: standing PD targets only
gantry_seconds: 2.0            # held this long, then released
released_seconds: 30.0         # simulated after release (stops early on a fall)
fall_height: 0.55              # pelvis height (m) below which the robot has fallen
results_dir: results           # a time-stamped folder is written under it
pushes:                        # at the pelvis, world frame, timed from the release: 3 N s each
  - {time: 5.0, duration: 0.2, force: [0.0, 15.0, 0.0]}
  - {time: 10.0, duration: 0.2, force: [15.0, 0.0, 0.0]}
  - {time: 15.0, duration: 0.2, force: [0.0, -15.0, 0.0]}
  - {time: 20.0, duration: 0.2, force: [-15.0, 0.0, 0.0]}
