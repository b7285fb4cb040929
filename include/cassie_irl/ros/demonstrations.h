// Demonstrations: a rosbag of the graph (CassieState on the state topic, PDTarget on the
// pd_target topic) turned into transitions (s, a, s') of the imitation MDP, for inverse RL.
//
// The reader lives in the ROS layer because decoding a bag needs the ROS message code; what it
// returns is a core ReplayBuffer (observations of env/imitation.h, actions in the policy's
// [-1, 1] units: (PD target - â) / action_scale, reward 0, terminal where the next state ends
// its episode by falling).
#pragma once

#include <string>

#include "cassie_irl/gait/reference_trajectory.h"
#include "cassie_irl/rl/replay_buffer.h"

namespace cassie_irl::graph {

struct DemonstrationReaderConfig {
  std::string state_topic = "/cassie/state";
  std::string target_topic = "/cassie/pd_target";
  std::string trajectory = "config/gait/walk.traj";  // the reference the expert tracked
  std::string model_path = "urdf/cassie.xml";
  int start_phase = 0;        // the reference sample episodes start on (sim_bridge reference_phase)
  double action_scale = 0.25;  // rad per unit of policy output (the expert's)
};

struct DemonstrationStats {
  long transitions = 0;
  long episodes = 0;
  long states = 0, targets = 0;
};

// reads every (state, answering target, next state) triple of each episode into a buffer.
// Throws ConfigError naming the bag and the problem: unreadable bag, no messages on a topic, a
// target answering no recorded state, arrays of the wrong size, a non-finite value.
rl::ReplayBuffer readDemonstrations(const std::string& bag_path, const DemonstrationReaderConfig& config,
                                    DemonstrationStats* stats = nullptr);

}  // namespace cassie_irl::graph
