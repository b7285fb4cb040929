#include "cassie_irl/model/standing_pose.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/model/loop_closure.h"
#include "cassie_irl/model/mujoco_model.h"

namespace cassie_irl::model {

std::array<double, kNumMotors> mirroredMotors(const std::array<double, 5>& left) {
  std::array<double, kNumMotors> q{};
  for (std::size_t i = 0; i < 5; ++i) {
    q[i] = left[i];
    q[5 + i] = (i < 2) ? -left[i] : left[i];  // roll and yaw mirror through the sagittal plane
  }
  return q;
}

void seedFootLinkage(const mjModel* m, mjData* d) {
  for (const char* side : {"left", "right"}) {
    const std::string s(side);
    const double foot = d->qpos[m->jnt_qposadr[requireId(m, mjOBJ_JOINT, s + "_foot")]];
    d->qpos[m->jnt_qposadr[requireId(m, mjOBJ_JOINT, s + "_foot_crank")]] = foot;
    d->qpos[m->jnt_qposadr[requireId(m, mjOBJ_JOINT, s + "_plantar_rod")]] = -foot;
  }
}

std::vector<double> standingQpos(const mjModel* m, const CassieIndex& index, const std::array<double, 5>& left_motors,
                                 double clearance) {
  MjDataPtr data = makeData(m);
  mjData* d = data.get();
  mjtNum* pelvis = d->qpos + index.pelvis_qpos;
  pelvis[2] = 1.0;
  pelvis[3] = 1.0, pelvis[4] = pelvis[5] = pelvis[6] = 0.0;
  const auto motors = mirroredMotors(left_motors);
  for (std::size_t k = 0; k < kNumMotors; ++k) d->qpos[index.motor_qpos[k]] = motors[k];
  seedFootLinkage(m, d);
  const LoopClosureResult closed = closeLoops(m, d, cassieLoopDofs(m));
  if (closed.max_violation > 1e-6) {
    throw ModelError(
        "cannot close Cassie's achilles/plantar rod loops at the standing pose "
        "(remaining gap " +
        std::to_string(closed.max_violation) + " m); check standing.motors in the config is a reachable posture");
  }
  for (int j = 0; j < m->njnt; ++j) {
    const double q = d->qpos[m->jnt_qposadr[j]];
    if (m->jnt_limited[j] && (q < m->jnt_range[2 * j] - 1e-6 || q > m->jnt_range[2 * j + 1] + 1e-6)) {
      throw ModelError("the standing pose puts joint '" + std::string(mj_id2name(m, mjOBJ_JOINT, j)) + "' at " +
                       std::to_string(q) + " rad, outside its range; check standing.motors");
    }
  }
  // put the lowest point of the foot capsules on z = clearance
  mj_kinematics(m, d);
  double lowest = 1e9;
  for (std::size_t l = 0; l < kNumLegs; ++l) {
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != index.foot_body[l] || m->geom_contype[g] == 0) continue;
      const double half = m->geom_size[3 * g + 1];
      const double dz = std::abs(d->geom_xmat[9 * g + 8]) * half;  // capsule axis, world z part
      lowest = std::min(lowest, d->geom_xpos[3 * g + 2] - dz - m->geom_size[3 * g]);
    }
  }
  pelvis[2] -= lowest - clearance;
  return std::vector<double>(d->qpos, d->qpos + m->nq);
}

}  // namespace cassie_irl::model
