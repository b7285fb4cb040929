// Full-body inverse kinematics of Cassie on the project's MuJoCo model.
//
// Given the pelvis pose and, per foot, the foot point's position and heading with the sole level,
// it finds every leg joint (motors, tarsus, achilles-rod ball joint, foot crank, plantar rod)
// with the springs at rest and the four closed loops closed, by damped least squares on MuJoCo
// Jacobians, projecting onto the joint limits after every step.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "cassie_irl/model/cassie_index.h"
#include "cassie_irl/model/mujoco_model.h"

namespace cassie_irl::gait {

struct FootTarget {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // foot point (site) in the world
  double heading = 0.0;                                // yaw of the heel-to-toe direction; the sole is kept level
};

struct IkTarget {
  Eigen::Vector3d pelvis_position = Eigen::Vector3d(0, 0, 1);
  Eigen::Quaterniond pelvis_orientation = Eigen::Quaterniond::Identity();
  std::array<FootTarget, 2> feet;
};

struct IkOptions {
  int max_iterations = 100;
  double tolerance = 1e-9;  // on the largest residual entry (m, or sin of the angle)
  double damping = 1e-6;
  double max_step = 0.2;  // rad per iteration (trust region)
};

struct IkResult {
  bool converged = false;
  int iterations = 0;
  double foot_position_error = 0.0;     // largest foot-point distance (m)
  double foot_orientation_error = 0.0;  // largest sole tilt / heading error (rad)
  double loop_violation = 0.0;          // largest loop gap (m)
  bool within_limits = true;
};

class CassieIk {
 public:
  // residual rows per leg: foot point (3), sole level (1), heading (1), achilles loop (3),
  // plantar loop (3)
  static constexpr int kRowsPerLeg = 11;
  static constexpr int kRows = 2 * kRowsPerLeg;

  explicit CassieIk(const std::string& model_path);

  // solves starting from qpos (size nq), writing the solution back; never throws for an
  // unreachable target: it returns the best reachable pose with converged = false
  IkResult solve(const IkTarget& target, Eigen::VectorXd& qpos, const IkOptions& options = {}) const;
  // velocities (size nv) consistent with the pose: pelvis moving at the given world linear and
  // body angular velocity, feet at the given world velocities, soles level, loops closed
  Eigen::VectorXd velocity(const IkTarget& target, const Eigen::VectorXd& qpos, const Eigen::Vector3d& pelvis_linear,
                           const Eigen::Vector3d& pelvis_angular,
                           const std::array<Eigen::Vector3d, 2>& foot_velocity) const;

  // the residual (kRows) and its Jacobian (kRows x nv) at qpos; exposed for gradient checks
  Eigen::VectorXd residual(const IkTarget& target, const Eigen::VectorXd& qpos) const;
  Eigen::MatrixXd jacobian(const IkTarget& target, const Eigen::VectorXd& qpos) const;

  // the standing pose (closed loops, springs at rest) as an initial guess
  Eigen::VectorXd standingQpos() const;
  // whole-body CoM at qpos
  Eigen::Vector3d com(const Eigen::VectorXd& qpos) const;
  // the dofs the IK moves (per leg: hip roll, yaw, pitch, achilles ball x3, knee, tarsus, crank,
  // plantar rod, foot)
  const std::vector<int>& ikDofs() const { return ik_dofs_; }
  const mjModel* model() const { return model_.get(); }
  const model::CassieIndex& index() const { return index_; }
  // height of the foot point above the ground when the sole is flat on it (capsule radius)
  double footPointHeight() const { return foot_radius_; }

 private:
  void evaluate(const IkTarget& target, const Eigen::VectorXd& qpos, Eigen::VectorXd* r, Eigen::MatrixXd* J) const;
  void setQpos(const Eigen::VectorXd& qpos) const;

  model::MjModelPtr model_;
  model::MjDataPtr data_;  // scratch
  model::CassieIndex index_;
  std::vector<int> ik_dofs_;
  std::array<int, 2> foot_geom_{};             // contact capsule of each foot (axis: toe -> heel)
  std::array<std::array<int, 2>, 2> loops_{};  // connect constraint ids per leg
  double foot_radius_ = 0.0;
};

}  // namespace cassie_irl::gait
