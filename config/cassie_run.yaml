# The main job (scripts/run.sh): Cassie on the gantry, released, under fixed standing PD targets.
sim_config: config/sim.yaml
gantry_seconds: 2.0            # held this long, then released
released_seconds: 10.0         # simulated after release (stops early on a fall)
fall_height: 0.55              # pelvis height (m) below which the robot has fallen
results_dir: results           # a time-stamped folder is written under it
