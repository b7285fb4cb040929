#include "cassie_irl/model/cassie_index.h"

#include <string>
#include <utility>
#include <vector>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/model/mujoco_model.h"

namespace cassie_irl::model {

const std::array<const char*, 5> kSiteNames = {"imu", "left_foot", "right_foot", "left_foot_touch", "right_foot_touch"};
const std::array<SensorSpec, 8> kSensors = {{
    {"imu_orientation", mjSENS_FRAMEQUAT, "framequat", "objname", "imu"},
    {"imu_gyro", mjSENS_GYRO, "gyro", "site", "imu"},
    {"imu_accelerometer", mjSENS_ACCELEROMETER, "accelerometer", "site", "imu"},
    {"left_foot_touch", mjSENS_TOUCH, "touch", "site", "left_foot_touch"},
    {"right_foot_touch", mjSENS_TOUCH, "touch", "site", "right_foot_touch"},
    {"com_position", mjSENS_SUBTREECOM, "subtreecom", "body", "pelvis"},
    {"com_velocity", mjSENS_SUBTREELINVEL, "subtreelinvel", "body", "pelvis"},
    {"com_angular_momentum", mjSENS_SUBTREEANGMOM, "subtreeangmom", "body", "pelvis"},
}};
const std::array<const char*, 8> kClosedChainJoints = {"left_achilles_rod", "left_heel_spring",   "left_foot_crank",
                                                       "left_plantar_rod",  "right_achilles_rod", "right_heel_spring",
                                                       "right_foot_crank",  "right_plantar_rod"};
const std::array<const char*, 4> kLoopConstraints = {"left_achilles_rod_loop", "left_plantar_rod_loop",
                                                     "right_achilles_rod_loop", "right_plantar_rod_loop"};
const std::array<const char*, 2> kFootGeoms = {"left_foot_collision", "right_foot_collision"};

namespace {

// looks names up and collects every one that is missing or of the wrong kind, so that one error
// lists them all (a model stripped of eight sensors took eight rounds when it stopped at the first)
class Lookup {
 public:
  explicit Lookup(const mjModel* m) : m_(m) {}
  int id(mjtObj type, const std::string& name) {
    const int id = mj_name2id(m_, type, name.c_str());
    if (id < 0) missing(type, name);
    return id;
  }
  void missing(mjtObj type, const std::string& name, const std::string& why = "") {
    List& l = list(type);
    l.names += (l.names.empty() ? "" : ", ") + name + why;
    ++l.count;
    ++total_;
  }
  void problem(const std::string& what) { problems_ += (problems_.empty() ? "" : "; ") + what; }
  int sensorAdr(const SensorSpec& spec) {
    const int s = id(mjOBJ_SENSOR, spec.name);
    if (s < 0) return -1;
    if (m_->sensor_type[s] != spec.type) {
      problem("sensor '" + std::string(spec.name) + "' must be a " + spec.element + " sensor");
      return -1;
    }
    return m_->sensor_adr[s];
  }
  bool ok() const { return total_ == 0 && problems_.empty(); }
  std::string describe(const std::string& file, const std::string& model_map) const {
    std::string out = "the MuJoCo model" + (file.empty() ? std::string() : " '" + file + "'");
    if (total_ > 0) {
      out += " lacks " + std::to_string(total_) + " element" + (total_ > 1 ? "s" : "") + " cassie_irl needs:";
      const char* sep = " ";
      for (const auto& [label, l] : lists_) {
        if (l.count == 0) continue;
        out += sep + (l.count > 1 ? plural(label) : label) + " " + l.names;
        sep = "; ";
      }
    }
    if (!problems_.empty()) out += std::string(total_ > 0 ? "; and " : " does not fit: ") + problems_;
    out +=
        ". The names of joints, motors (actuators) and links are defined in include/cassie_irl/model/"
        "cassie_layout.h; those of sites, sensors, the closed-chain joints, loop constraints and foot geoms in "
        "src/model/cassie_index.cpp. ";
    if (!model_map.empty()) {
      out += "This model was adapted with the name map '" + model_map +
             "': map each missing name to the model's own element (or give a new site's body and offset) there";
    } else {
      out +=
          "Use the project's urdf/scene.xml (urdf/cassie.xml for the bare robot), or, for a Cassie model of "
          "your own, set model_map in the sim config to a name map that renames and adds these elements "
          "(config/models/menagerie_cassie_map.yaml is an example; model/model_adapter.h documents the format)";
    }
    return out;
  }

