#include "cassie_irl/sim/cassie_sim.h"

#include <algorithm>
#include <cmath>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/model/loop_closure.h"

namespace cassie_irl::sim {
namespace {

using model::kNumJoints;
using model::kNumLegs;
using model::kNumMotors;

// the state joints a leg's motors drive, per leg [hip roll, hip yaw, hip pitch, knee, foot]
MotorArray mirroredMotors(const std::array<double, 5>& left) {
  MotorArray q{};
  for (std::size_t i = 0; i < 5; ++i) {
    q[i] = left[i];
    q[5 + i] = (i < 2) ? -left[i] : left[i];  // roll and yaw mirror through the sagittal plane
  }
  return q;
}

void setGeomEnabled(mjModel* m, int geom, bool enabled) {
  if (geom < 0) return;
  m->geom_contype[geom] = enabled ? 8 : 0;
  m->geom_conaffinity[geom] = enabled ? 15 : 0;
  m->geom_rgba[4 * geom + 3] = enabled ? 1.0f : 0.0f;
}

}  // namespace

CassieSim::CassieSim(const SimConfig& config)
    : config_(config), motors_(config.motor), noise_rng_(config.noise.seed) {
  if (config_.control_steps < 1) {
    throw ConfigError("control_steps must be >= 1, got " + std::to_string(config_.control_steps));
  }
  model::LoadedModel loaded = model::loadMjcf(resolvePath(config_.model_path));
  model_ = std::move(loaded.model);
  index_ = model::CassieIndex::resolve(model_.get(), /*require_scene=*/true);
  data_ = model::makeData(model_.get());
  terrain_type_ = terrainFromName(config_.terrain);
  computeStandingQpos();
  applyTerrain();
  reset();
}

void CassieSim::computeStandingQpos() {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_resetData(m, d);
  mjtNum* qpos = d->qpos + index_.pelvis_qpos;
  qpos[0] = 0.0, qpos[1] = 0.0, qpos[2] = 1.0;
  qpos[3] = 1.0, qpos[4] = 0.0, qpos[5] = 0.0, qpos[6] = 0.0;
  const MotorArray motors = mirroredMotors(config_.standing.motors);
  for (std::size_t k = 0; k < kNumMotors; ++k) d->qpos[index_.motor_qpos[k]] = motors[k];
  // start the foot four-bar near its parallelogram posture (crank follows the foot, the plantar
  // rod counter-rotates) so the solver lands on the branch inside the crank's joint range
  for (const char* side : {"left", "right"}) {
    const std::string s(side);
    const double foot = d->qpos[m->jnt_qposadr[model::requireId(m, mjOBJ_JOINT, s + "_foot")]];
    d->qpos[m->jnt_qposadr[model::requireId(m, mjOBJ_JOINT, s + "_foot_crank")]] = foot;
    d->qpos[m->jnt_qposadr[model::requireId(m, mjOBJ_JOINT, s + "_plantar_rod")]] = -foot;
  }
  const model::LoopClosureResult closed = model::closeLoops(m, d, model::cassieLoopDofs(m));
  if (closed.max_violation > 1e-6) {
    throw ModelError("cannot close Cassie's achilles/plantar rod loops at the standing pose "
                     "(remaining gap " + std::to_string(closed.max_violation) +
                     " m); check standing.motors in the config is a reachable posture");
  }
  for (int j = 0; j < m->njnt; ++j) {
    const double q = d->qpos[m->jnt_qposadr[j]];
    if (m->jnt_limited[j] && (q < m->jnt_range[2 * j] - 1e-6 || q > m->jnt_range[2 * j + 1] + 1e-6)) {
      throw ModelError("the standing pose puts joint '" + std::string(mj_id2name(m, mjOBJ_JOINT, j)) +
                       "' at " + std::to_string(q) + " rad, outside its range; check standing.motors");
    }
  }
  // put the lowest point of the foot capsules on z = 0 (plus the clearance)
  mj_kinematics(m, d);
  double lowest = 1e9;
  for (std::size_t l = 0; l < kNumLegs; ++l) {
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != index_.foot_body[l] || m->geom_contype[g] == 0) continue;
      const mjtNum* c = d->geom_xpos + 3 * g;
      const mjtNum* axis = d->geom_xmat + 9 * g;  // column 3 is the capsule axis
      const double half = m->geom_size[3 * g + 1];
      const double dz = std::abs(axis[8]) * half;
      lowest = std::min(lowest, c[2] - dz - m->geom_size[3 * g]);
    }
  }
  qpos[2] -= lowest - config_.standing.ground_clearance;
  standing_qpos_.assign(d->qpos, d->qpos + m->nq);
}

