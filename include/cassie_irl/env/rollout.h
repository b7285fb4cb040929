// One episode of a deterministic imitation policy (a network whose outputs times action_scale are
// the residual delta-a) on the imitation MDP: the loop eval_imitation, eval_robustness and the
// tests share.
#pragma once

#include <functional>
#include <string>

#include "cassie_irl/control/policy_network.h"
#include "cassie_irl/env/imitation.h"

namespace cassie_irl::env {

struct EpisodeSummary {
  int length = 0;                               // control steps
  bool fell = false;                            // ended before the time limit (a fall, r_I below min_reward, unstable)
  std::string ended = "time limit";             // "fell (pelvis low)", "r_I below min_reward", "simulation unstable"
  double r_i = 0.0;                             // episodic r_I (the sum of its per-step values)
  double joint = 0.0, com = 0.0, orient = 0.0;  // the sums of its three terms
  double speed = 0.0;                           // forward CoM speed over the episode (m/s)
  double lateral_drift = 0.0;                   // |y| of the CoM at the end minus at the start (m)
  double meanReward() const { return length > 0 ? r_i / length : 0.0; }
};

// resets env and runs until the episode ends; `on_step` (optional) sees every step after it ran
EpisodeSummary runEpisode(ImitationEnv& env, const control::PolicyNetwork& network, double action_scale,
                          const std::function<void(const StepResult&)>& on_step = {});

}  // namespace cassie_irl::env
