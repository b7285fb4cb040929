// Placing the robot on a sample of a reference trajectory: how the imitation MDP, sim_bridge's and
// cassie_udp_sim's episodes, and the estimator's evaluations start a walk.
#pragma once

#include <vector>

#include "cassie_irl/gait/reference_trajectory.h"
#include "cassie_irl/sim/cassie_sim.h"

namespace cassie_irl::gait {

// the sample's qpos and qvel (the model's layout: a reference matched to it), holding `target`
// (default: the sample's own command, gait::referenceCommand)
inline void placeOnReference(sim::CassieSim& sim, const ReferenceSample& s, const sim::MotorCommand& target) {
  sim.resetToState(std::vector<double>(s.qpos.data(), s.qpos.data() + s.qpos.size()),
                   std::vector<double>(s.qvel.data(), s.qvel.data() + s.qvel.size()), target);
}
inline void placeOnReference(sim::CassieSim& sim, const ReferenceSample& s) {
  placeOnReference(sim, s, referenceCommand(s));
}

}  // namespace cassie_irl::gait
