// Cassie's motor torques for a given motion: M(q) q-dd + c(q, q-d) split, in least squares with
// minimum norm, into the 10 motor torques, a force at each stance foot point, the forces of the
// closed achilles/plantar loops and the torques of the shin and heel springs. With q-d = q-dd = 0
// and both feet down this is the inverse statics of a standing pose.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>

#include "cassie_irl/model/cassie_index.h"
#include "cassie_irl/model/cassie_layout.h"

namespace cassie_irl::model {

struct InverseDynamicsResult {
  std::array<double, kNumMotors> motor_torque{};       // joint side (N m), order of kMotorNames
  std::array<Eigen::Vector3d, kNumLegs> foot_force{};  // ground on foot, world frame (N); zero in swing
  double residual = 0.0;  // |A x - b| (N, N m): what no split of the allowed forces can supply
};

// d->qpos, d->qvel and qacc (nv values) describe the motion; d is scratch (its kinematics are
// left at that state). stance[leg] lets the ground push on that foot; foot_moments adds the
// moments a line foot can take about the world y (heel-toe pressure shift) and z axes (friction).
// The split is regularised (ridge 1e-6) so that double support, a closed chain through the
// ground, has a unique finite answer.
InverseDynamicsResult cassieInverseDynamics(const mjModel* m, mjData* d, const CassieIndex& ix,
                                            const Eigen::VectorXd& qacc, const std::array<bool, kNumLegs>& stance,
                                            bool foot_moments = false);

}  // namespace cassie_irl::model
