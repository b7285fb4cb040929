#include "cassie_irl/sim/cassie_sim.h"

#include <Eigen/Dense>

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

// a point mass rigidly added to a body: its mass, centre of mass and principal inertia (the
// combined inertia tensor about the new centre of mass, diagonalised) change
void addPointMass(mjModel* m, int body, double mass, const Eigen::Vector3d& at) {
  const double m0 = m->body_mass[body];
  const Eigen::Vector3d c0(m->body_ipos + 3 * body);
  mjtNum r[9];
  mju_quat2Mat(r, m->body_iquat + 4 * body);
  const Eigen::Matrix3d rot = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r);
  const Eigen::Vector3d principal(m->body_inertia + 3 * body);
  const double total = m0 + mass;
  const Eigen::Vector3d c = (m0 * c0 + mass * at) / total;
  auto shifted = [](double mm, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(mm * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  const Eigen::Matrix3d inertia =
      rot * principal.asDiagonal() * rot.transpose() + shifted(m0, c0 - c) + shifted(mass, at - c);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) *= -1.0;
  mju_mat2Quat(m->body_iquat + 4 * body, axes.data());
  for (int a = 0; a < 3; ++a) {
    m->body_inertia[3 * body + a] = eig.eigenvalues()(a);
    m->body_ipos[3 * body + a] = c(a);
  }
  m->body_mass[body] = total;
}

}  // namespace

CassieSim::CassieSim(const SimConfig& config) : config_(config), motors_(config.motor), noise_rng_(config.noise.seed) {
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
  nominal_ = model::copyModel(model_.get());
  terrain_type_ = terrainFromName(config_.terrain);
  computeStandingQpos();
  applyTerrain();
  setPerturbation(config_.perturbation, config_.noise.seed);
  reset();
}

void CassieSim::setPerturbation(const Perturbation& p, std::uint64_t seed) {
  validatePerturbation(p, "the simulation's perturbation");
  perturbation_ = p;
  sensing_rng_.seed(seed);
  applyModelPerturbation();
  const double dt = physicsTimestep();
  const int delay =
      p.motor_delay < 0 ? config_.motor.delay_steps : static_cast<int>(std::lround(p.motor_delay * 1e-3 / dt));
  motors_.setPerturbation(p.motor_strength, p.pd_gain_scale, delay);
  observation_delay_steps_ = static_cast<int>(std::lround(p.observation_delay * 1e-3 / dt));
}

void CassieSim::applyModelPerturbation() {
  mjModel* m = model_.get();
  const mjModel* n = nominal_.get();
  const Perturbation& p = perturbation_;
  std::copy_n(n->body_mass, m->nbody, m->body_mass);
  std::copy_n(n->body_inertia, 3 * m->nbody, m->body_inertia);
  std::copy_n(n->body_ipos, 3 * m->nbody, m->body_ipos);
  std::copy_n(n->body_iquat, 4 * m->nbody, m->body_iquat);
  std::copy_n(n->geom_friction, 3 * m->ngeom, m->geom_friction);
  std::copy_n(n->jnt_stiffness, m->njnt, m->jnt_stiffness);
  for (int b = 1; b < m->nbody; ++b) {
    m->body_mass[b] *= p.mass_scale;
    for (int a = 0; a < 3; ++a) m->body_inertia[3 * b + a] *= p.mass_scale;
  }
  if (p.payload_mass > 0) {
    addPointMass(m, index_.pelvis_body, p.payload_mass, Eigen::Vector3d(p.payload_x, p.payload_y, p.payload_z));
  }
  // 1 keeps the model's own coefficients; another value is every contact's (MuJoCo takes the
  // larger of the two geoms' coefficients)
  if (p.friction != 1.0) {
    for (int g = 0; g < m->ngeom; ++g) m->geom_friction[3 * g] = p.friction;
  }
  for (int j = 0; j < m->njnt; ++j) m->jnt_stiffness[j] *= p.spring_stiffness;
  // the quantities MuJoCo derives from the masses (subtree masses, the constraint solver's
  // inverse weights), recomputed as the compiler did; also on the way back to the nominal masses
  if (p.changesMass() || mass_changed_) mj_setConst(m, data_.get());
  mass_changed_ = p.changesMass();
}

void CassieSim::push(const Vec3& force, double duration) {
  mjData* d = data_.get();
  const int b = index_.pelvis_body;
  for (int a = 0; a < 3; ++a) {
    d->xfrc_applied[6 * b + a] = std::isfinite(force[a]) ? force[a] : 0.0;
    d->xfrc_applied[6 * b + 3 + a] = 0.0;
  }
  const double steps = std::isfinite(duration) ? duration / physicsTimestep() : 0.0;
  push_steps_left_ = static_cast<int>(std::clamp(std::lround(steps), 1L, 1000000L));
}

void CassieSim::computeStandingQpos() {
  standing_qpos_ =
      model::standingQpos(model_.get(), index_, config_.standing.motors, config_.standing.ground_clearance);
}

