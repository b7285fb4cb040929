#include "cassie_irl/model/loop_closure.h"

#include <Eigen/Dense>
#include <algorithm>
#include <string>

#include "cassie_irl/model/mujoco_model.h"

namespace cassie_irl::model {
void connectAnchors(const mjModel* m, const mjData* d, int eq, mjtNum p1[3], mjtNum p2[3]) {
  // MuJoCo 2.2 keeps a connect's anchor in body 1's frame (eq_data[0..2]) and the matching point
  // in body 2's frame, computed by the compiler at qpos0 (eq_data[3..5])
  const int b1 = m->eq_obj1id[eq], b2 = m->eq_obj2id[eq];
  const mjtNum* data = m->eq_data + eq * mjNEQDATA;
  mju_rotVecMat(p1, data, d->xmat + 9 * b1);
  mju_addTo3(p1, d->xpos + 3 * b1);
  mju_rotVecMat(p2, data + 3, d->xmat + 9 * b2);
  mju_addTo3(p2, d->xpos + 3 * b2);
}

void connectJacobian(const mjModel* m, const mjData* d, int eq, const mjtNum p1[3], const mjtNum p2[3], mjtNum* jac,
                     mjtNum* scratch) {
  mj_jac(m, d, jac, nullptr, p1, m->eq_obj1id[eq]);
  mj_jac(m, d, scratch, nullptr, p2, m->eq_obj2id[eq]);
  for (int i = 0; i < 3 * m->nv; ++i) jac[i] -= scratch[i];
}

double connectViolation(const mjModel* m, mjData* d) {
  mj_kinematics(m, d);
  double worst = 0.0;
  for (int i = 0; i < m->neq; ++i) {
    if (m->eq_type[i] != mjEQ_CONNECT || !m->eq_active[i]) continue;
    mjtNum p1[3], p2[3];
    connectAnchors(m, d, i, p1, p2);
    worst = std::max(worst, mju_dist3(p1, p2));
  }
  return worst;
}

LoopClosureResult closeLoops(const mjModel* m, mjData* d, const std::vector<int>& free_dofs, double tol,
                             int max_iterations) {
  std::vector<int> eqs;
  for (int i = 0; i < m->neq; ++i) {
    if (m->eq_type[i] == mjEQ_CONNECT && m->eq_active[i]) eqs.push_back(i);
  }
  const int nr = 3 * static_cast<int>(eqs.size());
  const int nf = static_cast<int>(free_dofs.size());
  Eigen::MatrixXd J(nr, nf);
  Eigen::VectorXd r(nr);
  std::vector<mjtNum> jac1(3 * m->nv), jac2(3 * m->nv), dq(m->nv, 0.0);
  LoopClosureResult result;
  for (int it = 0; it <= max_iterations; ++it) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    double worst = 0.0;
    for (std::size_t k = 0; k < eqs.size(); ++k) {
      const int i = eqs[k];
      mjtNum p1[3], p2[3];
      connectAnchors(m, d, i, p1, p2);
      connectJacobian(m, d, i, p1, p2, jac1.data(), jac2.data());
      for (int a = 0; a < 3; ++a) {
        r(3 * k + a) = p1[a] - p2[a];
        for (int f = 0; f < nf; ++f) J(3 * k + a, f) = jac1[a * m->nv + free_dofs[f]];
      }
      worst = std::max(worst, mju_dist3(p1, p2));
    }
    result.max_violation = worst;
    result.iterations = it;
    if (worst < tol || it == max_iterations) break;
    // damped least squares keeps the unobservable spin of the ball-jointed rod at rest
    const double lambda = 1e-8;
    Eigen::MatrixXd A = J.transpose() * J;
    A.diagonal().array() += lambda;
    Eigen::VectorXd step = A.ldlt().solve(-J.transpose() * r);
    // a trust region keeps each loop on its branch instead of jumping by whole turns
    const double max_step = 0.2;
    if (step.lpNorm<Eigen::Infinity>() > max_step) step *= max_step / step.lpNorm<Eigen::Infinity>();
    std::fill(dq.begin(), dq.end(), 0.0);
    for (int f = 0; f < nf; ++f) dq[free_dofs[f]] = step(f);
    mj_integratePos(m, d->qpos, dq.data(), 1.0);
  }
  return result;
}

std::vector<int> cassieLoopDofs(const mjModel* m) {
  std::vector<int> dofs;
  for (const char* side : {"left", "right"}) {
    for (const char* joint : {"tarsus", "achilles_rod", "foot_crank", "plantar_rod"}) {
      const int id = requireId(m, mjOBJ_JOINT, std::string(side) + "_" + joint);
      const int n = m->jnt_type[id] == mjJNT_BALL ? 3 : 1;
      for (int k = 0; k < n; ++k) dofs.push_back(m->jnt_dofadr[id] + k);
    }
  }
  return dofs;
}

}  // namespace cassie_irl::model
