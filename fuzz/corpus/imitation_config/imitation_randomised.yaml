# The stage-1 imitation MDP with domain randomisation (issue 21): config/imitation.yaml's task,
# with every episode drawn from the ranges below (sim/perturbation.h names the parameters and
# their units; env/imitation.h draws them, seeded by the env's seed). The ranges are a little
# wider than the envelope a real Cassie needs (masses +-15 %, a 5 kg payload, friction 0.5-1.2,
# motor strength 85-100 %, up to 10 ms of delay on each side of the policy, 3 N s pushes).
#   train_sac config/sac_imitation.yaml --env-config config/imitation_randomised.yaml --out results/expert_dr
sim_config: config/sim.yaml
trajectory: config/gait/walk.traj
episode_steps: 400
min_height: 0.4
min_reward: 0.3
random_phase: true
action_scale: 0.25
seed: 0
reward:
  c_joint: 0.5
  c_com: 0.3
  c_orient: 0.1
  joint_scale: 30.0
  joint_weights: [0.15, 0.15, 0.1, 0.05, 0.05]
  com_scale: 1.0
  orient_scale: 1.0
randomisation:
  mass_scale: [0.8, 1.2]            # every link
  payload_mass: [0.0, 6.0]          # kg on the pelvis
  payload_x: [-0.05, 0.05]          # m, pelvis frame
  payload_z: [0.0, 0.15]
  friction: [0.4, 1.3]
  motor_strength: [0.8, 1.05]       # torque limits
  motor_delay: [1.0, 12.0]          # ms, PD law -> joint torque (nominal 3 ms)
  observation_delay: [0.0, 12.0]    # ms, reading -> policy
  pd_gain_scale: [0.9, 1.1]
  spring_stiffness: [0.85, 1.15]
  encoder_noise: [0.0, 0.002]       # rad
  encoder_velocity_noise: [0.0, 0.05]  # rad/s
  imu_bias: [0.0, 0.02]             # rad of tilt
  gyro_noise: [0.0, 0.02]           # rad/s
  velocity_noise: [0.0, 0.05]       # m/s
  velocity_bias: [0.0, 0.05]        # m/s
  push_impulse: [0.0, 4.0]          # N s, one push per episode
  push_direction: [-180.0, 180.0]   # deg from the heading
  push_time: [0.5, 10.0]            # s
  push_phase: [0.0, 1.0]
