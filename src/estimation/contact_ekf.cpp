#include "cassie_irl/estimation/contact_ekf.h"

#include <algorithm>
#include <cmath>
#include <ostream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/yaml_config.h"

namespace cassie_irl::estimation {

namespace {

// error-state blocks
constexpr int kPhi = 0, kV = 3, kP = 6, kBg = 15, kBa = 18;
constexpr int footBlock(std::size_t leg) { return 9 + 3 * static_cast<int>(leg); }

Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d s;
  s << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return s;
}

// SO(3) exponential and its left Jacobian (series near 0: both are smooth there)
Eigen::Matrix3d expSO3(const Eigen::Vector3d& phi) {
  const double t = phi.norm();
  const Eigen::Matrix3d k = skew(phi);
  if (t < 1e-8) return Eigen::Matrix3d::Identity() + k + 0.5 * k * k;
  return Eigen::Matrix3d::Identity() + std::sin(t) / t * k + (1.0 - std::cos(t)) / (t * t) * k * k;
}

Eigen::Matrix3d leftJacobianSO3(const Eigen::Vector3d& phi) {
  const double t = phi.norm();
  const Eigen::Matrix3d k = skew(phi);
  if (t < 1e-8) return Eigen::Matrix3d::Identity() + 0.5 * k + k * k / 6.0;
  return Eigen::Matrix3d::Identity() + (1.0 - std::cos(t)) / (t * t) * k + (t - std::sin(t)) / (t * t * t) * k * k;
}

// re-orthonormalise a rotation that accumulated rounding (every tick multiplies one in)
Eigen::Matrix3d orthonormalize(const Eigen::Matrix3d& r) {
  return Eigen::Quaterniond(r).normalized().toRotationMatrix();
}

bool finite3(const Eigen::Vector3d& v) { return v.allFinite(); }

}  // namespace

// ---------------------------------------------------------------------------------- config

EstimatorConfig loadEstimatorConfig(const std::string& path, std::ostream* log) {
  YAML::Node root = loadYamlFile(path, "the state estimator's settings (config/estimator.yaml)");
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  checkKeys(root,
            {"model_path", "gravity", "gyro_noise", "accel_noise", "estimate_biases", "gyro_bias_walk",
             "accel_bias_walk", "foot_slip", "kinematics_noise", "encoder_noise", "initial_orientation",
             "initial_velocity", "initial_position", "initial_gyro_bias", "initial_accel_bias", "max_dt", "contact"},
            path);
  checkKeys(root["contact"], {"shin_gain", "heel_gain", "force_on", "force_off", "min_ticks"}, path, "contact.");
  EstimatorConfig c;
  if (log) *log << "[estimator config] " << path << "\n";
  readKey(root, "model_path", c.model_path, path, log);
  readKey(root, "gravity", c.gravity, path, log);
  readKey(root, "gyro_noise", c.gyro_noise, path, log);
  readKey(root, "accel_noise", c.accel_noise, path, log);
  readKey(root, "estimate_biases", c.estimate_biases, path, log);
  readKey(root, "gyro_bias_walk", c.gyro_bias_walk, path, log);
  readKey(root, "accel_bias_walk", c.accel_bias_walk, path, log);
  readKey(root, "foot_slip", c.foot_slip, path, log);
  readKey(root, "kinematics_noise", c.kinematics_noise, path, log);
  readKey(root, "encoder_noise", c.encoder_noise, path, log);
  readKey(root, "initial_orientation", c.initial_orientation, path, log);
  readKey(root, "initial_velocity", c.initial_velocity, path, log);
  readKey(root, "initial_position", c.initial_position, path, log);
  readKey(root, "initial_gyro_bias", c.initial_gyro_bias, path, log);
  readKey(root, "initial_accel_bias", c.initial_accel_bias, path, log);
  readKey(root, "max_dt", c.max_dt, path, log);
  const YAML::Node contact = root["contact"];
  readKey(contact, "shin_gain", c.contact.shin_gain, path, log, "contact.");
  readKey(contact, "heel_gain", c.contact.heel_gain, path, log, "contact.");
  readKey(contact, "force_on", c.contact.force_on, path, log, "contact.");
  readKey(contact, "force_off", c.contact.force_off, path, log, "contact.");
  readKey(contact, "min_ticks", c.contact.min_ticks, path, log, "contact.");

  requireAbove(c.gravity, 0.0, 20.0, path, "gravity", "m/s^2");
  requireAbove(c.gyro_noise, 0.0, 1.0, path, "gyro_noise", "rad/s/sqrt(Hz)");
  requireAbove(c.accel_noise, 0.0, 10.0, path, "accel_noise", "m/s^2/sqrt(Hz)");
  requireAbove(c.gyro_bias_walk, 0.0, 1.0, path, "gyro_bias_walk", "rad/s^2/sqrt(Hz)");
  requireAbove(c.accel_bias_walk, 0.0, 10.0, path, "accel_bias_walk", "m/s^3/sqrt(Hz)");
  requireAbove(c.foot_slip, 0.0, 10.0, path, "foot_slip", "m/s/sqrt(Hz)");
  requireAbove(c.kinematics_noise, 0.0, 1.0, path, "kinematics_noise", "m (a standard deviation)");
  requireRange(c.encoder_noise, 0.0, 0.1, path, "encoder_noise", "rad (a standard deviation)");
  requireAbove(c.initial_orientation, 0.0, M_PI, path, "initial_orientation", "rad");
  requireAbove(c.initial_velocity, 0.0, 10.0, path, "initial_velocity", "m/s");
  requireAbove(c.initial_position, 0.0, 100.0, path, "initial_position", "m");
  requireAbove(c.initial_gyro_bias, 0.0, 1.0, path, "initial_gyro_bias", "rad/s");
  requireAbove(c.initial_accel_bias, 0.0, 10.0, path, "initial_accel_bias", "m/s^2");
  requireAbove(c.max_dt, 0.0, 1.0, path, "max_dt", "s");
  requireRange(c.contact.shin_gain, 0.0, 1e5, path, "contact.shin_gain", "N/rad");
  requireRange(c.contact.heel_gain, 0.0, 1e5, path, "contact.heel_gain", "N/rad");
  requireRange(c.contact.force_on, 0.0, 2000.0, path, "contact.force_on", "N");
  requireRange(c.contact.force_off, 0.0, c.contact.force_on, path, "contact.force_off",
               "N (at most contact.force_on: the hysteresis band)");
  requireRange(c.contact.min_ticks, 1, 1000, path, "contact.min_ticks", "ticks");
  if (c.contact.shin_gain + c.contact.heel_gain <= 0.0) {
    throw ConfigError("config '" + path +
                      "': contact.shin_gain and contact.heel_gain are both 0, so no foot could ever be in "
                      "contact; set at least one (N per rad of spring compression)");
  }
  return c;
}