void CassieSim::applyTerrain() {
  mjModel* m = model_.get();
  const int h = index_.terrain_hfield;
  const int nrow = m->hfield_nrow[h], ncol = m->hfield_ncol[h];
  heightfield_ = generateTerrain(terrain_type_, nrow, ncol, m->hfield_size[4 * h],
                                 m->hfield_size[4 * h + 1], config_.terrain_config,
                                 config_.terrain_seed);
  const bool flat = terrain_type_ == TerrainType::kFlat;
  setGeomEnabled(m, index_.floor_geom, flat);
  setGeomEnabled(m, index_.terrain_geom, !flat);
  const double cap = flat ? 1.0 : config_.terrain_config.cap(terrain_type_);
  m->hfield_size[4 * h + 2] = cap;
  float* data = m->hfield_data + m->hfield_adr[h];
  for (std::size_t i = 0; i < heightfield_.height.size(); ++i) {
    data[i] = static_cast<float>(heightfield_.height[i] / cap);
  }
}

void CassieSim::setTerrain(const std::string& name, std::uint64_t seed) {
  terrain_type_ = terrainFromName(name);
  config_.terrain = name;
  config_.terrain_seed = seed;
  applyTerrain();
}

void CassieSim::reset(const ResetOptions& options) {
  if (options.terrain || options.terrain_seed) {
    setTerrain(options.terrain.value_or(config_.terrain),
               options.terrain_seed.value_or(config_.terrain_seed));
  }
  mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_resetData(m, d);
  std::copy(standing_qpos_.begin(), standing_qpos_.end(), d->qpos);
  mjtNum* pelvis = d->qpos + index_.pelvis_qpos;
  pelvis[0] = options.x;
  pelvis[1] = options.y;
  pelvis[2] += heightfield_.heightAt(options.x, options.y);
  pelvis[3] = std::cos(options.yaw / 2);
  pelvis[6] = std::sin(options.yaw / 2);
  motors_.reset();
  target_ = standingTarget();
  last_error_.clear();
  m->eq_active[index_.gantry_eq] = 0;
  if (options.on_gantry.value_or(config_.start_on_gantry)) {
    pelvis[2] += config_.gantry_lift;
    mj_kinematics(m, d);
    holdOnGantry();
  }
  mj_forward(m, d);
  snapshot_ = SensorSnapshot{};
  takeSnapshot();
}

PdTarget CassieSim::standingTarget() const {
  return PdTarget::withDefaultGains(mirroredMotors(config_.standing.motors));
}

void CassieSim::setTarget(const PdTarget& target) {
  target.validate();
  target_ = target;
}

bool CassieSim::setTargetSafe(const PdTarget& target) noexcept {
  try {
    setTarget(target);
    return true;
  } catch (const std::exception& e) {
    last_error_ = e.what();
    target_ = PdTarget::damping();
    return false;
  }
}

void CassieSim::holdOnGantry() {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  const int mocap = index_.gantry_mocap;
  const mjtNum* pelvis = d->qpos + index_.pelvis_qpos;
  mju_copy3(d->mocap_pos + 3 * mocap, pelvis);
  mju_copy4(d->mocap_quat + 4 * mocap, pelvis + 3);
  m->eq_active[index_.gantry_eq] = 1;
  snapshot_.on_gantry = true;
}

void CassieSim::releaseGantry() {
  model_->eq_active[index_.gantry_eq] = 0;
  snapshot_.on_gantry = false;
}

bool CassieSim::onGantry() const { return model_->eq_active[index_.gantry_eq] != 0; }

StepStatus CassieSim::stepControl() { return stepPhysics(config_.control_steps); }

