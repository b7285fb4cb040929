#include "cassie_irl/model/cassie_index.h"

#include <string>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/model/mujoco_model.h"

namespace cassie_irl::model {
namespace {

int sensorAdr(const mjModel* m, const char* name) {
  return m->sensor_adr[requireId(m, mjOBJ_SENSOR, name)];
}

int optionalId(const mjModel* m, mjtObj type, const char* name, bool required) {
  if (required) return requireId(m, type, name);
  return mj_name2id(m, type, name);
}

}  // namespace

CassieIndex CassieIndex::resolve(const mjModel* m, bool require_scene) {
  CassieIndex ix;
  ix.pelvis_body = requireId(m, mjOBJ_BODY, std::string(kPelvisLink));
  const int free_joint = m->body_jntadr[ix.pelvis_body];
  if (free_joint < 0 || m->jnt_type[free_joint] != mjJNT_FREE) {
    throw ModelError("the pelvis of the MuJoCo model has no free joint; cassie_irl simulates a "
                     "floating-base Cassie (use urdf/scene.xml)");
  }
  ix.pelvis_qpos = m->jnt_qposadr[free_joint];
  ix.pelvis_dof = m->jnt_dofadr[free_joint];
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    const int id = requireId(m, mjOBJ_JOINT, std::string(kJointNames[j]));
    if (m->jnt_type[id] != mjJNT_HINGE) {
      throw ModelError("joint '" + std::string(kJointNames[j]) + "' must be a hinge");
    }
    ix.joint_qpos[j] = m->jnt_qposadr[id];
    ix.joint_dof[j] = m->jnt_dofadr[id];
  }
  if (m->nu != static_cast<int>(kNumMotors)) {
    throw ModelError("the MuJoCo model has " + std::to_string(m->nu) + " actuators; Cassie has " +
                     std::to_string(kNumMotors) + " motors (use urdf/scene.xml)");
  }
  for (std::size_t k = 0; k < kNumMotors; ++k) {
    ix.motor_actuator[k] = requireId(m, mjOBJ_ACTUATOR, std::string(kMotorNames[k]));
    const int jid = m->actuator_trnid[2 * ix.motor_actuator[k]];
    if (mj_id2name(m, mjOBJ_JOINT, jid) != std::string(kJointNames[kMotorToJoint[k]])) {
      throw ModelError("actuator '" + std::string(kMotorNames[k]) + "' must drive joint '" +
                       std::string(kJointNames[kMotorToJoint[k]]) + "'");
    }
    ix.motor_qpos[k] = ix.joint_qpos[kMotorToJoint[k]];
    ix.motor_dof[k] = ix.joint_dof[kMotorToJoint[k]];
  }
  for (std::size_t l = 0; l < kNumLegs; ++l) {
    ix.foot_body[l] = requireId(m, mjOBJ_BODY, std::string(kFootLinks[l]));
    ix.foot_site[l] = requireId(m, mjOBJ_SITE, std::string(kFootSites[l]));
  }
  ix.imu_site = requireId(m, mjOBJ_SITE, "imu");
  ix.sensor_imu_quat = sensorAdr(m, "imu_orientation");
  ix.sensor_gyro = sensorAdr(m, "imu_gyro");
  ix.sensor_accel = sensorAdr(m, "imu_accelerometer");
  ix.sensor_touch[0] = sensorAdr(m, "left_foot_touch");
  ix.sensor_touch[1] = sensorAdr(m, "right_foot_touch");
  ix.sensor_com = sensorAdr(m, "com_position");
  ix.sensor_com_vel = sensorAdr(m, "com_velocity");
  ix.sensor_ang_mom = sensorAdr(m, "com_angular_momentum");

  ix.floor_geom = optionalId(m, mjOBJ_GEOM, "floor", require_scene);
  ix.terrain_geom = optionalId(m, mjOBJ_GEOM, "terrain", require_scene);
  ix.terrain_hfield = optionalId(m, mjOBJ_HFIELD, "terrain", require_scene);
  ix.gantry_eq = optionalId(m, mjOBJ_EQUALITY, "gantry", require_scene);
  const int gantry_body = optionalId(m, mjOBJ_BODY, "gantry", require_scene);
  ix.gantry_mocap = gantry_body >= 0 ? m->body_mocapid[gantry_body] : -1;
  if (require_scene && ix.gantry_mocap < 0) {
    throw ModelError("body 'gantry' of the scene must be a mocap body");
  }
  return ix;
}

void motorJointLimits(const mjModel* m, const CassieIndex& ix, std::array<double, kNumMotors>& lower,
                      std::array<double, kNumMotors>& upper) {
  for (std::size_t k = 0; k < kNumMotors; ++k) {
    const int joint = m->actuator_trnid[2 * ix.motor_actuator[k]];
    const bool limited = m->jnt_limited[joint];
    lower[k] = limited ? m->jnt_range[2 * joint] : -1e9;
    upper[k] = limited ? m->jnt_range[2 * joint + 1] : 1e9;
  }
}

}  // namespace cassie_irl::model
