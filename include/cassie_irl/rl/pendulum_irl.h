// The ground-truth check of inverse RL on the pendulum, shared by the test suite and the
// ipmd_pendulum program: a SAC expert on the true reward, its demonstrations, then IPMD under a
// setting, scored under the true reward and by the correlation of r_theta with it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cassie_irl/rl/ipmd.h"
#include "cassie_irl/rl/learner.h"

namespace cassie_irl::rl {

struct PendulumExpert {
  std::unique_ptr<Sac> policy;
  std::unique_ptr<ReplayBuffer> demonstrations;  // 10 episodes of the stochastic expert
  double expert_return = 0.0;                    // on the fixed 10 evaluation episodes
  double random_return = 0.0;                    // a uniformly random policy on the same episodes
};

struct PendulumIrlSetting {
  std::string name;
  bool average_reward = true;
  double lr_reward = 3e-5;
  bool state_only = false;
  int reward_every = 10;
};

struct PendulumIrlResult {
  double irl_return = 0.0;       // mean of the agent's last three evaluations (true reward)
  double progress = 0.0;         // (irl - random) / (expert - random)
  double pearson_visited = 0.0;  // r_theta vs the true reward over expert + agent state-actions
  double pearson_box = 0.0;      // ... over 10 000 state-actions uniform in the task's box
  double wall_seconds = 0.0;
  std::vector<EvalResult> evals;
};

// every evaluation uses the same 10 episodes (a fresh pendulum seeded 99)
EvalResult evaluateOnFixedPendulumEpisodes(Sac& policy);
PendulumExpert trainPendulumExpert(long steps, std::uint64_t seed);
PendulumIrlResult runPendulumIrl(const PendulumExpert& expert, const PendulumIrlSetting& setting, long steps,
                                 std::uint64_t seed);

}  // namespace cassie_irl::rl
