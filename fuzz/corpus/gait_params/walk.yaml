# The default walking gait (make_gait writes config/gait/walk.traj from it).
samples_per_cycle: 27     # one per control period of 30 ms: a 0.81 s cycle
control_dt: 0.03
stride: 0.64              # m per cycle -> 0.79 m/s
step_height: 0.10         # m
pelvis_height: 0.98       # m
lateral_sway: 0.03        # m
foot_spacing: 0.27        # m between the two foot points
swing_fraction: 0.4       # each foot in the air for 40 % of the cycle
foot_x_offset: 0.0
pd_feedforward: true    # a-hat carries the inverse-dynamics torque through the PD (gait_generator.h)