// ---------------------------------------------------------------------------------- input

EstimatorInput inputFromSnapshot(const sim::SensorSnapshot& s, double dt) noexcept {
  EstimatorInput in;
  in.dt = dt;
  in.gyro = Eigen::Vector3d(s.imu_gyro[0], s.imu_gyro[1], s.imu_gyro[2]);
  in.accelerometer = Eigen::Vector3d(s.imu_accelerometer[0], s.imu_accelerometer[1], s.imu_accelerometer[2]);
  in.q = s.q;
  in.qd = s.qd;
  in.has_orientation = true;
  in.imu_orientation =
      Eigen::Quaterniond(s.imu_orientation[0], s.imu_orientation[1], s.imu_orientation[2], s.imu_orientation[3]);
  return in;
}

// ---------------------------------------------------------------------------------- filter

ContactEkf::ContactEkf(const EstimatorConfig& config)
    : config_(config), kin_(config.model_path), detector_(config.contact) {
  imu_in_pelvis_ = kin_.imuInPelvis();
  clear();
}

void ContactEkf::clear() noexcept {
  x_ = State{};
  resetCovariance();
  detector_.reset();
  have_imu_ = false;
  kin_valid_ = false;
  est_ = Estimate{};
  good_x_ = x_;
  good_P_ = P_;
}

void ContactEkf::resetCovariance() noexcept {
  P_.setZero();
  const auto block = [&](int at, double sd) { P_.block<3, 3>(at, at) = sd * sd * Eigen::Matrix3d::Identity(); };
  block(kPhi, config_.initial_orientation);
  block(kV, config_.initial_velocity);
  block(kP, config_.initial_position);
  if (config_.estimate_biases) {
    block(kBg, config_.initial_gyro_bias);
    block(kBa, config_.initial_accel_bias);
  }
}

