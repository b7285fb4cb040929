#include "cassie_irl/model/inverse_dynamics.h"

#include <Eigen/Dense>
#include <vector>

#include "cassie_irl/model/loop_closure.h"

namespace cassie_irl::model {

InverseDynamicsResult cassieInverseDynamics(const mjModel* m, mjData* d, const CassieIndex& ix,
                                            const Eigen::VectorXd& qacc, const std::array<bool, kNumLegs>& stance,
                                            bool foot_moments) {
  const int nv = m->nv;
  mj_forward(m, d);
  // b = M q-dd + c: what the allowed forces must supply
  std::copy(qacc.data(), qacc.data() + nv, d->qacc);
  Eigen::VectorXd b(nv);
  mj_rne(m, d, 1, b.data());

  std::vector<Eigen::VectorXd> cols;
  for (std::size_t k = 0; k < kNumMotors; ++k) {
    Eigen::VectorXd c = Eigen::VectorXd::Zero(nv);
    c(ix.motor_dof[k]) = 1.0;
    cols.push_back(c);
  }
  Eigen::Matrix<mjtNum, 3, Eigen::Dynamic, Eigen::RowMajor> j1(3, nv), j2(3, nv);
  for (std::size_t leg = 0; leg < kNumLegs; ++leg) {
    if (!stance[leg]) continue;
    mj_jacSite(m, d, j1.data(), j2.data(), ix.foot_site[leg]);
    for (int a = 0; a < 3; ++a) cols.push_back(j1.row(a).transpose());
    if (foot_moments) {
      for (int a = 1; a < 3; ++a) cols.push_back(j2.row(a).transpose());
    }
  }
  for (int eq = 0; eq < m->neq; ++eq) {
    if (m->eq_type[eq] != mjEQ_CONNECT) continue;
    mjtNum p1[3], p2[3];
    connectAnchors(m, d, eq, p1, p2);
    connectJacobian(m, d, eq, p1, p2, j1.data(), j2.data());
    for (int a = 0; a < 3; ++a) cols.push_back(j1.row(a).transpose());
  }
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_stiffness[j] > 0) {
      Eigen::VectorXd c = Eigen::VectorXd::Zero(nv);
      c(m->jnt_dofadr[j]) = 1.0;
      cols.push_back(c);
    }
  }
  Eigen::MatrixXd A(nv, static_cast<Eigen::Index>(cols.size()));
  for (std::size_t i = 0; i < cols.size(); ++i) A.col(static_cast<Eigen::Index>(i)) = cols[i];
  const Eigen::MatrixXd AtA = A.transpose() * A + 1e-6 * Eigen::MatrixXd::Identity(A.cols(), A.cols());
  const Eigen::VectorXd x = AtA.ldlt().solve(A.transpose() * b);

  InverseDynamicsResult r;
  for (std::size_t k = 0; k < kNumMotors; ++k) r.motor_torque[k] = x(static_cast<Eigen::Index>(k));
  Eigen::Index c = kNumMotors;
  for (std::size_t leg = 0; leg < kNumLegs; ++leg) {
    r.foot_force[leg].setZero();
    if (!stance[leg]) continue;
    r.foot_force[leg] = x.segment<3>(c);
    c += foot_moments ? 5 : 3;
  }
  r.residual = (A * x - b).norm();
  return r;
}

}  // namespace cassie_irl::model
