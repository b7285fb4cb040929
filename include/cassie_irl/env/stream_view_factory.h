// The imitation MDP seen from a stream (ImitationStreamView) from its files, in one place: the
// nodes that see the MDP in the graph (graph source, reward_net, feature_attribution), the
// demonstration reader, analyse_reward and their tests.
//
//   env config -> Cassie model -> CassieIndex -> reference trajectory, matched to the model
//   (ReferenceTrajectory::matchModel) -> ImitationStreamView(action_scale, start_phase, r_I)
//
// Relative paths are resolved with sim::resolvePath (the current directory, then the package
// root). Throws the loaders' ConfigError / ModelError, each naming its file, and InvalidArgument
// from the view (a start_phase outside the reference).
#pragma once

#include <memory>
#include <string>

#include "cassie_irl/env/imitation.h"
#include "cassie_irl/gait/reference_trajectory.h"
#include "cassie_irl/model/cassie_index.h"

namespace cassie_irl::env {

// the files of a stream view and the one setting that is in none of them
struct StreamViewFiles {
  std::string model = "urdf/cassie.xml";             // the MJCF the index and the trajectory follow
  std::string trajectory = "config/gait/walk.traj";  // the reference; empty: the env config's
  std::string env_config = "config/imitation.yaml";  // action_scale and r_I's coefficients; empty: none
                                                     // (action_scale below, the default r_I)
  int start_phase = 0;                               // the reference sample episodes start on
  double action_scale = 0.25;                        // only without an env config
};

struct LoadedStreamView {
  ImitationEnvConfig env;  // the env config read (without one: the defaults with files.action_scale)
  std::shared_ptr<const gait::ReferenceTrajectory> reference;  // in the model's layout
  model::CassieIndex index;
  sim::MotorArray lower{}, upper{};  // the motor joints' limits of the model (what ImitationEnv clamps to)
  ImitationStreamView view;
};

LoadedStreamView loadStreamView(const StreamViewFiles& files);

}  // namespace cassie_irl::env
