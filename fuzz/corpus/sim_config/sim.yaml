# CassieSim settings (core/sim). Every key is optional; the loader prints each value and marks
# the ones it took from the defaults.
model_path: urdf/scene.xml     # relative to the package root
control_steps: 60              # physics steps (0.5 ms) per control period: 33.3 Hz policy
motor:
  delay_steps: 6               # 3 ms torque delay
  speed_limit: true            # speed-dependent torque limit of Cassie's motors
terrain:
  name: flat                   # flat | random | gradual | gravel | sine
  seed: 0
  random_cap: 0.2              # m
  gradual_cap: 0.3
  gravel_cap: 0.1
  sine_cap: 0.4
  spawn_radius: 1.0            # flat disc around the origin (m)
  blend_width: 1.0             # ramp from the disc to the full terrain (m)
noise:
  enabled: false
  seed: 1
  joint_position: 2.0e-4       # rad
  joint_velocity: 1.0e-2       # rad/s
  gyro: 5.0e-4                 # rad/s
  accelerometer: 1.0e-2        # m/s^2
standing:
  motors: [0.0, 0.0, 0.4973, -1.1997, -1.5968]   # left leg: hip roll, yaw, pitch, knee, foot (rad)
  ground_clearance: 0.001
gantry:
  start_held: true
  lift: 0.0                    # pelvis height above standing while held (m)
