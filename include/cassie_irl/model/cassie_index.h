// Addresses of Cassie's joints, motors, bodies, sites and sensors in a MuJoCo model, resolved
// once by name from cassie_layout.h, so the hot loops index arrays directly.
#pragma once

#include <mujoco/mujoco.h>

#include <array>

#include "cassie_irl/model/cassie_layout.h"

namespace cassie_irl::model {

struct CassieIndex {
  int pelvis_body = -1;
  int pelvis_qpos = -1;  // free joint: position (3) then quaternion (4)
  int pelvis_dof = -1;   // free joint: linear (3) then angular (3) velocity, world / body frame
  std::array<int, kNumJoints> joint_qpos{};
  std::array<int, kNumJoints> joint_dof{};
  std::array<int, kNumMotors> motor_actuator{};
  std::array<int, kNumMotors> motor_qpos{};
  std::array<int, kNumMotors> motor_dof{};
  std::array<int, kNumLegs> foot_body{};
  std::array<int, kNumLegs> foot_site{};
  int imu_site = -1;
  // sensor data addresses
  int sensor_imu_quat = -1, sensor_gyro = -1, sensor_accel = -1;
  std::array<int, kNumLegs> sensor_touch{};
  int sensor_com = -1, sensor_com_vel = -1, sensor_ang_mom = -1;
  // scene objects (-1 when the model is the bare robot)
  int floor_geom = -1, terrain_geom = -1, terrain_hfield = -1;
  int gantry_eq = -1, gantry_mocap = -1;

  // resolves every address; throws ModelError naming the first missing object. Scene objects
  // are optional unless require_scene is true.
  static CassieIndex resolve(const mjModel* m, bool require_scene);
};

// the model's joint ranges of the joints the 10 motors drive (+-1e9 for an unlimited joint): the
// bounds PD targets are clamped to, in training as in the policy node
void motorJointLimits(const mjModel* m, const CassieIndex& ix, std::array<double, kNumMotors>& lower,
                      std::array<double, kNumMotors>& upper);

}  // namespace cassie_irl::model
