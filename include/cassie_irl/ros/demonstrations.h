// Demonstrations: a rosbag of the graph (CassieState on the state topic, PDTarget on the
// pd_target topic) turned into transitions (s, a, s') of the imitation MDP, for inverse RL.
//
// The reader lives in the ROS layer because decoding a bag needs the ROS message code; what it
// returns is a core ReplayBuffer (observations of env/imitation.h, actions in the policy's
// [-1, 1] units: (PD target - â) / action_scale, reward 0, terminal where the next state ends
// its episode by falling).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cassie_irl/env/step_pairing.h"
#include "cassie_irl/env/stream_view_factory.h"
#include "cassie_irl/gait/reference_trajectory.h"
#include "cassie_irl/rl/replay_buffer.h"
#include "cassie_irl/sim/cassie_sim.h"

namespace cassie_irl::graph {

struct DemonstrationReaderConfig {
  std::string state_topic = "/cassie/state";
  std::string target_topic = "/cassie/pd_target";
  std::string trajectory = "config/gait/walk.traj";  // the reference the expert tracked
  std::string model_path = "urdf/cassie.xml";
  int start_phase = 0;         // the reference sample episodes start on (sim_bridge reference_phase)
  double action_scale = 0.25;  // rad per unit of policy output (the expert's)
};

// the files of the reader's stream view: the model, the trajectory and start phase above, no env
// config (action_scale above; r_I is not read)
env::StreamViewFiles streamViewFiles(const DemonstrationReaderConfig& c);

struct DemonstrationStats {
  long transitions = 0;
  long episodes = 0;
  long states = 0, targets = 0;
};

// one control step of a recorded stream: the one step type (env/step_pairing.h); this name stays

// every (state, answering target, next state) triple of each episode, in (episode, step) order,
// paired by env::StepPairer (its rules, unbounded): a target answering an episode's last state
// (done) or one whose next state is not in the bag (cut at the end) makes no step; damping (safety
// fallback) targets are skipped; no step is read twice. Throws
// ConfigError naming the bag and the problem: unreadable bag (with `rosbag check` / `rosbag
// reindex` to repair it), a damaged message (its index and topic), no messages on a topic, a
// message of another type on it, a target answering no recorded state, arrays of the wrong size, a
// non-finite value, no complete triple. Only config.state_topic and config.target_topic are used.
std::vector<env::ControlStep> readRecordedSteps(const std::string& bag_path, const DemonstrationReaderConfig& config,
                                                DemonstrationStats* stats = nullptr);

// reads every (state, answering target, next state) triple of each episode into a buffer.
// Throws ConfigError naming the bag and the problem: unreadable bag, no messages on a topic, a
// target answering no recorded state, arrays of the wrong size, a non-finite value, or a value
// beyond float's range (the buffer stores floats), naming the episode and step.
rl::ReplayBuffer readDemonstrations(const std::string& bag_path, const DemonstrationReaderConfig& config,
                                    DemonstrationStats* stats = nullptr);

}  // namespace cassie_irl::graph
