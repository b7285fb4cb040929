#include "cassie_irl/ros/reward_node.h"

#include <cmath>
#include <limits>

#include "cassie_irl/ros/params.h"
#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl::graph {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

RewardNodeConfig loadRewardNodeConfig(const ::ros::NodeHandle& pnh) {
  RewardNodeConfig c;
  ParamReader p(pnh);
  p.read("reward_file", c.reward_file);
  p.read("weights_topic", c.weights_topic);
  readStreamViewParams(p, c.stream);
  ROS_INFO_STREAM("reward_net parameters:\n" << p.log());
  return c;
}

RewardNode::RewardNode(::ros::NodeHandle nh, ::ros::NodeHandle pnh)
    : config_(loadRewardNodeConfig(pnh)), pairer_("reward_net", [this](const env::ControlStep& k) { onStep(k); }) {
  env::LoadedStreamView sv = env::loadStreamView(config_.stream);
  view_ = std::make_unique<env::ImitationStreamView>(std::move(sv.view));
  sum_ =
      std::make_unique<env::RewardSum>(sv.env.reward_terms, sv.reference, sv.index, env::kObsDim, env::kActDim, false);
  ROS_INFO_STREAM("reward_net: r_total = " << sum_->describe() << " (reward_terms of " << config_.stream.env_config
                                           << ")");
  if (!config_.reward_file.empty()) {
    model_ = rl::RewardModel::fromFile(sim::resolvePath(config_.reward_file), env::kObsDim, env::kActDim);
    ROS_INFO_STREAM("reward_net: r_theta from " << model_->source() << " (version " << model_->version() << ")");
  } else {
    ROS_INFO_STREAM("reward_net: no ~reward_file; r_theta is NaN until weights arrive on " << config_.weights_topic);
  }
  reward_pub_ = pnh.advertise<RewardTerms>("reward", 100);
  evaluate_srv_ = pnh.advertiseService("evaluate", &RewardNode::onEvaluate, this);
  weights_sub_ = nh.subscribe(config_.weights_topic, 2, &RewardNode::onWeights, this);
  target_sub_ = nh.subscribe("pd_target", 100, &StepStream::onTarget, &pairer_, ::ros::TransportHints().tcpNoDelay());
  state_sub_ = nh.subscribe("state", 100, &StepStream::onState, &pairer_, ::ros::TransportHints().tcpNoDelay());
}

void RewardNode::onWeights(const NetworkWeights::ConstPtr& msg) {
  if (msg->kind != "reward") return;
  try {
    rl::RewardModel m = rl::RewardModel::fromText(
        msg->yaml, "weights on " + config_.weights_topic + " version " + std::to_string(msg->version), env::kObsDim,
        env::kActDim);
    if (m.version() != msg->version) {
      ROS_WARN_STREAM("reward_net: weights message says version " << msg->version << " but its file says "
                                                                  << m.version() << "; using the message's");
    }
    model_ = std::move(m);
    model_version_override_ = msg->version;
    ROS_INFO_STREAM("reward_net: switched to reward weights version " << msg->version);
  } catch (const std::exception& e) {
    ROS_WARN_STREAM("reward_net: refused reward weights version " << msg->version << ": " << e.what()
                                                                  << " (keeping the current weights)");
  }
}

void RewardNode::onStep(const env::ControlStep& k) {
  double obs[env::kObsDim], act[env::kActDim];
  view_->observation(k.state, k.step, obs);
  view_->action(k.target.q, k.step, act);
  const env::ImitationTerms terms = view_->reward(k.next_state, k.step);
  StepRewards r;
  r.stamp = rosTime(k.next_stamp_ns);
  r.episode = k.episode;
  r.step = k.step;
  r.reward_version = model_ ? model_version_override_.value_or(model_->version()) : 0;
  r.r_theta = model_ ? model_->evaluate(obs, act) : kNaN;
  r.imitation = terms;
  r.terms = sum_->evaluate(obs, act, k.next_state, view_->aimIndex(k.step), terms.total, &r.r_theta);
  RewardTerms out;
  createRewardTermsMsg(r, out);
  reward_pub_.publish(out);
}

bool RewardNode::onEvaluate(EvaluateReward::Request& req, EvaluateReward::Response& res) {
  res.ok = false;
  if (!model_) {
    res.error = "no reward loaded: set ~reward_file or publish weights on " + config_.weights_topic;
    return true;
  }
  const std::size_t n = req.count, od = model_->obsDim(), ad = model_->actDim();
  if (req.observations.size() != n * od || req.actions.size() != n * ad) {
    res.error = "count " + std::to_string(n) + " needs " + std::to_string(n * od) + " observation and " +
                std::to_string(n * ad) + " action values (row-major, obs_dim " + std::to_string(od) + ", act_dim " +
                std::to_string(ad) + "), got " + std::to_string(req.observations.size()) + " and " +
                std::to_string(req.actions.size());
    return true;
  }
  for (double v : req.observations) {
    if (!std::isfinite(v)) return res.error = "an observation value is not finite", true;
  }
  for (double v : req.actions) {
    if (!std::isfinite(v)) return res.error = "an action value is not finite", true;
  }
  res.rewards.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    res.rewards[i] = model_->evaluate(&req.observations[i * od], &req.actions[i * ad]);
  res.reward_version = model_version_override_.value_or(model_->version());
  res.ok = true;
  return true;
}

}  // namespace cassie_irl::graph
