// Cassie's standing configuration: motor angles given, springs at rest, loops closed, feet on
// the ground.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

#include "cassie_irl/model/cassie_index.h"

namespace cassie_irl::model {

// motor angles of both legs from the left leg's [hip roll, yaw, pitch, knee, foot]; the right
// leg mirrors roll and yaw through the sagittal plane
std::array<double, kNumMotors> mirroredMotors(const std::array<double, 5>& left);

// the full qpos (size nq) of the standing pose at the origin, pelvis upright, the lowest foot
// point `clearance` above z = 0. Throws ModelError when the loops cannot close or a joint ends
// outside its range.
std::vector<double> standingQpos(const mjModel* m, const CassieIndex& index, const std::array<double, 5>& left_motors,
                                 double clearance);

// seeds the foot four-bar (crank follows the foot, the plantar rod counter-rotates) so loop
// closure lands on the branch inside the crank's range; call before closeLoops
void seedFootLinkage(const mjModel* m, mjData* d);

}  // namespace cassie_irl::model
