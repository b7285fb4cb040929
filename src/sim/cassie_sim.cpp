#include "cassie_irl/sim/cassie_sim.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/model/standing_pose.h"

namespace cassie_irl::sim {
namespace {

using model::kNumJoints;
using model::kNumLegs;
using model::kNumMotors;

using model::mirroredMotors;

void setGeomEnabled(mjModel* m, int geom, bool enabled) {
  if (geom < 0) return;
  m->geom_contype[geom] = enabled ? 8 : 0;
  m->geom_conaffinity[geom] = enabled ? 15 : 0;
  m->geom_rgba[4 * geom + 3] = enabled ? 1.0f : 0.0f;
}

// mj_step without the sensors: they are read once per control period, in takeSnapshot(), by a
// full mj_forward. Evaluating them at all 60 physics steps cost 13-15 % of the step (measured);
// the dynamics are unchanged. Euler is the integrator of the project's model.
void physicsStep(const mjModel* m, mjData* d) {
  if (m->opt.integrator != mjINT_EULER) {
    mj_step(m, d);
    return;
  }
  mj_checkPos(m, d);
  mj_checkVel(m, d);
  mj_forwardSkip(m, d, mjSTAGE_NONE, /*skipsensor=*/1);
  mj_checkAcc(m, d);
  mj_Euler(m, d);
}

}  // namespace

CassieSim::CassieSim(const SimConfig& config)
    : config_(config), motors_(config.motor), noise_rng_(config.noise.seed) {
  if (config_.control_steps < 1) {
    throw ConfigError("control_steps must be >= 1, got " + std::to_string(config_.control_steps));
  }
  // model_path comes from a config file: package-relative; a foreign model is adapted first
  model_file_ = simModelFile(config_);
  model::LoadedModel loaded = model::loadMjcf(model_file_);
  model_ = std::move(loaded.model);
  index_ = model::CassieIndex::resolve(
      model_.get(), /*require_scene=*/true,
      config_.model_map.empty() ? model_file_ : model_file_ + " (adapted from " + config_.model_path + ")",
      config_.model_map);
  data_ = model::makeData(model_.get());
  terrain_type_ = terrainFromName(config_.terrain);
  computeStandingQpos();
  applyTerrain();
  reset();
}

void CassieSim::computeStandingQpos() {
  standing_qpos_ = model::standingQpos(model_.get(), index_, config_.standing.motors,
                                       config_.standing.ground_clearance);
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

void CassieSim::resetToState(const std::vector<double>& qpos, const std::vector<double>& qvel,
                             const MotorCommand& target) {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  if (qpos.size() != static_cast<std::size_t>(m->nq) || qvel.size() != static_cast<std::size_t>(m->nv)) {
    throw InvalidArgument("resetToState needs qpos of size " + std::to_string(m->nq) + " and qvel of size " +
                          std::to_string(m->nv) + ", got " + std::to_string(qpos.size()) + " and " +
                          std::to_string(qvel.size()));
  }
  for (double v : qpos) {
    if (!std::isfinite(v)) throw InvalidArgument("resetToState: qpos holds a non-finite value");
  }
  for (double v : qvel) {
    if (!std::isfinite(v)) throw InvalidArgument("resetToState: qvel holds a non-finite value");
  }
  target.validate();
  mj_resetData(m, d);
  std::copy(qpos.begin(), qpos.end(), d->qpos);
  std::copy(qvel.begin(), qvel.end(), d->qvel);
  mjtNum* pelvis = d->qpos + index_.pelvis_qpos;
  pelvis[2] += heightfield_.heightAt(pelvis[0], pelvis[1]);
  m->eq_active[index_.gantry_eq] = 0;
  motors_.reset();
  target_ = target;
  last_error_.clear();
  mj_forward(m, d);
  snapshot_ = SensorSnapshot{};
  takeSnapshot();
}

MotorCommand CassieSim::standingTarget() const {
  return MotorCommand::withDefaultGains(mirroredMotors(config_.standing.motors));
}

void CassieSim::setTarget(const MotorCommand& target) {
  target.validate();
  target_ = target;
}

bool CassieSim::setTargetSafe(const MotorCommand& target) noexcept {
  try {
    setTarget(target);
    return true;
  } catch (const std::exception& e) {
    last_error_ = e.what();
    target_ = MotorCommand::damping();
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
    if (profiling_) {
      const auto t0 = std::chrono::steady_clock::now();
      physicsStep(m, d);
      mj_step_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    } else {
      physicsStep(m, d);
    }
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