void ContactEkf::reset(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation,
                       const Eigen::Vector3d& velocity, double velocity_std) noexcept {
  clear();
  if (std::isfinite(velocity_std) && velocity_std > 0.0) {
    P_.block<3, 3>(kV, kV) = velocity_std * velocity_std * Eigen::Matrix3d::Identity();
  }
  x_.R = orientation.normalized().toRotationMatrix();
  // the filter's base is the IMU: p_imu = p_pelvis + R r (the angular velocity term of v is
  // unknown until the first gyro reading; it is a few cm/s at most and the filter absorbs it)
  x_.p = position + x_.R * imu_in_pelvis_;
  x_.v = velocity;
  est_.initialized = true;
  good_x_ = x_;
  good_P_ = P_;
  writeEstimate();
}

void ContactEkf::initializeFrom(const EstimatorInput& in) noexcept {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  if (in.has_orientation && in.imu_orientation.coeffs().allFinite() && in.imu_orientation.norm() > 0.5) {
    R = in.imu_orientation.normalized().toRotationMatrix();
  } else if (finite3(in.accelerometer) && in.accelerometer.norm() > 1.0) {
    // at rest the specific force is +g up in the IMU frame: roll and pitch from it, yaw 0
    const Eigen::Vector3d up = in.accelerometer.normalized();
    R = Eigen::Quaterniond::FromTwoVectors(up, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  x_.R = R;
  x_.v.setZero();
  // the pelvis above the lower foot point, horizontal origin at the pelvis
  double z = 0.0;
  if (kin_.update(in.q)) {
    for (std::size_t l = 0; l < 2; ++l) z = std::min(z, (R * kin_.footPosition(l)).z());
  }
  x_.p = Eigen::Vector3d(0.0, 0.0, -z);
  est_.initialized = true;
}

void ContactEkf::propagate(double dt) noexcept {
  if (!have_imu_ || !(dt > 0.0)) return;
  dt = std::min(dt, config_.max_dt);
  const Eigen::Vector3d g(0.0, 0.0, -config_.gravity);
  const Eigen::Vector3d w = gyro_prev_ - x_.bg;
  const Eigen::Vector3d a = accel_prev_ - x_.ba;
  const Eigen::Matrix3d R0 = x_.R;

  // linearised error dynamics d(xi)/dt = A xi + G w (right-invariant: A is constant but for the
  // bias columns, which carry the adjoint of the current estimate)
  Covariance A = Covariance::Zero();
  A.block<3, 3>(kV, kPhi) = skew(g);
  A.block<3, 3>(kP, kV).setIdentity();
  Eigen::Matrix<double, kDim, 18> G = Eigen::Matrix<double, kDim, 18>::Zero();  // [wg wa wdL wdR wbg wba]
  G.block<3, 3>(kPhi, 0) = -R0;
  G.block<3, 3>(kV, 0) = -skew(x_.v) * R0;
  G.block<3, 3>(kP, 0) = -skew(x_.p) * R0;
  G.block<3, 3>(kV, 3) = -R0;
  for (std::size_t l = 0; l < 2; ++l) {
    if (!x_.active[l]) continue;
    const int f = footBlock(l);
    G.block<3, 3>(f, 0) = -skew(x_.d[l]) * R0;
    G.block<3, 3>(f, 6 + 3 * static_cast<int>(l)) = R0;
  }
  if (config_.estimate_biases) {
    // a bias error enters exactly as the sensor noise does
    A.block<kDim, 3>(0, kBg) = G.block<kDim, 3>(0, 0);
    A.block<kDim, 3>(0, kBa) = G.block<kDim, 3>(0, 3);
    G.block<3, 3>(kBg, 12).setIdentity();
    G.block<3, 3>(kBa, 15).setIdentity();
  }
  Eigen::Matrix<double, 18, 1> qc;
  qc << Eigen::Vector3d::Constant(config_.gyro_noise * config_.gyro_noise),
      Eigen::Vector3d::Constant(config_.accel_noise * config_.accel_noise),
      Eigen::Vector3d::Constant(config_.foot_slip * config_.foot_slip),
      Eigen::Vector3d::Constant(config_.foot_slip * config_.foot_slip),
      Eigen::Vector3d::Constant(config_.gyro_bias_walk * config_.gyro_bias_walk),
      Eigen::Vector3d::Constant(config_.accel_bias_walk * config_.accel_bias_walk);
  // second-order transition (the p <- v <- phi chain matters over a tick), first-order noise
  const Covariance Phi = Covariance::Identity() + A * dt + 0.5 * (A * A) * (dt * dt);
  const Covariance Qd = Phi * G * qc.asDiagonal() * G.transpose() * Phi.transpose() * dt;
  P_ = Phi * P_ * Phi.transpose() + Qd;
  P_ = 0.5 * (P_ + P_.transpose());

  // the mean: rotation exactly, velocity and position with the rotation at the tick's start
  const Eigen::Vector3d acc_world = R0 * a + g;
  x_.R = orthonormalize(R0 * expSO3(w * dt));
  x_.p += x_.v * dt + 0.5 * acc_world * dt * dt;
  x_.v += acc_world * dt;
  est_.time += dt;
}

void ContactEkf::augment(std::size_t l) noexcept {
  const int f = footBlock(l);
  x_.d[l] = x_.p + x_.R * kin_.footPosition(l);
  x_.active[l] = true;
  // the new foot's error is p's error minus R times the kinematic error: it copies p's rows and
  // columns and adds the measurement's covariance
  P_.block<3, kDim>(f, 0) = P_.block<3, kDim>(kP, 0);
  P_.block<kDim, 3>(0, f) = P_.block<kDim, 3>(0, kP);
  const FootJacobian& J = kin_.footJacobian(l);
  const Eigen::Matrix3d cov_fk = config_.encoder_noise * config_.encoder_noise * J * J.transpose() +
                                 config_.kinematics_noise * config_.kinematics_noise * Eigen::Matrix3d::Identity();
  P_.block<3, 3>(f, f) = P_.block<3, 3>(kP, kP) + x_.R * cov_fk * x_.R.transpose();
}

void ContactEkf::marginalize(std::size_t l) noexcept {
  const int f = footBlock(l);
  // marginalising a Gaussian drops its rows and columns; the block stays zero while inactive
  P_.block<3, kDim>(f, 0).setZero();
  P_.block<kDim, 3>(0, f).setZero();
  x_.active[l] = false;
}

void ContactEkf::updateContacts(const EstimatorInput& in) noexcept {
  for (std::size_t l = 0; l < 2; ++l) {
    const bool c = detector_.update(l, in.q[7 * l + 4], kin_.heelSpringDeflection(l));
    if (c && !x_.active[l])
      augment(l);
    else if (!c && x_.active[l])
      marginalize(l);
  }
}

void ContactEkf::correct(const EstimatorInput& in) noexcept {
  (void)in;
  if (!kin_valid_) return;
  // stack the stance feet: z = R y - (d - p) = xi_d - xi_p, H = [.. -I (p) .. I (d) ..]
  constexpr int kMaxRows = 6;
  Eigen::Matrix<double, Eigen::Dynamic, kDim, 0, kMaxRows, kDim> H;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRows, 1> z;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRows, kMaxRows> N;
  int rows = 0;
  for (std::size_t l = 0; l < 2; ++l) rows += x_.active[l] ? 3 : 0;
  if (rows == 0) return;
  H.setZero(rows, kDim);
  z.resize(rows);
  N.setZero(rows, rows);
  int r = 0;
  for (std::size_t l = 0; l < 2; ++l) {
    if (!x_.active[l]) continue;
    H.block<3, 3>(r, kP) = -Eigen::Matrix3d::Identity();
    H.block<3, 3>(r, footBlock(l)).setIdentity();
    z.segment<3>(r) = x_.R * kin_.footPosition(l) - (x_.d[l] - x_.p);
    const FootJacobian& J = kin_.footJacobian(l);
    const Eigen::Matrix3d cov_fk = config_.encoder_noise * config_.encoder_noise * J * J.transpose() +
                                   config_.kinematics_noise * config_.kinematics_noise * Eigen::Matrix3d::Identity();
    N.block<3, 3>(r, r) = x_.R * cov_fk * x_.R.transpose();
    r += 3;
  }
  const Eigen::Matrix<double, kDim, Eigen::Dynamic, 0, kDim, kMaxRows> PHt = P_ * H.transpose();
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRows, kMaxRows> S = H * PHt + N;
  const Eigen::Matrix<double, kDim, Eigen::Dynamic, 0, kDim, kMaxRows> K =
      PHt *
      S.llt().solve(Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRows, kMaxRows>::Identity(rows, rows));
  const Eigen::Matrix<double, kDim, 1> delta = K * z;

  // X <- exp(delta) X on SE_{2+K}(3); the biases add
  const Eigen::Vector3d phi = delta.segment<3>(kPhi);
  const Eigen::Matrix3d dR = expSO3(phi), Jl = leftJacobianSO3(phi);
  x_.R = orthonormalize(dR * x_.R);
  x_.v = dR * x_.v + Jl * delta.segment<3>(kV);
  x_.p = dR * x_.p + Jl * delta.segment<3>(kP);
  for (std::size_t l = 0; l < 2; ++l) {
    if (x_.active[l]) x_.d[l] = dR * x_.d[l] + Jl * delta.segment<3>(footBlock(l));
  }
  if (config_.estimate_biases) {
    x_.bg += delta.segment<3>(kBg);
    x_.ba += delta.segment<3>(kBa);
  }
  // Joseph form: stays symmetric positive semi-definite in floating point
  const Covariance IKH = Covariance::Identity() - K * H;
  P_ = IKH * P_ * IKH.transpose() + K * N * K.transpose();
  P_ = 0.5 * (P_ + P_.transpose());
}

bool ContactEkf::finite() const noexcept {
  if (!x_.R.allFinite() || !finite3(x_.v) || !finite3(x_.p) || !finite3(x_.bg) || !finite3(x_.ba)) return false;
  for (std::size_t l = 0; l < 2; ++l) {
    if (!finite3(x_.d[l])) return false;
  }
  if (!P_.allFinite()) return false;
  for (int i = 0; i < kDim; ++i) {
    if (P_(i, i) < 0.0) return false;
  }
  return true;
}

const Estimate& ContactEkf::update(const EstimatorInput& in) noexcept {
  const bool imu_ok = finite3(in.gyro) && finite3(in.accelerometer);
  const bool joints_ok = kin_.update(in.q);  // leaves the last good kinematics on NaN
  const bool dt_ok = std::isfinite(in.dt) && in.dt >= 0.0;
  est_.input_valid = imu_ok && joints_ok && dt_ok;
  if (!est_.input_valid) ++est_.rejected_inputs;
  if (!est_.initialized) {
    if (!imu_ok || !joints_ok) return est_;  // nothing to start from yet
    initializeFrom(in);
    good_x_ = x_;
    good_P_ = P_;
  }
  kin_valid_ = joints_ok;
  // a bad IMU reading is replaced by the last good one (zero-order hold), a bad dt by none
  propagate(dt_ok ? in.dt : 0.0);
  if (imu_ok) {
    gyro_prev_ = in.gyro;
    accel_prev_ = in.accelerometer;
    have_imu_ = true;
  }
  if (joints_ok) {
    updateContacts(in);
    correct(in);
  }
  if (finite()) {
    est_.healthy = true;
    good_x_ = x_;
    good_P_ = P_;
  } else {
    // the filter diverged numerically: back to the last good state, reported, never thrown
    x_ = good_x_;
    P_ = good_P_;
    est_.healthy = false;
  }
  writeEstimate();
  return est_;
}

void ContactEkf::writeEstimate() noexcept {
  const Eigen::Matrix3d& R = x_.R;
  const Eigen::Vector3d w = have_imu_ ? Eigen::Vector3d(gyro_prev_ - x_.bg) : Eigen::Vector3d::Zero();
  est_.orientation = Eigen::Quaterniond(R).normalized();
  if (est_.orientation.w() < 0.0) est_.orientation.coeffs() *= -1.0;  // the simulator's hemisphere
  est_.position = x_.p - R * imu_in_pelvis_;
  // the pelvis origin moves with the IMU plus the rotation about it: v_o = v - R (w x r)
  est_.linear_velocity = x_.v - R * w.cross(imu_in_pelvis_);
  est_.angular_velocity = w;
  est_.gyro_bias = x_.bg;
  est_.accel_bias = x_.ba;
  for (std::size_t l = 0; l < 2; ++l) {
    est_.contact[l] = x_.active[l];
    est_.contact_force[l] = detector_.force(l);
    est_.foot_position[l] = x_.active[l] ? x_.d[l] : Eigen::Vector3d(x_.p + R * kin_.footPosition(l));
  }
}

void applyEstimate(const Estimate& e, sim::SensorSnapshot& s) noexcept {
  for (int a = 0; a < 3; ++a) {
    s.pelvis_position[a] = e.position[a];
    s.pelvis_linear_velocity[a] = e.linear_velocity[a];
    s.pelvis_angular_velocity[a] = e.angular_velocity[a];
  }
  s.pelvis_orientation = {e.orientation.w(), e.orientation.x(), e.orientation.y(), e.orientation.z()};
  for (std::size_t l = 0; l < 2; ++l) {
    s.foot_wrench[l].fill(0.0);
    s.foot_wrench[l][2] = e.contact_force[l];
    for (int a = 0; a < 3; ++a) s.foot_position[l][a] = e.foot_position[l][a];
  }
}

}  // namespace cassie_irl::estimation
