// Addresses of Cassie's joints, motors, bodies, sites and sensors in a MuJoCo model, resolved
// once by name from cassie_layout.h, so the hot loops index arrays directly.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <string>

#include "cassie_irl/model/cassie_layout.h"

namespace cassie_irl::model {

// The names the project needs in a MuJoCo model beyond cassie_layout.h's joints, motors and
// links, defined in cassie_index.cpp: the sites, the sensors (with their MuJoCo type and the
// object they measure), and what the loop closure, the IK and the pelvis height look up (the
// closed-chain joints, the loops' equality constraints, the foot capsules).
struct SensorSpec {
  const char* name;
  mjtSensor type;
  const char* element;  // the MJCF element that defines it (framequat, gyro, touch, subtreecom, ...)
  const char* attr;     // the attribute naming its object (site, body, objname)
  const char* object;   // the project's name of that object
};
extern const std::array<const char*, 5> kSiteNames;  // imu, the foot points and touch boxes
extern const std::array<SensorSpec, 8> kSensors;
extern const std::array<const char*, 8> kClosedChainJoints;  // per leg: achilles rod, heel spring, ...
extern const std::array<const char*, 4> kLoopConstraints;    // equality constraints closing the rods
extern const std::array<const char*, 2> kFootGeoms;          // the foot capsules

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

  // resolves every address; throws one ModelError naming every missing or mistyped object
  // (joints, actuators, bodies, sites, sensors, geoms, constraints), where the expected names are
  // defined, the file (when given) and, for a model made by the adapter, its name map. Scene
  // objects are optional unless require_scene is true.
  static CassieIndex resolve(const mjModel* m, bool require_scene, const std::string& file = "",
                             const std::string& model_map = "");
};

// the model's joint ranges of the joints the 10 motors drive (+-1e9 for an unlimited joint): the
// bounds PD targets are clamped to, in training as in the policy node
void motorJointLimits(const mjModel* m, const CassieIndex& ix, std::array<double, kNumMotors>& lower,
                      std::array<double, kNumMotors>& upper);

}  // namespace cassie_irl::model
