// Builds the controller a policy node runs, by mode name. Adding a controller is one entry in
// makeController().
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cassie_irl/control/controller.h"
#include "cassie_irl/control/policy_controller.h"
#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl::control {

struct ControllerSpec {
  std::string mode = "stand";  // stand (balancing) | hold (fixed targets, gantry) | policy | imitation
  std::string policy_file;     // mode policy: a network file (policy_network.h)
  sim::StandingPose standing;  // the standing posture (config/sim.yaml standing.motors)
  double action_scale = 0.1;   // mode policy
  double phase_period = 0.8;   // mode policy
  std::string trajectory = "config/gait/walk.traj";  // mode imitation: the reference
  std::string policy_text;                           // mode imitation: the network file's text, instead of policy_file
  int start_phase = 0;                               // mode imitation: the reference sample episodes start on
  std::string model_path = "urdf/cassie.xml";        // mode imitation: the robot (ImitationPolicyConfig)
  std::string model_map;                             // mode imitation: its name map when not the project's model
  bool explore = false;            // mode imitation: sample the stochastic actor (ImitationPolicyConfig::explore)
  std::uint64_t explore_seed = 0;  // mode imitation: its random stream
};

std::vector<std::string> controllerModes();
// throws ConfigError naming the valid modes for an unknown mode, or the policy file's problem
std::unique_ptr<Controller> makeController(const ControllerSpec& spec);

}  // namespace cassie_irl::control
