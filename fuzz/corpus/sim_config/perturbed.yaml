model_path: urdf/scene.xml
control_steps: 60
perturbation:
  mass_scale: 1.1
  payload_mass: 5
  payload_z: 0.1
  friction: 0.6
  motor_delay: 10
  observation_delay: 7.5
  encoder_bias: 0.01
  push_impulse: 3
