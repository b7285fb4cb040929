// Closing Cassie's kinematic loops (achilles rod, plantar rod) for a given set of joint angles.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

namespace cassie_irl::model {

struct LoopClosureResult {
  double max_violation = 0.0;  // largest remaining connect-constraint gap (m)
  int iterations = 0;
};

// Adjusts only the dofs listed in free_dofs (for Cassie: tarsus, achilles-rod ball, foot crank,
// plantar rod) by damped Gauss-Newton on MuJoCo's connect-constraint residuals, until every
// active connect constraint closes within tol. Other joints keep their values. Uses d as scratch
// (kinematics are left up to date).
LoopClosureResult closeLoops(const mjModel* m, mjData* d, const std::vector<int>& free_dofs, double tol = 1e-9,
                             int max_iterations = 100);

// world positions of the two anchor points of connect constraint `eq` (kinematics current)
void connectAnchors(const mjModel* m, const mjData* d, int eq, mjtNum p1[3], mjtNum p2[3]);
// the Jacobian (3 x nv, row-major) of the gap p1 - p2 of connect constraint `eq`, from the
// anchors of connectAnchors (needs mj_comPos); scratch holds 3 x nv values
void connectJacobian(const mjModel* m, const mjData* d, int eq, const mjtNum p1[3], const mjtNum p2[3], mjtNum* jac,
                     mjtNum* scratch);

// largest gap of the active connect constraints at the current d->qpos (runs kinematics)
double connectViolation(const mjModel* m, mjData* d);

// the passive loop dofs of Cassie that closeLoops should move: per leg the tarsus, the three
// rotational dofs of the achilles rod, the foot crank and the plantar rod
std::vector<int> cassieLoopDofs(const mjModel* m);

}  // namespace cassie_irl::model
