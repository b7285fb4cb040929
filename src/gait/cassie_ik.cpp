#include "cassie_irl/gait/cassie_ik.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/model/loop_closure.h"
#include "cassie_irl/model/standing_pose.h"

namespace cassie_irl::gait {
namespace {

const char* kSides[2] = {"left", "right"};

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

}  // namespace

CassieIk::CassieIk(const std::string& model_path) {
  model_ = model::loadMjcf(model_path).model;
  data_ = model::makeData(model_.get());
  const mjModel* m = model_.get();
  index_ = model::CassieIndex::resolve(m, false);
  for (int leg = 0; leg < 2; ++leg) {
    const std::string s = kSides[leg];
    for (const char* j :
         {"hip_roll", "hip_yaw", "hip_pitch", "achilles_rod", "knee", "tarsus", "foot_crank", "plantar_rod", "foot"}) {
      const int id = model::requireId(m, mjOBJ_JOINT, s + "_" + j);
      const int n = m->jnt_type[id] == mjJNT_BALL ? 3 : 1;
      for (int k = 0; k < n; ++k) ik_dofs_.push_back(m->jnt_dofadr[id] + k);
    }
    foot_geom_[leg] = model::requireId(m, mjOBJ_GEOM, s + "_foot_collision");
    loops_[leg][0] = model::requireId(m, mjOBJ_EQUALITY, s + "_achilles_rod_loop");
    loops_[leg][1] = model::requireId(m, mjOBJ_EQUALITY, s + "_plantar_rod_loop");
  }
  foot_radius_ = m->geom_size[3 * foot_geom_[0]];
}

Eigen::VectorXd CassieIk::standingQpos() const {
  const std::vector<double> q = model::standingQpos(model_.get(), index_, {0.0, 0.0, 0.4973, -1.1997, -1.5968}, 0.0);
  return Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
}

void CassieIk::setQpos(const Eigen::VectorXd& qpos) const {
  if (qpos.size() != model_->nq) {
    throw InvalidArgument("IK qpos has " + std::to_string(qpos.size()) +
                          " entries; the model has nq = " + std::to_string(model_->nq));
  }
  std::copy(qpos.data(), qpos.data() + qpos.size(), data_->qpos);
  mj_kinematics(model_.get(), data_.get());
  mj_comPos(model_.get(), data_.get());
}

void CassieIk::evaluate(const IkTarget& target, const Eigen::VectorXd& qpos, Eigen::VectorXd* r,
                        Eigen::MatrixXd* J) const {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  setQpos(qpos);
  const int nv = m->nv;
  if (r) r->resize(kRows);
  if (J) J->setZero(kRows, nv);
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jp(3, nv), jr(3, nv), jp2(3, nv);
  for (int leg = 0; leg < 2; ++leg) {
    const int row = leg * kRowsPerLeg;
    const int site = index_.foot_site[leg];
    const int body = index_.foot_body[leg];
    const Eigen::Map<const Eigen::Vector3d> p(d->site_xpos + 3 * site);
    // heel-to-toe direction: minus the capsule axis (the capsule runs toe -> heel)
    const mjtNum* gm = d->geom_xmat + 9 * foot_geom_[leg];
    const Eigen::Vector3d u(-gm[2], -gm[5], -gm[8]);
    const double sh = std::sin(target.feet[leg].heading), ch = std::cos(target.feet[leg].heading);
    if (r) {
      r->segment<3>(row) = p - target.feet[leg].position;
      (*r)(row + 3) = u.z();
      (*r)(row + 4) = u.x() * sh - u.y() * ch;
    }
    if (J) {
      mj_jacSite(m, d, jp.data(), nullptr, site);
      mj_jacBody(m, d, nullptr, jr.data(), body);
      J->block(row, 0, 3, nv) = jp;
      const Eigen::MatrixXd du = -skew(u) * jr;  // u' = w x u
      J->row(row + 3) = du.row(2);
      J->row(row + 4) = sh * du.row(0) - ch * du.row(1);
    }
    for (int k = 0; k < 2; ++k) {
      const int eq = loops_[leg][k];
      mjtNum p1[3], p2[3];
      model::connectAnchors(m, d, eq, p1, p2);
      const int lrow = row + 5 + 3 * k;
      if (r) {
        for (int a = 0; a < 3; ++a) (*r)(lrow + a) = p1[a] - p2[a];
      }
      if (J) {
        model::connectJacobian(m, d, eq, p1, p2, jp.data(), jp2.data());
        J->block(lrow, 0, 3, nv) = jp;
      }
    }
  }
}

Eigen::VectorXd CassieIk::residual(const IkTarget& target, const Eigen::VectorXd& qpos) const {
  Eigen::VectorXd r;
  evaluate(target, qpos, &r, nullptr);
  return r;
}

Eigen::MatrixXd CassieIk::jacobian(const IkTarget& target, const Eigen::VectorXd& qpos) const {
  Eigen::MatrixXd J;
  evaluate(target, qpos, nullptr, &J);
  return J;
}

IkResult CassieIk::solve(const IkTarget& target, Eigen::VectorXd& qpos, const IkOptions& opt) const {
  const mjModel* m = model_.get();
  setQpos(qpos);  // checks the size
  // the pelvis is placed exactly; the springs stay at rest
  qpos.segment<3>(index_.pelvis_qpos) = target.pelvis_position;
  const Eigen::Quaterniond qn = target.pelvis_orientation.normalized();
  qpos.segment<4>(index_.pelvis_qpos + 3) << qn.w(), qn.x(), qn.y(), qn.z();
  for (int leg = 0; leg < 2; ++leg) {
    qpos(m->jnt_qposadr[model::requireId(m, mjOBJ_JOINT, std::string(kSides[leg]) + "_shin")]) = 0.0;
    qpos(m->jnt_qposadr[model::requireId(m, mjOBJ_JOINT, std::string(kSides[leg]) + "_heel_spring")]) = 0.0;
  }
  const int nf = static_cast<int>(ik_dofs_.size());
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  std::vector<mjtNum> dq(m->nv);
  IkResult result;
  for (int it = 0; it <= opt.max_iterations; ++it) {
    evaluate(target, qpos, &r, &J);
    result.iterations = it;
    if (r.lpNorm<Eigen::Infinity>() < opt.tolerance) {
      result.converged = true;
      break;
    }
    if (it == opt.max_iterations) break;
    Eigen::MatrixXd Jf(kRows, nf);
    for (int f = 0; f < nf; ++f) Jf.col(f) = J.col(ik_dofs_[f]);
    Eigen::MatrixXd A = Jf.transpose() * Jf;
    A.diagonal().array() += opt.damping;
    Eigen::VectorXd step = A.ldlt().solve(-Jf.transpose() * r);
    const double big = step.lpNorm<Eigen::Infinity>();
    if (big > opt.max_step) step *= opt.max_step / big;
    std::fill(dq.begin(), dq.end(), 0.0);
    for (int f = 0; f < nf; ++f) dq[ik_dofs_[f]] = step(f);
    mj_integratePos(m, qpos.data(), dq.data(), 1.0);
    // project onto the joint limits
    for (int j = 0; j < m->njnt; ++j) {
      if (!m->jnt_limited[j] || m->jnt_type[j] != mjJNT_HINGE) continue;
      double& q = qpos(m->jnt_qposadr[j]);
      q = std::clamp(q, m->jnt_range[2 * j], m->jnt_range[2 * j + 1]);
    }
  }
  for (int leg = 0; leg < 2; ++leg) {
    const int row = leg * kRowsPerLeg;
    result.foot_position_error = std::max(result.foot_position_error, r.segment<3>(row).norm());
    result.foot_orientation_error =
        std::max({result.foot_orientation_error, std::asin(std::min(1.0, std::abs(r(row + 3)))),
                  std::asin(std::min(1.0, std::abs(r(row + 4))))});
    result.loop_violation =
        std::max({result.loop_violation, r.segment<3>(row + 5).norm(), r.segment<3>(row + 8).norm()});
  }
  for (int j = 0; j < m->njnt; ++j) {
    if (!m->jnt_limited[j] || m->jnt_type[j] != mjJNT_HINGE) continue;
    const double q = qpos(m->jnt_qposadr[j]);
    if (q < m->jnt_range[2 * j] - 1e-9 || q > m->jnt_range[2 * j + 1] + 1e-9) result.within_limits = false;
  }
  return result;
}

Eigen::VectorXd CassieIk::velocity(const IkTarget& target, const Eigen::VectorXd& qpos,
                                   const Eigen::Vector3d& pelvis_linear, const Eigen::Vector3d& pelvis_angular,
                                   const std::array<Eigen::Vector3d, 2>& foot_velocity) const {
  const mjModel* m = model_.get();
  const Eigen::MatrixXd J = jacobian(target, qpos);
  Eigen::VectorXd qvel = Eigen::VectorXd::Zero(m->nv);
  qvel.segment<3>(index_.pelvis_dof) = pelvis_linear;
  qvel.segment<3>(index_.pelvis_dof + 3) = pelvis_angular;
  // task rates: feet move with their targets; sole level, heading and loops stay put
  Eigen::VectorXd rate = Eigen::VectorXd::Zero(kRows);
  for (int leg = 0; leg < 2; ++leg) rate.segment<3>(leg * kRowsPerLeg) = foot_velocity[leg];
  rate -= J * qvel;  // what the pelvis motion already contributes
  const int nf = static_cast<int>(ik_dofs_.size());
  Eigen::MatrixXd Jf(kRows, nf);
  for (int f = 0; f < nf; ++f) Jf.col(f) = J.col(ik_dofs_[f]);
  Eigen::MatrixXd A = Jf.transpose() * Jf;
  A.diagonal().array() += 1e-10;
  const Eigen::VectorXd v = A.ldlt().solve(Jf.transpose() * rate);
  for (int f = 0; f < nf; ++f) qvel(ik_dofs_[f]) = v(f);
  return qvel;
}

Eigen::Vector3d CassieIk::com(const Eigen::VectorXd& qpos) const {
  setQpos(qpos);
  return Eigen::Map<const Eigen::Vector3d>(data_->subtree_com + 3 * index_.pelvis_body);
}

}  // namespace cassie_irl::gait
