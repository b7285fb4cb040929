#include "cassie_irl/estimation/leg_kinematics.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/model/cassie_layout.h"
#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl::estimation {

namespace {

Eigen::Vector3d vec(const mjtNum* p) { return Eigen::Vector3d(p[0], p[1], p[2]); }

Eigen::Matrix3d mat(const mjtNum* p) {
  Eigen::Matrix3d r;
  r << p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8];
  return r;
}

constexpr const char* kSide[2] = {"left", "right"};

}  // namespace

LegKinematics::LegKinematics(const std::string& model_path) {
  const std::string file = sim::resolvePackagePath(model_path);
  model::LoadedModel lm = model::loadMjcf(file);
  model_ = std::shared_ptr<const mjModel>(lm.model.release(), model::MjModelDeleter());
  data_ = model::makeData(model_.get());
  index_ = model::CassieIndex::resolve(model_.get(), false);
  jacp_.assign(3 * static_cast<std::size_t>(model_->nv), 0.0);
  const mjModel* m = model_.get();
  const int pelvis_site = model::requireId(m, mjOBJ_SITE, "pelvis_origin");
  if (m->site_bodyid[pelvis_site] != index_.pelvis_body || m->site_bodyid[index_.imu_site] != index_.pelvis_body) {
    throw ModelError("model '" + file + "': the sites 'imu' and 'pelvis_origin' must be on the pelvis body");
  }
  imu_in_pelvis_ = vec(m->site_pos + 3 * index_.imu_site) - vec(m->site_pos + 3 * pelvis_site);
  const mjtNum* iq = m->site_quat + 4 * index_.imu_site;
  if (std::abs(iq[0]) < 1.0 - 1e-9) {
    throw ModelError("model '" + file + "': the 'imu' site is rotated against the pelvis; the estimator assumes " +
                     "the IMU is aligned with the pelvis (remove the site's quat, or rotate the readings first)");
  }
  resolveHeel();
  // the pelvis at the origin, identity orientation: world coordinates are pelvis coordinates
  mjtNum* pelvis = data_->qpos + index_.pelvis_qpos;
  pelvis[0] = pelvis[1] = pelvis[2] = 0.0;
  pelvis[3] = 1.0;
  pelvis[4] = pelvis[5] = pelvis[6] = 0.0;
}

LegKinematics::LegKinematics(const LegKinematics& o)
    : model_(o.model_),
      data_(model::makeData(o.model_.get())),
      index_(o.index_),
      jacp_(o.jacp_),
      heel_joint_(o.heel_joint_),
      heel_body_(o.heel_body_),
      rod_body_(o.rod_body_),
      heel_anchor_(o.heel_anchor_),
      rod_length_(o.rod_length_),
      heel_rest_(o.heel_rest_),
      imu_in_pelvis_(o.imu_in_pelvis_),
      foot_(o.foot_),
      jac_(o.jac_),
      heel_(o.heel_) {
  std::copy_n(o.data_->qpos, model_->nq, data_->qpos);
}

LegKinematics& LegKinematics::operator=(const LegKinematics& o) {
  if (this != &o) *this = LegKinematics(o);
  return *this;
}

void LegKinematics::resolveHeel() {
  const mjModel* m = model_.get();
  for (int l = 0; l < 2; ++l) {
    const std::string side = kSide[l];
    heel_joint_[l] = model::requireId(m, mjOBJ_JOINT, side + "_heel_spring");
    heel_body_[l] = m->jnt_bodyid[heel_joint_[l]];
    rod_body_[l] = model::requireId(m, mjOBJ_BODY, side + "_achilles_rod_link");
    const int eq = model::requireId(m, mjOBJ_EQUALITY, side + "_achilles_rod_loop");
    if (m->eq_type[eq] != mjEQ_CONNECT || m->eq_obj1id[eq] != rod_body_[l] || m->eq_obj2id[eq] != heel_body_[l]) {
      throw ModelError("model: equality '" + side + "_achilles_rod_loop' must be a connect from '" + side +
                       "_achilles_rod_link' to the heel spring's body (the rod closure the heel deflection is "
                       "solved from)");
    }
    const mjtNum* e = m->eq_data + mjNEQDATA * eq;
    // the anchor is given in the rod's frame, whose origin is the rod's ball joint: its distance
    // is the rod length; MuJoCo's compiler stores the same point in the heel spring's frame next
    heel_anchor_[l] = vec(e + 3);
    rod_length_[l] = vec(e).norm();
    heel_rest_[l] = m->qpos_spring[m->jnt_qposadr[heel_joint_[l]]];
  }
}

double LegKinematics::solveHeel(std::size_t l) const noexcept {
  const mjData* d = data_.get();
  // the heel spring at rest (qpos of the private data holds its rest angle): the anchor P0 rotates
  // about the joint axis u through c; find theta with |P(theta) - s| = L, s the rod root
  const Eigen::Vector3d c = vec(d->xanchor + 3 * heel_joint_[l]);
  const Eigen::Vector3d u = vec(d->xaxis + 3 * heel_joint_[l]).normalized();
  const Eigen::Vector3d p0 = vec(d->xpos + 3 * heel_body_[l]) + mat(d->xmat + 9 * heel_body_[l]) * heel_anchor_[l];
  const Eigen::Vector3d s = vec(d->xpos + 3 * rod_body_[l]);
  const Eigen::Vector3d r = p0 - c;
  const Eigen::Vector3d r_par = u.dot(r) * u;
  const Eigen::Vector3d r_perp = r - r_par;
  const Eigen::Vector3d w = c + r_par - s;
  const double a = 2.0 * w.dot(r_perp);
  const double b = 2.0 * w.dot(u.cross(r_perp));
  const double cc = rod_length_[l] * rod_length_[l] - w.squaredNorm() - r_perp.squaredNorm();
  const double rho = std::hypot(a, b);
  if (!(rho > 1e-12)) return 0.0;
  const double alpha = std::atan2(b, a);
  const double beta = std::acos(std::clamp(cc / rho, -1.0, 1.0));
  // two closures: the physical one is the one near the rest angle
  auto wrap = [](double x) { return std::remainder(x, 2.0 * M_PI); };
  const double t1 = wrap(alpha + beta), t2 = wrap(alpha - beta);
  return std::abs(t1) <= std::abs(t2) ? t1 : t2;
}

bool LegKinematics::update(const sim::JointArray& q) noexcept {
  for (double v : q) {
    if (!std::isfinite(v)) return false;
  }
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  for (std::size_t j = 0; j < model::kNumJoints; ++j) d->qpos[index_.joint_qpos[j]] = q[j];
  for (int l = 0; l < 2; ++l) d->qpos[m->jnt_qposadr[heel_joint_[l]]] = heel_rest_[l];
  mj_kinematics(m, d);
  mj_comPos(m, d);  // cdof, which mj_jacSite uses
  const Eigen::Vector3d imu = vec(d->site_xpos + 3 * index_.imu_site);
  for (std::size_t l = 0; l < 2; ++l) {
    const int site = index_.foot_site[l];
    foot_[l] = vec(d->site_xpos + 3 * site) - imu;
    mj_jacSite(m, d, jacp_.data(), nullptr, site);
    for (int k = 0; k < 7; ++k) {
      const int dof = index_.joint_dof[7 * l + static_cast<std::size_t>(k)];
      for (int a = 0; a < 3; ++a) jac_[l](a, k) = jacp_[static_cast<std::size_t>(a) * m->nv + dof];
    }
    heel_[l] = solveHeel(l);
  }
  return true;
}

}  // namespace cassie_irl::estimation
