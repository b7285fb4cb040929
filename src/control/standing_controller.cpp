#include "cassie_irl/control/standing_controller.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "cassie_irl/model/inverse_dynamics.h"
#include "cassie_irl/model/mujoco_model.h"
#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl::control {
namespace {

// the nominal standing pose of the IK with the feet at the origin, pelvis at the given height
gait::IkTarget nominalTarget(const gait::CassieIk& ik, const Eigen::VectorXd& stand, double height) {
  gait::IkTarget t;
  t.pelvis_position = {0, 0, height};
  const model::CassieIndex& ix = ik.index();
  model::MjDataPtr d = model::makeData(ik.model());
  std::copy(stand.data(), stand.data() + stand.size(), d->qpos);
  mj_kinematics(ik.model(), d.get());
  for (int leg = 0; leg < 2; ++leg) {
    const mjtNum* p = d->site_xpos + 3 * ix.foot_site[leg];
    t.feet[leg].position = {p[0] - stand(0), p[1] - stand(1), ik.footPointHeight()};
  }
  return t;
}

}  // namespace

StandingController::StandingController(const StandingControllerConfig& config) : config_(config) {
  ik_ = std::make_unique<gait::CassieIk>(sim::resolvePath(config_.model_path));
  const mjModel* m = ik_->model();
  const model::CassieIndex& ix = ik_->index();
  qpos_ = ik_->standingQpos();
  const gait::IkTarget nominal = nominalTarget(*ik_, qpos_, config_.pelvis_height);
  ik_->solve(nominal, qpos_);
  for (std::size_t k = 0; k < model::kNumMotors; ++k) q_nominal_[k] = qpos_(ix.motor_qpos[k]);

  // inverse statics at the nominal pose: motor torques, foot forces, loop forces and spring
  // torques that balance gravity (least squares, minimum norm)
  model::MjDataPtr d = model::makeData(m);
  std::copy(qpos_.data(), qpos_.data() + qpos_.size(), d->qpos);
  const model::InverseDynamicsResult statics =
      model::cassieInverseDynamics(m, d.get(), ix, Eigen::VectorXd::Zero(m->nv), {true, true});
  tau_ff_ = statics.motor_torque;
}

StandingController::~StandingController() = default;

void StandingController::reset() {
  height_integral_ = 0.0;
  com_integral_.setZero();
  qpos_ = ik_->standingQpos();
}

sim::MotorCommand StandingController::act(const sim::SensorSnapshot& state) noexcept {
  try {
    sim::MotorCommand t = compute(state);
    t.validate();
    return t;
  } catch (...) {
    return sim::MotorCommand::damping();
  }
}