StepStatus CassieSim::stepPhysics(int n) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const int bad_before = d->warning[mjWARN_BADQACC].number;
  for (int i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < kNumMotors; ++k) {
      q_motor_[k] = d->qpos[index_.motor_qpos[k]];
      qd_motor_[k] = d->qvel[index_.motor_dof[k]];
    }
    motors_.update(target_, q_motor_.data(), qd_motor_.data(), ctrl_.data());
    for (std::size_t k = 0; k < kNumMotors; ++k) d->ctrl[index_.motor_actuator[k]] = ctrl_[k];
    mj_step(m, d);
  }
  StepStatus status = StepStatus::kOk;
  if (d->warning[mjWARN_BADQACC].number > bad_before || !stateFinite()) {
    last_error_ = "the simulation became unstable (" + model::describeWarnings(d) +
                  "); MuJoCo reset the state. Reset the episode.";
    status = StepStatus::kUnstable;
  }
  snapshot_.step += 1;
  takeSnapshot();
  return status;
}

bool CassieSim::stateFinite() const {
  const mjData* d = data_.get();
  for (int i = 0; i < model_->nq; ++i) {
    if (!std::isfinite(d->qpos[i])) return false;
  }
  for (int i = 0; i < model_->nv; ++i) {
    if (!std::isfinite(d->qvel[i])) return false;
  }
  return true;
}

void CassieSim::takeSnapshot() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  // mj_step leaves sensors at the start of the last step: refresh them at the current state
  mj_forward(m, d);
  SensorSnapshot& s = snapshot_;
  s.time = d->time;
  s.on_gantry = onGantry();
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    s.q[j] = d->qpos[index_.joint_qpos[j]];
    s.qd[j] = d->qvel[index_.joint_dof[j]];
  }
  s.motor_torque = motors_.deliveredTorque();
  const mjtNum* sd = d->sensordata;
  std::copy_n(sd + index_.sensor_imu_quat, 4, s.imu_orientation.begin());
  std::copy_n(sd + index_.sensor_gyro, 3, s.imu_gyro.begin());
  std::copy_n(sd + index_.sensor_accel, 3, s.imu_accelerometer.begin());
  std::copy_n(sd + index_.sensor_com, 3, s.com_position.begin());
  std::copy_n(sd + index_.sensor_com_vel, 3, s.com_velocity.begin());
  std::copy_n(sd + index_.sensor_ang_mom, 3, s.angular_momentum.begin());
  const mjtNum* pelvis = d->qpos + index_.pelvis_qpos;
  std::copy_n(pelvis, 3, s.pelvis_position.begin());
  std::copy_n(pelvis + 3, 4, s.pelvis_orientation.begin());
  std::copy_n(d->qvel + index_.pelvis_dof, 3, s.pelvis_linear_velocity.begin());
  std::copy_n(d->qvel + index_.pelvis_dof + 3, 3, s.pelvis_angular_velocity.begin());

  // contact wrenches on each foot, about its foot point, in the world frame
  for (std::size_t l = 0; l < kNumLegs; ++l) {
    s.foot_wrench[l].fill(0.0);
    s.foot_touch[l] = sd[index_.sensor_touch[l]];
    std::copy_n(d->site_xpos + 3 * index_.foot_site[l], 3, s.foot_position[l].begin());
  }
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    for (std::size_t l = 0; l < kNumLegs; ++l) {
      const bool is1 = m->geom_bodyid[c.geom1] == index_.foot_body[l];
      const bool is2 = m->geom_bodyid[c.geom2] == index_.foot_body[l];
      if (!is1 && !is2) continue;
      mjtNum local[6], force[3], arm[3], torque[3];
      mj_contactForce(m, d, i, local);
      // contact frame rows: normal (from geom1 to geom2), then the two tangents
      mju_mulMatTVec(force, c.frame, local, 3, 3);
      if (is1) mju_scl3(force, force, -1.0);  // the force on geom1 is the reaction
      mju_sub3(arm, c.pos, d->site_xpos + 3 * index_.foot_site[l]);
      mju_cross(torque, arm, force);
      for (int a = 0; a < 3; ++a) {
        s.foot_wrench[l][a] += force[a];
        s.foot_wrench[l][3 + a] += torque[a];
      }
    }
  }

  if (config_.noise.enabled) {
    std::normal_distribution<double> n(0.0, 1.0);
    for (std::size_t j = 0; j < kNumJoints; ++j) {
      s.q[j] += config_.noise.joint_position * n(noise_rng_);
      s.qd[j] += config_.noise.joint_velocity * n(noise_rng_);
    }
    for (int a = 0; a < 3; ++a) {
      s.imu_gyro[a] += config_.noise.gyro * n(noise_rng_);
      s.imu_accelerometer[a] += config_.noise.accelerometer * n(noise_rng_);
    }
  }
}

}  // namespace cassie_irl::sim
