# Standing as a gait: no stride, no step, no sway.
samples_per_cycle: 27
control_dt: 0.03
stride: 0.0
step_height: 0.0
pelvis_height: 0.98
lateral_sway: 0.0
foot_spacing: 0.27
swing_fraction: 0.4
