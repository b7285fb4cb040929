// reward_net: the learned reward on the live stream (or a bag replayed with --clock).
//
// For each control step k of an episode (state k, the PD target answering it, state k + 1) it
// publishes one RewardTerms message on ~reward: r_theta(s_k, a_k) of the loaded reward network
// (rl/reward_model.h, Eigen, no LibTorch), r_I of state k + 1 and its terms, r_h and r_v of the
// step (env/rewards.h), and r_total, the weighted sum of ~env_config's reward_terms (its r_theta
// term: this node's r_theta, so that published weights take effect; NaN until one is loaded
// when that term's weight is not 0).
// Weights: ~reward_file at start (optional), replaced whenever a NetworkWeights message of kind
// `reward` arrives on ~weights_topic (ipmd_trainer publishes them, latched); a message that does
// not parse or has other sizes is refused with a warning and the current weights are kept.
// Service ~evaluate (EvaluateReward): r_theta of a batch.
// Topics: state (CassieState), pd_target (PDTarget), ~reward (RewardTerms). Parameters:
// config/reward_net.yaml.
#pragma once

#include <cassie_irl/EvaluateReward.h>
#include <cassie_irl/NetworkWeights.h>
#include <cassie_irl/RewardTerms.h>
#include <ros/ros.h>

#include <map>
#include <memory>
#include <optional>
#include <utility>

#include "cassie_irl/env/imitation.h"
#include "cassie_irl/env/stream_view_factory.h"
#include "cassie_irl/rl/reward_model.h"
#include "cassie_irl/ros/conversions.h"
#include "cassie_irl/ros/step_pairer.h"

namespace cassie_irl::graph {

struct RewardNodeConfig {
  std::string reward_file;  // cassie_irl_mlp_v1 reward (optional)
  std::string weights_topic = "/ipmd/reward_weights";
  // ~trajectory (the reference of the imitation MDP), ~env_config (r_I coefficients, action_scale,
  // reward_terms), ~start_phase (sim_bridge's reference_phase)
  env::StreamViewFiles stream;
};

RewardNodeConfig loadRewardNodeConfig(const ::ros::NodeHandle& pnh);

class RewardNode {
 public:
  RewardNode(::ros::NodeHandle nh, ::ros::NodeHandle pnh);

 private:
  void onStep(const env::ControlStep& k);
  void onWeights(const NetworkWeights::ConstPtr& msg);
  bool onEvaluate(EvaluateReward::Request& req, EvaluateReward::Response& res);

  RewardNodeConfig config_;
  std::unique_ptr<env::ImitationStreamView> view_;
  std::unique_ptr<env::RewardSum> sum_;
  std::optional<rl::RewardModel> model_;
  std::optional<std::uint32_t> model_version_override_;  // the version of the last weights message
  ::ros::Subscriber state_sub_, target_sub_, weights_sub_;
  ::ros::Publisher reward_pub_;
  ::ros::ServiceServer evaluate_srv_;
  StepStream pairer_;
};

}  // namespace cassie_irl::graph
