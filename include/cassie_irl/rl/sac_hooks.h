// What a learner built on SAC (IPMD) changes in an update: the reward (a learned r_theta instead
// of the environment's), the criterion (average reward: no discount, the average reward rho
// subtracted), and a step of its own after each update. Includes LibTorch: only for rl/ sources.
#pragma once

#include <torch/torch.h>

#include <functional>

namespace cassie_irl::rl {

struct UpdateHooks {
  // r(s, a) for a batch (batch x 1), replacing the rewards stored in the buffer; no gradient
  // flows through it into the critics
  std::function<torch::Tensor(const torch::Tensor& obs, const torch::Tensor& act)> reward;
  // average-reward TD target r - rho + min Q'(s', a') - alpha log pi(a'|s') (no discount);
  // otherwise the discounted target of SacConfig::gamma
  bool average_reward = false;
  // the estimate of rho from the batch's rewards (default: their mean)
  std::function<double(const torch::Tensor& reward)> rho;
  // called after the critic, policy and temperature steps with the batch's observations and
  // actions (IPMD steps its reward network here)
  std::function<void(const torch::Tensor& obs, const torch::Tensor& act)> after_update;
};

// the TD target of one batch: r - rho + v' (average reward) or r + gamma v' (discounted), with
// v' = min Q'(s', a') - alpha log pi(a'|s') masked by (1 - terminated); exposed for unit tests
torch::Tensor tdTarget(const torch::Tensor& reward, const torch::Tensor& next_value, const torch::Tensor& terminated,
                       bool average_reward, double gamma, double rho);

}  // namespace cassie_irl::rl
