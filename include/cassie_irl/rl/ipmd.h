// Inverse Policy Mirror Descent (Wu et al. 2023): learns a reward r_theta(s, a) from expert
// transitions while a SAC-style agent learns under it, with the average-reward criterion.
//
// Per learner update (rl::Learner with Ipmd::hooks()):
//   policy evaluation  Q(s, a) <- r_theta(s, a) - rho + min Q'(s', a') - alpha log pi(a'|s')
//                      (no discount; rho = the batch mean of r_theta, or a running mean);
//   policy step        the entropy-regularised mirror-descent step: the SAC actor loss plus
//                      eta KL(pi || pi_k), pi_k the policy of mirror_period updates ago.
//                      Default eta = 0, the SAC-style step the authors' code uses: with the
//                      entropy term the KL to the previous policy mainly shrinks the step, which
//                      Adam's small learning rate already does, and eta = 0 is the tested setting;
//   reward step        descend  mean r(agent) - mean r(expert) + lambda ||r||  (lambda = 0.05),
//                      pushing expert state-actions up and the agent's down.
// `average_reward: false` gives the discounted MaxEnt-IRL comparison (gamma of the SAC config).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cassie_irl/rl/replay_buffer.h"
#include "cassie_irl/rl/sac.h"

namespace cassie_irl::rl {

struct IpmdConfig {
  NetworkSizes reward_net;  // MLP on (s, a), or on s alone with state_only
  bool state_only = false;
  double lr_reward = 3e-4;
  double reward_l2 = 0.05;  // lambda
  // the penalty lambda ||r||: "rms" = lambda sqrt(mean r^2) over both batches (the pendulum
  // figures); "square" = lambda mean r^2, which bounds r_theta's scale near 1 / lambda — with
  // "rms" the separation term outgrows the penalty and the scale grows without bound when the
  // expert and the agent stay apart for long (Cassie: expert r_theta 26 -> 768 per step over 150k
  // samples, the critic loss ~6e5)
  std::string reward_penalty = "rms";
  bool average_reward = true;      // false: the discounted criterion
  std::string rho = "batch_mean";  // batch_mean | running
  double rho_momentum = 0.99;      // running: rho <- m rho + (1 - m) batch mean
  double mirror_eta = 0.0;         // KL step size of the policy mirror-descent term (0: SAC step)
  int mirror_period = 1000;        // updates between refreshes of pi_k
  int reward_every = 10;   // learner updates per reward step (1 destabilised the pendulum agent late in training)
  int reward_batch = 512;  // expert and agent transitions per reward step
  // fused: r_theta's forward and its reward step without autograd (src/rl/sac_fused.h, the same
  // loss and weights to float rounding); autograd: LibTorch's autograd and Adam
  std::string update = "fused";
  std::uint64_t seed = 0;
};

// reads the `ipmd:` keys of a YAML file; every key optional; throws ConfigError
IpmdConfig loadIpmdConfig(const std::string& path, std::ostream* log = nullptr);

struct UpdateHooks;

class Ipmd {
 public:
  // `expert` holds the demonstrations (observations and actions in policy units); it must
  // outlive this object. Throws InvalidArgument on an empty buffer or other dimensions.
  Ipmd(int obs_dim, int act_dim, const IpmdConfig& config, const ReplayBuffer& expert);
  ~Ipmd();

  // pass to rl::Learner together with the agent
  const UpdateHooks& hooks() const;
  // r_theta of n state-actions (row-major; actions in policy units)
  void reward(const double* obs, const double* act, int n, double* out) const;
  double lastRewardLoss() const;
  double rho() const;
  long rewardSteps() const;
  // the reward network as a LibTorch archive (with its input sizes); refuses non-finite weights
  void saveReward(const std::string& path) const;
  // loads saveReward's file; throws ConfigError for an unreadable file or another input/shape
  void loadReward(const std::string& path);
  // the reward network as cassie_irl_mlp_v1 YAML (kind: reward, input: state_action | state, plus
  // `metadata`), for the reward_net node and rl/reward_model.h (Eigen, no LibTorch)
  void exportReward(const std::string& path, const std::vector<std::pair<std::string, std::string>>& metadata) const;
  // false after a non-finite reward loss or weight (the last good weights are kept)
  bool healthy() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace cassie_irl::rl