 private:
  static std::string plural(const std::string& kind) {
    if (kind == "body") return "bodies";
    if (kind == "equality") return "equality constraints";
    return kind + "s";
  }
  struct List {
    std::string names;
    int count = 0;
  };
  List& list(mjtObj type) {
    for (auto& [label, l] : lists_) {
      if (label == mju_type2Str(type)) return l;
    }
    lists_.push_back({mju_type2Str(type), List{}});
    return lists_.back().second;
  }
  const mjModel* m_;
  std::vector<std::pair<std::string, List>> lists_;
  std::string problems_;
  int total_ = 0;
};

}  // namespace

CassieIndex CassieIndex::resolve(const mjModel* m, bool require_scene, const std::string& file,
                                 const std::string& model_map) {
  CassieIndex ix;
  Lookup look(m);
  ix.pelvis_body = look.id(mjOBJ_BODY, std::string(kPelvisLink));
  if (ix.pelvis_body >= 0) {
    const int free_joint = m->body_jntadr[ix.pelvis_body];
    if (free_joint < 0 || m->jnt_type[free_joint] != mjJNT_FREE) {
      look.problem("the pelvis has no free joint (cassie_irl simulates a floating-base Cassie)");
    } else {
      ix.pelvis_qpos = m->jnt_qposadr[free_joint];
      ix.pelvis_dof = m->jnt_dofadr[free_joint];
    }
  }
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    const int id = look.id(mjOBJ_JOINT, std::string(kJointNames[j]));
    if (id < 0) continue;
    if (m->jnt_type[id] != mjJNT_HINGE) look.problem("joint '" + std::string(kJointNames[j]) + "' must be a hinge");
    ix.joint_qpos[j] = m->jnt_qposadr[id];
    ix.joint_dof[j] = m->jnt_dofadr[id];
  }
  for (const char* name : kClosedChainJoints) look.id(mjOBJ_JOINT, name);
  for (std::size_t k = 0; k < kNumMotors; ++k) {
    ix.motor_actuator[k] = look.id(mjOBJ_ACTUATOR, std::string(kMotorNames[k]));
    if (ix.motor_actuator[k] < 0) continue;
    const int jid = m->actuator_trnid[2 * ix.motor_actuator[k]];
    const char* driven =
        m->actuator_trntype[ix.motor_actuator[k]] == mjTRN_JOINT ? mj_id2name(m, mjOBJ_JOINT, jid) : nullptr;
    if (!driven || driven != std::string(kJointNames[kMotorToJoint[k]])) {
      look.problem("actuator '" + std::string(kMotorNames[k]) + "' must drive joint '" +
                   std::string(kJointNames[kMotorToJoint[k]]) + "'");
    }
    ix.motor_qpos[k] = ix.joint_qpos[kMotorToJoint[k]];
    ix.motor_dof[k] = ix.joint_dof[kMotorToJoint[k]];
  }
  if (m->nu != static_cast<int>(kNumMotors)) {
    look.problem("it has " + std::to_string(m->nu) + " actuators, Cassie " + std::to_string(kNumMotors) + " motors");
  }
  for (std::size_t j = 0; j < kNumJoints; ++j) look.id(mjOBJ_BODY, std::string(kJointLinks[j]));
  for (std::size_t l = 0; l < kNumLegs; ++l)
    ix.foot_body[l] = mj_name2id(m, mjOBJ_BODY, std::string(kFootLinks[l]).c_str());
  for (std::size_t l = 0; l < kNumLegs; ++l) ix.foot_site[l] = look.id(mjOBJ_SITE, std::string(kFootSites[l]));
  ix.imu_site = look.id(mjOBJ_SITE, "imu");
  look.id(mjOBJ_SITE, "left_foot_touch");
  look.id(mjOBJ_SITE, "right_foot_touch");
  std::array<int, kSensors.size()> adr{};
  for (std::size_t s = 0; s < kSensors.size(); ++s) adr[s] = look.sensorAdr(kSensors[s]);
  ix.sensor_imu_quat = adr[0];
  ix.sensor_gyro = adr[1];
  ix.sensor_accel = adr[2];
  ix.sensor_touch[0] = adr[3];
  ix.sensor_touch[1] = adr[4];
  ix.sensor_com = adr[5];
  ix.sensor_com_vel = adr[6];
  ix.sensor_ang_mom = adr[7];
  for (const char* name : kLoopConstraints) look.id(mjOBJ_EQUALITY, name);
  for (const char* name : kFootGeoms) look.id(mjOBJ_GEOM, name);

  auto scene = [&](mjtObj type, const char* name) {
    return require_scene ? look.id(type, name) : mj_name2id(m, type, name);
  };
  ix.floor_geom = scene(mjOBJ_GEOM, "floor");
  ix.terrain_geom = scene(mjOBJ_GEOM, "terrain");
  ix.terrain_hfield = scene(mjOBJ_HFIELD, "terrain");
  ix.gantry_eq = scene(mjOBJ_EQUALITY, "gantry");
  const int gantry_body = scene(mjOBJ_BODY, "gantry");
  ix.gantry_mocap = gantry_body >= 0 ? m->body_mocapid[gantry_body] : -1;
  if (require_scene && gantry_body >= 0 && ix.gantry_mocap < 0)
    look.problem("body 'gantry' of the scene must be a mocap body");
  if (!look.ok()) throw ModelError(look.describe(file, model_map));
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