sim::MotorCommand StandingController::compute(const sim::SensorSnapshot& s) {
  const StandingControllerConfig& c = config_;
  const double dt = c.control_dt;
  const Eigen::Vector3d lf(s.foot_position[0].data()), rf(s.foot_position[1].data());
  const Eigen::Vector3d centre = 0.5 * (lf + rf);
  const double ground = 0.5 * (lf.z() + rf.z()) - ik_->footPointHeight();
  const Eigen::Quaterniond q(s.pelvis_orientation[0], s.pelvis_orientation[1], s.pelvis_orientation[2],
                             s.pelvis_orientation[3]);
  const Eigen::Matrix3d R = q.toRotationMatrix();
  // the heading is set by the feet (perpendicular to the line from the right foot to the left):
  // commanding the pelvis and soles to it keeps yaw from drifting
  const Eigen::Vector3d across = lf - rf;
  const double yaw = std::atan2(-across.x(), across.y());
  // roll and pitch of the pelvis in the heading frame
  const Eigen::Matrix3d Rh = Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R;
  const double pitch = std::asin(std::clamp(-Rh(2, 0), -1.0, 1.0));
  const double roll = std::atan2(Rh(2, 1), Rh(2, 2));

  // height of the pelvis above the feet
  const double z = s.pelvis_position[2] - ground;
  const double ez = c.pelvis_height - z;
  height_integral_ = std::clamp(height_integral_ + ez * dt, -c.integral_limit, c.integral_limit);
  const double z_cmd =
      c.pelvis_height + c.height_kp * ez + c.height_ki * height_integral_ - c.height_kd * s.pelvis_linear_velocity[2];

  // CoM over the centre of the feet (in the heading frame)
  const Eigen::Rotation2Dd heading(yaw);
  const Eigen::Vector2d com_rel =
      heading.inverse() * (Eigen::Vector2d(s.com_position[0], s.com_position[1]) - centre.head<2>());
  const Eigen::Vector2d com_vel = heading.inverse() * Eigen::Vector2d(s.com_velocity[0], s.com_velocity[1]);
  const Eigen::Vector2d e_com = Eigen::Vector2d(c.com_x_offset, 0.0) - com_rel;
  com_integral_ = (com_integral_ + e_com * dt).cwiseMax(-c.integral_limit).cwiseMin(c.integral_limit);
  Eigen::Vector2d shift(c.com_kp * e_com.x() + c.com_ki * com_integral_.x() - c.com_kd * com_vel.x(),
                        c.lateral_kp * e_com.y() + c.lateral_ki * com_integral_.y() - c.lateral_kd * com_vel.y());
  shift = shift.cwiseMax(-c.max_shift).cwiseMin(c.max_shift);

  // the commanded pelvis pose relative to the measured feet: where the pelvis sits now, moved by
  // the correction; tilt commanded against the measured tilt
  gait::IkTarget target;
  const Eigen::Vector2d pelvis_now(s.pelvis_position[0], s.pelvis_position[1]);
  const Eigen::Vector2d pelvis_xy = pelvis_now + heading * shift;
  target.pelvis_position = {pelvis_xy.x(), pelvis_xy.y(), ground + z_cmd};
  const double roll_cmd = -(c.tilt_kp * roll + c.tilt_kd * s.pelvis_angular_velocity[0]);
  const double pitch_cmd = -(c.tilt_kp * pitch + c.tilt_kd * s.pelvis_angular_velocity[1]);
  target.pelvis_orientation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(pitch_cmd, Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(roll_cmd, Eigen::Vector3d::UnitX());
  for (int leg = 0; leg < 2; ++leg) {
    target.feet[leg].position = leg == 0 ? lf : rf;
    target.feet[leg].heading = yaw;
  }
  // the IK is warm-started from the measured joints
  const model::CassieIndex& ix = ik_->index();
  for (std::size_t j = 0; j < model::kNumJoints; ++j) qpos_(ix.joint_qpos[j]) = s.q[j];
  gait::IkOptions opt;
  opt.max_iterations = 20;
  opt.tolerance = 1e-6;
  ik_->solve(target, qpos_, opt);

  sim::MotorCommand t;
  for (std::size_t k = 0; k < model::kNumMotors; ++k) {
    t.q[k] = qpos_(ix.motor_qpos[k]);
    t.kp[k] = c.gain_scale * model::motorSpec(k).kp;
    t.kd[k] = c.gain_scale * model::motorSpec(k).kd;
    t.tau_ff[k] = tau_ff_[k];
  }
  // ankle strategy: the foot motors (index 4 of each leg) push the centre of pressure towards
  // the side the CoM leans to
  const double ankle = -(c.ankle_kp * (com_rel.x() - c.com_x_offset) + c.ankle_kd * com_vel.x());
  t.tau_ff[4] += ankle;
  t.tau_ff[9] += ankle;
  // hip strategy: a positive hip-roll torque moves the pelvis towards -y over fixed feet
  const double hip = c.hip_kp * com_rel.y() + c.hip_kd * com_vel.y();
  t.tau_ff[0] += hip;
  t.tau_ff[5] += hip;
  // a positive knee torque lengthens a leg; roll < 0 means the left side is low
  const double level = c.roll_knee_kp * roll + c.roll_knee_kd * s.pelvis_angular_velocity[0];
  t.tau_ff[3] -= level;
  t.tau_ff[8] += level;
  return t;
}

}  // namespace cassie_irl::control
