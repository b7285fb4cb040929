# The contact-aided invariant EKF (estimation/contact_ekf.h): pelvis pose and world velocity from
# the IMU and the leg encoders. Every key is optional; unknown keys and values out of range are
# refused. Noise densities are continuous-time (per sqrt(Hz)), so they hold at any tick rate.
model_path: urdf/cassie.xml    # the leg kinematics' model (package-relative)
gravity: 9.81                  # m/s^2
gyro_noise: 2.0e-3             # rad/s/sqrt(Hz): above the sensor's own (5e-4 rad/s at 2 kHz = 1e-5), for
                               #   unmodelled vibration and the IMU's mounting
accel_noise: 5.0e-2            # m/s^2/sqrt(Hz)
estimate_biases: true          # gyro and accelerometer biases in the state (random walks below)
gyro_bias_walk: 1.0e-5         # rad/s^2/sqrt(Hz); slow on purpose: at 1e-4 (and 1e-3 below) the biases absorbed
                               #   the kinematic model error and yaw drifted 6.7 deg in 60 s of walking
accel_bias_walk: 1.0e-4        # m/s^3/sqrt(Hz)
foot_slip: 0.05                # m/s/sqrt(Hz): random walk of a stance foot (slip, rolling on the capsule)
kinematics_noise: 0.01         # m: standard deviation of a foot position from leg kinematics (model error)
encoder_noise: 2.0e-4          # rad: encoder noise, mapped through the leg Jacobian
initial_orientation: 0.02      # rad: initial standard deviations
initial_velocity: 1.0          # m/s: large, so a robot that starts moving (the UDP loop starts on the
                               #   walking reference) has its velocity pulled in by the legs within ~0.3 s (0.1:
                               #   the expert fell within 3 s of such a start)
initial_position: 0.01         # m
initial_gyro_bias: 0.001       # rad/s
initial_accel_bias: 0.02       # m/s^2
max_dt: 0.02                   # s: a longer tick (a stalled loop) is propagated as this long
contact:                       # contact from the springs (estimation/contact_detector.h)
  shin_gain: 1300.0            # N per rad of shin spring compression (fitted on simulated walking)
  heel_gain: 1650.0            # N per rad of heel spring compression (from the achilles rod closure)
  force_on: 60.0               # N: contact starts above this estimated vertical force
  force_off: 35.0              # N: and ends below this (hysteresis)
  min_ticks: 4                 # ticks beyond a threshold before the contact state flips
