// The learned reward r_theta as the graph evaluates it, without LibTorch: a cassie_irl_mlp_v1
// network (control/policy_network.h, written by Ipmd::exportReward) on the imitation MDP's
// observation (env/imitation.h) and the action in policy units ((PD target - a-hat) /
// action_scale), or on the observation alone. Top-level keys of the file:
//   kind: reward            input: state_action | state
//   obs_dim, act_dim        the sizes the network was trained on
//   version (optional)      a counter the trainer increases with each published set of weights
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>

#include "cassie_irl/control/policy_network.h"

namespace cassie_irl::rl {

class RewardModel {
 public:
  // throw ConfigError naming the file (or source) and the problem: not a reward file, unknown
  // input, sizes that do not match the network or the expected obs_dim/act_dim (0: any)
  static RewardModel fromFile(const std::string& path, int expect_obs = 0, int expect_act = 0);
  static RewardModel fromText(const std::string& yaml, const std::string& source, int expect_obs = 0,
                              int expect_act = 0);

  int obsDim() const { return obs_dim_; }
  int actDim() const { return act_dim_; }
  bool stateOnly() const { return state_only_; }
  std::uint32_t version() const { return version_; }
  const std::string& source() const { return source_; }
  // r_theta(obs, act); obs has obsDim() values, act actDim() (ignored when state only)
  double evaluate(const double* obs, const double* act) const noexcept;

 private:
  RewardModel() = default;
  static RewardModel build(std::unique_ptr<control::PolicyNetwork> net, const std::string& yaml_text,
                           const std::string& source, int expect_obs, int expect_act);

  std::shared_ptr<const control::PolicyNetwork> net_;
  int obs_dim_ = 0, act_dim_ = 0;
  bool state_only_ = false;
  std::uint32_t version_ = 0;
  std::string source_;
  mutable Eigen::VectorXd in_, out_;
};

}  // namespace cassie_irl::rl
