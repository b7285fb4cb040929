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
  // false once the learner's own state went bad (IPMD: a non-finite reward loss or weight): the
  // learner then stops with an error before writing a checkpoint
  std::function<bool()> healthy;
  // policy mirror descent: the actor loss gains mirror_eta x mean_s KL(pi(.|s) || pi_k(.|s)),
  // pi_k the policy as it was mirror_period updates ago (a frozen copy, refreshed every
  // mirror_period updates). 0 leaves the SAC step unchanged.
  double mirror_eta = 0.0;
  int mirror_period = 1000;
};

// KL(N(m1, e^{2 l1}) || N(m2, e^{2 l2})) of diagonal Gaussians, summed over the last dimension
// (batch x 1). The tanh squashing is a bijection, so this is also the KL of the squashed policies.
torch::Tensor gaussianKl(const torch::Tensor& mean1, const torch::Tensor& log_std1, const torch::Tensor& mean2,
                         const torch::Tensor& log_std2);

// the TD target of one batch: r - rho + v' (average reward) or r + gamma v' (discounted), with
// v' = min Q'(s', a') - alpha log pi(a'|s') masked by (1 - terminated); exposed for unit tests
torch::Tensor tdTarget(const torch::Tensor& reward, const torch::Tensor& next_value, const torch::Tensor& terminated,
                       bool average_reward, double gamma, double rho);

}  // namespace cassie_irl::rl
