# Encoder calibration of one Cassie: how its encoders read the project's joint angles
# (model/cassie_layout.h, the joints of urdf/cassie.xml). Read by hw::loadCalibration.
#
# For each of the 14 state joints:
#   q_project  = sign * (encoder - offset)      (rad)
#   qd_project = sign * encoder_velocity        (rad/s)
# and a motor's torque takes its joint's sign: tau_project = sign * tau_drive (commands are
# sent as tau_drive = sign * tau_project).
#   offset: the encoder's reading when the joint is at the project's zero, in [-2 pi, 2 pi] rad
#   sign:   1 when the encoder turns with the project's joint axis, -1 against it
# A joint left out keeps offset 0, sign 1; an unknown joint name or key is refused.
#
# The drives report positions on the joint side (motor encoder / gear); the foot angle is read
# from the foot drive, the foot joint encoder taking the same calibration.
#
# Identity: the simulated robot (cassie_udp_sim) reports the project's own zeros. To calibrate a
# robot: hold each joint at a known angle (e.g. the hip and knee hard stops of Agility's
# calibration procedure), read the encoder, and set offset = encoder - sign * q_known.
joints:
  left_hip_roll:    {offset: 0.0, sign: 1}
  left_hip_yaw:     {offset: 0.0, sign: 1}
  left_hip_pitch:   {offset: 0.0, sign: 1}
  left_knee:        {offset: 0.0, sign: 1}
  left_shin:        {offset: 0.0, sign: 1}
  left_tarsus:      {offset: 0.0, sign: 1}
  left_foot:        {offset: 0.0, sign: 1}
  right_hip_roll:   {offset: 0.0, sign: 1}
  right_hip_yaw:    {offset: 0.0, sign: 1}
  right_hip_pitch:  {offset: 0.0, sign: 1}
  right_knee:       {offset: 0.0, sign: 1}
  right_shin:       {offset: 0.0, sign: 1}
  right_tarsus:     {offset: 0.0, sign: 1}
  right_foot:       {offset: 0.0, sign: 1}
