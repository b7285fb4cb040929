#include "cassie_irl/env/pelvis_height.h"

#include <algorithm>
#include <cmath>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/model/cassie_layout.h"
#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl::env {

PelvisHeight::PelvisHeight(const std::string& model_path) {
  model::LoadedModel lm = model::loadMjcf(sim::resolvePath(model_path));
  model_ = std::shared_ptr<const mjModel>(lm.model.release(), model::MjModelDeleter());
  data_ = model::makeData(model_.get());
  index_ = model::CassieIndex::resolve(model_.get(), false);
  const char* names[2] = {"left_foot_collision", "right_foot_collision"};
  for (int l = 0; l < 2; ++l) {
    foot_geom_[l] = model::requireId(model_.get(), mjOBJ_GEOM, names[l]);
    if (model_->geom_type[foot_geom_[l]] != mjGEOM_CAPSULE) {
      throw ModelError("model '" + model_path + "': geom '" + names[l] +
                       "' must be the foot's capsule (the pelvis height is measured to its lowest point)");
    }
  }
}

PelvisHeight::PelvisHeight(const PelvisHeight& o)
    : model_(o.model_), data_(model::makeData(o.model_.get())), index_(o.index_), foot_geom_(o.foot_geom_) {}

PelvisHeight& PelvisHeight::operator=(const PelvisHeight& o) {
  if (this != &o) *this = PelvisHeight(o);
  return *this;
}

double PelvisHeight::operator()(const sim::SensorSnapshot& s) const noexcept {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  // the pelvis at the origin with the measured orientation and joint angles
  mjtNum* pelvis = d->qpos + index_.pelvis_qpos;
  pelvis[0] = pelvis[1] = pelvis[2] = 0.0;
  for (int k = 0; k < 4; ++k) pelvis[3 + k] = s.pelvis_orientation[k];
  for (std::size_t j = 0; j < model::kNumJoints; ++j) d->qpos[index_.joint_qpos[j]] = s.q[j];
  mj_kinematics(m, d);
  for (int l = 0; l < 2; ++l) {
    const int g = foot_geom_[l];
    // capsule: axis along the geom's local z, half length size[1], radius size[0]
    const double axis_z = d->geom_xmat[9 * g + 8];
    lowest_[l] = d->geom_xpos[3 * g + 2] - std::abs(axis_z) * m->geom_size[3 * g + 1] - m->geom_size[3 * g];
  }
  const double fl = s.foot_wrench[0][2], fr = s.foot_wrench[1][2];
  int stance;
  if (std::max(fl, fr) >= kStanceForce)
    stance = fl >= fr ? 0 : 1;
  else
    stance = lowest_[0] <= lowest_[1] ? 0 : 1;
  const double h = -lowest_[stance];
  return std::isfinite(h) ? h : 0.0;
}

}  // namespace cassie_irl::env
