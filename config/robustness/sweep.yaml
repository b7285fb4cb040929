# The robustness sweep of eval_robustness (issue 21): one named perturbation at a time
# (sim/perturbation.h names them and their units), each at several levels, on the imitation MDP
# (400-step episodes; a fall, r_I below min_reward or an unstable simulation ends one early).
#   eval_robustness config/policies/expert_mlp.yaml --out results/robustness/expert
episodes: 10          # per level, the same start phases at every level
seed: 30000
sweeps:
  - {name: mass, parameter: mass_scale, levels: [0.7, 0.85, 1.0, 1.15, 1.3]}
  - {name: payload, parameter: payload_mass, levels: [0, 2.5, 5, 7.5, 10], with: {payload_z: 0.1}}
  - {name: friction, parameter: friction, levels: [0.3, 0.5, 0.8, 1.0, 1.2]}
  - {name: motor_strength, parameter: motor_strength, levels: [0.7, 0.8, 0.85, 0.9, 1.0]}
  - {name: motor_delay, parameter: motor_delay, levels: [0, 3, 5, 7.5, 10, 15]}            # ms (nominal 3)
  - {name: observation_delay, parameter: observation_delay, levels: [0, 5, 10, 15, 20]}    # ms
  - {name: pd_gains, parameter: pd_gain_scale, levels: [0.7, 0.85, 1.0, 1.15, 1.3]}
  - {name: springs, parameter: spring_stiffness, levels: [0.5, 0.75, 1.0, 1.25, 1.5]}
  - {name: encoder_noise, parameter: encoder_noise, levels: [0, 0.002, 0.005, 0.01, 0.02]}             # rad
  - {name: encoder_velocity_noise, parameter: encoder_velocity_noise, levels: [0, 0.05, 0.1, 0.2, 0.5]} # rad/s
  - {name: encoder_bias, parameter: encoder_bias, levels: [0, 0.005, 0.01, 0.02, 0.04]}               # rad
  - {name: imu_noise, parameter: imu_noise, levels: [0, 0.005, 0.01, 0.02, 0.04]}                     # rad
  - {name: imu_bias, parameter: imu_bias, levels: [0, 0.01, 0.02, 0.05, 0.1]}                         # rad
  - {name: gyro_noise, parameter: gyro_noise, levels: [0, 0.02, 0.05, 0.1, 0.2]}                      # rad/s
  - {name: velocity_noise, parameter: velocity_noise, levels: [0, 0.05, 0.1, 0.2, 0.4]}               # m/s
  - {name: velocity_bias, parameter: velocity_bias, levels: [0, 0.05, 0.1, 0.2, 0.3]}                 # m/s
  # pushes of the pelvis 2 s into the episode, at two gait phases (0: left foot strike of the reference)
  - {name: push_left, parameter: push_impulse, levels: [0, 3, 6, 9, 12], with: {push_direction: 90, push_phase: 0.0}}
  - {name: push_left_mid, parameter: push_impulse, levels: [0, 3, 6, 9, 12], with: {push_direction: 90, push_phase: 0.5}}
  - {name: push_forward, parameter: push_impulse, levels: [0, 3, 6, 9, 12], with: {push_direction: 0}}
  - {name: push_backward, parameter: push_impulse, levels: [0, 3, 6, 9, 12], with: {push_direction: 180}}
  - {name: gravel, terrain: gravel, levels: [0.02, 0.04, 0.06, 0.08, 0.1]}   # height cap (m), held-out maps
# the envelope a real Cassie needs (the issue's aim for a randomised expert)
aim:
  - {sweep: mass, lo: 0.85, hi: 1.15}
  - {sweep: payload, lo: 0, hi: 5}
  - {sweep: friction, lo: 0.5, hi: 1.2}
  - {sweep: motor_strength, lo: 0.85, hi: 1.0}
  - {sweep: motor_delay, lo: 0, hi: 10}
  - {sweep: observation_delay, lo: 0, hi: 10}
  - {sweep: push_left, lo: 0, hi: 3}
  - {sweep: push_left_mid, lo: 0, hi: 3}
  - {sweep: push_forward, lo: 0, hi: 3}
  - {sweep: push_backward, lo: 0, hi: 3}