void CassieSim::applyTerrain() {
  mjModel* m = model_.get();
  const int h = index_.terrain_hfield;
  const int nrow = m->hfield_nrow[h], ncol = m->hfield_ncol[h];
  heightfield_ = generateTerrain(terrain_type_, nrow, ncol, m->hfield_size[4 * h], m->hfield_size[4 * h + 1],
                                 config_.terrain_config, config_.terrain_seed);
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
    setTerrain(options.terrain.value_or(config_.terrain), options.terrain_seed.value_or(config_.terrain_seed));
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
  push_steps_left_ = 0;
  physics_steps_ = 0;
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
  startObservations();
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
  push_steps_left_ = 0;
  physics_steps_ = 0;
  target_ = target;
  last_error_.clear();
  mj_forward(m, d);
  snapshot_ = SensorSnapshot{};
  startObservations();
  takeSnapshot();
}

void CassieSim::startObservations() {
  pending_.clear();
  if (!perturbation_.changesSensing()) return;
  // this episode's biases: every encoder off by +-encoder_bias, the orientation tilted about a
  // horizontal axis, the velocity estimate off in a horizontal direction
  const Perturbation& p = perturbation_;
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  std::bernoulli_distribution sign(0.5);
  for (double& offset : encoder_offset_) offset = sign(sensing_rng_) ? p.encoder_bias : -p.encoder_bias;
  const double a = angle(sensing_rng_), b = angle(sensing_rng_);
  tilt_axis_ = {std::cos(a), std::sin(a), 0.0};
  velocity_offset_ = {p.velocity_bias * std::cos(b), p.velocity_bias * std::sin(b), 0.0};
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

StepStatus CassieSim::stepPhysics(int n, bool read_sensors) {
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
    ++physics_steps_;
    if (push_steps_left_ > 0 && --push_steps_left_ == 0) {
      std::fill_n(d->xfrc_applied + 6 * index_.pelvis_body, 6, 0.0);
    }
    // a delayed observation: the reading the controller will receive observation_delay later, at
    // the end of a control period
    const int delay = observation_delay_steps_;
    if (delay > 0 &&
        (physics_steps_ + static_cast<std::uint64_t>(delay)) % static_cast<std::uint64_t>(config_.control_steps) == 0) {
      SensorSnapshot reading = snapshot_;
      readSensors(reading);
      pending_.emplace_back(physics_steps_, std::move(reading));
    }
  }
  StepStatus status = StepStatus::kOk;
  if (d->warning[mjWARN_BADQACC].number > bad_before || !stateFinite()) {
    last_error_ = "the simulation became unstable (" + model::describeWarnings(d) +
                  "); MuJoCo reset the state. Reset the episode.";
    status = StepStatus::kUnstable;
  }
  snapshot_.step += 1;
  if (read_sensors)
    takeSnapshot();
  else
    sensors_stale_ = true;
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
  sensors_stale_ = false;
  readSensors(snapshot_);
  if (!perturbation_.changesSensing()) return;
  if (observation_delay_steps_ == 0) {
    observed_ = snapshot_;
  } else {
    if (physics_steps_ == 0) pending_.emplace_back(0, snapshot_);
    // the newest reading at least the delay old (the episode's first before that much time)
    const std::int64_t wanted = static_cast<std::int64_t>(physics_steps_) - observation_delay_steps_;
    while (pending_.size() > 1 && static_cast<std::int64_t>(pending_[1].first) <= wanted) pending_.pop_front();
    observed_ = pending_.front().second;
  }
  perturbObservation(observed_);
}

void CassieSim::perturbObservation(SensorSnapshot& s) {
  const Perturbation& p = perturbation_;
  std::normal_distribution<double> n(0.0, 1.0);
  for (std::size_t j = 0; j < kNumJoints; ++j) {
    s.q[j] += encoder_offset_[j] + (p.encoder_noise > 0 ? p.encoder_noise * n(sensing_rng_) : 0.0);
    if (p.encoder_velocity_noise > 0) s.qd[j] += p.encoder_velocity_noise * n(sensing_rng_);
  }
  if (p.imu_bias > 0 || p.imu_noise > 0) {
    // a small rotation of the estimate, world frame: the bias tilt and the reading's noise
    mjtNum v[3];
    for (int a = 0; a < 3; ++a)
      v[a] = p.imu_bias * tilt_axis_[a] + (p.imu_noise > 0 ? p.imu_noise * n(sensing_rng_) : 0.0);
    const mjtNum angle = mju_normalize3(v);
    if (angle > 0) {
      mjtNum dq[4], out[4];
      mju_axisAngle2Quat(dq, v, angle);
      mju_mulQuat(out, dq, s.pelvis_orientation.data());
      std::copy_n(out, 4, s.pelvis_orientation.begin());
      mju_mulQuat(out, dq, s.imu_orientation.data());
      std::copy_n(out, 4, s.imu_orientation.begin());
    }
  }
  for (int a = 0; a < 3; ++a) {
    if (p.gyro_noise > 0) {
      const double e = p.gyro_noise * n(sensing_rng_);
      s.pelvis_angular_velocity[a] += e;
      s.imu_gyro[a] += e;
    }
    s.pelvis_linear_velocity[a] +=
        velocity_offset_[a] + (p.velocity_noise > 0 ? p.velocity_noise * n(sensing_rng_) : 0.0);
  }
}

void CassieSim::readSensors(SensorSnapshot& s) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  // mj_step leaves sensors at the start of the last step: refresh them at the current state
  mj_forward(m, d);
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
