// Leg forward kinematics for the state estimator: each foot point (the site "left_foot" /
// "right_foot") relative to the IMU, in the IMU frame, and its Jacobian with respect to the leg's
// seven state joints, from the 14 measured joint angles alone.
//
// The state joints form a serial chain pelvis -> hip roll -> yaw -> pitch -> knee -> shin ->
// tarsus -> foot; the achilles and plantar rods only close loops, so the foot point follows from
// the 14 angles without solving the loops. The model is the project's MuJoCo model: the angles are
// written into a private mjData (pelvis at the origin, identity orientation) and mj_kinematics +
// mj_comPos + mj_jacSite read the answer, so the estimator cannot drift from the simulated robot.
// The IMU (site "imu") is aligned with the pelvis, so the pelvis frame and the IMU frame differ by
// the offset imuInPelvis() alone.
//
// It also recovers the heel spring deflection, which a Cassie does not measure directly: the
// achilles rod is rigid, so given the hip-pitch link and the tarsus (both known from the 14
// angles) the heel spring angle is the one that puts the rod's far anchor at the rod's length from
// its root: a single equation A cos(theta) + B sin(theta) = C, solved in closed form.
//
// No allocation per call; one object is not to be shared between threads (it owns its mjData).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "cassie_irl/model/cassie_index.h"
#include "cassie_irl/model/mujoco_model.h"
#include "cassie_irl/sim/cassie_sim.h"

namespace cassie_irl::estimation {

using FootJacobian = Eigen::Matrix<double, 3, 7>;  // d(foot point)/d(the leg's 7 state joints)

class LegKinematics {
 public:
  // a model with the project's joint, site and rod names (the bare robot or a scene; package-
  // relative path); throws ModelError naming the file and the missing object
  explicit LegKinematics(const std::string& model_path = "urdf/cassie.xml");
  LegKinematics(const LegKinematics& other);
  LegKinematics& operator=(const LegKinematics& other);
  LegKinematics(LegKinematics&&) noexcept = default;
  LegKinematics& operator=(LegKinematics&&) noexcept = default;

  // evaluates both legs at the measured angles (order of model::kJointNames); never throws.
  // Non-finite angles leave the previous results in place and return false.
  bool update(const sim::JointArray& q) noexcept;

  // as of the last update: foot point relative to the IMU, IMU frame (m)
  const Eigen::Vector3d& footPosition(std::size_t leg) const { return foot_[leg]; }
  // its Jacobian with respect to joints 7*leg .. 7*leg+6 (m/rad), IMU frame
  const FootJacobian& footJacobian(std::size_t leg) const { return jac_[leg]; }
  // heel spring deflection from rest (rad), from the rod closure
  double heelSpringDeflection(std::size_t leg) const { return heel_[leg]; }
  // the IMU's position in the pelvis frame (m): the filter's base frame is the IMU
  const Eigen::Vector3d& imuInPelvis() const { return imu_in_pelvis_; }

 private:
  void resolveHeel();
  double solveHeel(std::size_t leg) const noexcept;

  std::shared_ptr<const mjModel> model_;
  model::MjDataPtr data_;
  model::CassieIndex index_;
  std::vector<mjtNum> jacp_;  // 3 x nv, allocated once
  std::array<int, 2> heel_joint_{}, heel_body_{}, rod_body_{};
  std::array<Eigen::Vector3d, 2> heel_anchor_{};  // rod's far end, in the heel spring's frame
  std::array<double, 2> rod_length_{}, heel_rest_{};
  Eigen::Vector3d imu_in_pelvis_ = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, 2> foot_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<FootJacobian, 2> jac_{FootJacobian::Zero(), FootJacobian::Zero()};
  std::array<double, 2> heel_{};
};

}  // namespace cassie_irl::estimation
