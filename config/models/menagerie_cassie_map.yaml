# Name map of MuJoCo Menagerie's Cassie (agility_cassie/cassie.xml) for the model adapter
# (include/cassie_irl/model/model_adapter.h). Keys: the project's names; values: the names in
# Menagerie's file. The adapter renames, adds the sites and sensors listed or missing, and leaves
# the model's dynamics as they are. The model is not part of the project: pass its path, e.g.
#   eval_imitation config/policies/expert_mlp.yaml --sim-model PATH/cassie.xml \
#     --model-map config/models/menagerie_cassie_map.yaml
# or in a sim config: model_path: PATH/cassie.xml, model_map: config/models/menagerie_cassie_map.yaml
format: cassie_irl_model_map_v1
description: MuJoCo Menagerie agility_cassie (hyphenated names, no foot sites, IMU sensors only)
bodies:
  pelvis: cassie-pelvis
  left_hip_roll_link: left-hip-roll
  left_hip_yaw_link: left-hip-yaw
  left_hip_pitch_link: left-hip-pitch
  left_achilles_rod_link: left-achilles-rod
  left_knee_link: left-knee
  left_knee_spring_link: left-knee-spring
  left_shin_link: left-shin
  left_tarsus_link: left-tarsus
  left_heel_spring_link: left-heel-spring
  left_foot_crank_link: left-foot-crank
  left_plantar_rod_link: left-plantar-rod
  left_foot_link: left-foot
  right_hip_roll_link: right-hip-roll
  right_hip_yaw_link: right-hip-yaw
  right_hip_pitch_link: right-hip-pitch
  right_achilles_rod_link: right-achilles-rod
  right_knee_link: right-knee
  right_knee_spring_link: right-knee-spring
  right_shin_link: right-shin
  right_tarsus_link: right-tarsus
  right_heel_spring_link: right-heel-spring
  right_foot_crank_link: right-foot-crank
  right_plantar_rod_link: right-plantar-rod
  right_foot_link: right-foot
joints:          # the pelvis's free joint is unnamed in Menagerie: the adapter names it pelvis
  left_hip_roll: left-hip-roll
  left_hip_yaw: left-hip-yaw
  left_hip_pitch: left-hip-pitch
  left_achilles_rod: left-achilles-rod
  left_knee: left-knee
  left_shin: left-shin
  left_tarsus: left-tarsus
  left_heel_spring: left-heel-spring
  left_foot_crank: left-foot-crank
  left_plantar_rod: left-plantar-rod
  left_foot: left-foot
  right_hip_roll: right-hip-roll
  right_hip_yaw: right-hip-yaw
  right_hip_pitch: right-hip-pitch
  right_achilles_rod: right-achilles-rod
  right_knee: right-knee
  right_shin: right-shin
  right_tarsus: right-tarsus
  right_heel_spring: right-heel-spring
  right_foot_crank: right-foot-crank
  right_plantar_rod: right-plantar-rod
  right_foot: right-foot
actuators:
  left_hip_roll: left-hip-roll
  left_hip_yaw: left-hip-yaw
  left_hip_pitch: left-hip-pitch
  left_knee: left-knee
  left_foot: left-foot
  right_hip_roll: right-hip-roll
  right_hip_yaw: right-hip-yaw
  right_hip_pitch: right-hip-pitch
  right_knee: right-knee
  right_foot: right-foot
geoms:           # the foot capsules (unnamed in Menagerie: the one collision geom of each foot)
  left_foot_collision: {body: left-foot, class: collision-left}
  right_foot_collision: {body: right-foot, class: collision-right}
equalities:      # the rod loops (unnamed in Menagerie: the connect between the two bodies)
  left_achilles_rod_loop: {body1: left-achilles-rod, body2: left-heel-spring}
  left_plantar_rod_loop: {body1: left-plantar-rod, body2: left-foot}
  right_achilles_rod_loop: {body1: right-achilles-rod, body2: right-heel-spring}
  right_plantar_rod_loop: {body1: right-plantar-rod, body2: right-foot}
sites:
  imu: imu
  # the foot point: the middle of the foot capsule (fromto -0.052821 0.092622 0 0.069746
  # -0.010224 0 in the foot's frame); the touch box lies along that capsule (140 deg about z)
  left_foot: {body: left-foot, pos: [0.0084625, 0.041199, 0]}
  right_foot: {body: right-foot, pos: [0.0084625, 0.041199, 0]}
  left_foot_touch: {body: left-foot, pos: [0.0084625, 0.041199, 0], quat: [0.342020313, 0, 0, 0.939692559],
                    type: box, size: [0.105, 0.025, 0.025]}
  right_foot_touch: {body: right-foot, pos: [0.0084625, 0.041199, 0], quat: [0.342020313, 0, 0, 0.939692559],
                     type: box, size: [0.105, 0.025, 0.025]}
sensors:         # Menagerie's IMU; the foot touch and CoM sensors are added with the project's definitions
  imu_orientation: pelvis-orientation
  imu_gyro: pelvis-angular-velocity
  imu_accelerometer: pelvis-linear-acceleration
