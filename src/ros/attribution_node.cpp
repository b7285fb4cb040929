#include "cassie_irl/ros/attribution_node.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/ros/params.h"
#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl::graph {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return "[" + s + "]";
}

}  // namespace

AttributionNodeConfig loadAttributionNodeConfig(const ::ros::NodeHandle& pnh) {
  AttributionNodeConfig c;
  ParamReader p(pnh);
  p.read("vdn_file", c.vdn_file);
  p.read("reward_file", c.reward_file);
  p.read("ig_steps", c.ig_steps);
  p.read("ig_method", c.ig_method);
  p.read("baseline", c.baseline);
  readStreamViewParams(p, c.stream);
  p.read("torch_threads", c.torch_threads);
  p.read("gait/touchdown_force", c.gait.touchdown_force);
  p.read("gait/liftoff_force", c.gait.liftoff_force);
  p.read("gait/min_samples", c.gait.min_samples);
  // a list: ParamReader logs scalars only
  if (pnh.hasParam("groups") && !pnh.getParam("groups", c.groups)) {
    throw ConfigError("parameter " + pnh.resolveName("groups") +
                      " must be a list of feature group names (or [] for the vdn file's groups)");
  }
  ROS_INFO_STREAM("feature_attribution parameters:\n"
                  << p.log() << "  groups: " << join(c.groups) << (c.groups.empty() ? "  (the vdn file's)" : ""));
  p.require(!c.vdn_file.empty(), "vdn_file",
            "set to a value-decomposition model: fit one to the reward on a bag with "
            "`analyse_reward BAG --reward REWARD.yaml --vdn-out vdn.pt`");
  p.require(c.torch_threads >= 1, "torch_threads", ">= 1");
  try {
    analysis::parseIgMethod(c.ig_method);
    analysis::parseBaselineType(c.baseline);
    c.gait.validate();
  } catch (const ConfigError& e) {
    throw ConfigError("parameter " + pnh.resolveName("") + ": " + e.what());
  }
  return c;
}

AttributionNode::AttributionNode(::ros::NodeHandle nh, ::ros::NodeHandle pnh)
    : config_(loadAttributionNodeConfig(pnh)),
      gait_(config_.gait),
      pairer_("feature_attribution", [this](const env::ControlStep& k) { onStep(k); }) {
  view_ = std::make_unique<env::ImitationStreamView>(env::loadStreamView(config_.stream).view);

  if (!config_.reward_file.empty()) {
    try {
      reward_ = rl::RewardModel::fromFile(sim::resolvePath(config_.reward_file), env::kObsDim, env::kActDim);
    } catch (const ConfigError& e) {
      throw ConfigError(std::string("~reward_file: ") + e.what() +
                        " (the node needs a reward on the imitation MDP's 69-d observation and 10-d action)");
    }
  }

  const std::string vdn_path = sim::resolvePath(config_.vdn_file);
  try {
    vdn_ = std::make_unique<analysis::ValueDecomposition>(analysis::ValueDecomposition::fromFile(vdn_path));
  } catch (const ConfigError& e) {
    throw ConfigError(std::string("~vdn_file: ") + e.what() +
                      " (fit one with `analyse_reward BAG --reward REWARD.yaml --vdn-out FILE`)");
  }
  // the model's layout must be that of the locomotion features of its group names
  std::vector<std::string> names;
  for (const analysis::FeatureGroup& g : vdn_->groups()) names.push_back(g.name);
  if (!config_.groups.empty() && config_.groups != names) {
    throw ConfigError("~groups is " + join(config_.groups) + " but the vdn file '" + vdn_path + "' was fitted on " +
                      join(names) +
                      "; set ~groups to [] (use the file's) or refit the model with analyse_reward --groups");
  }
  try {
    features_ = std::make_unique<analysis::FeatureSet>(names);
  } catch (const ConfigError& e) {
    throw ConfigError("the vdn file '" + vdn_path + "' was fitted on groups " + join(names) +
                      " that are not the locomotion features (" + e.what() +
                      "); fit a model on a bag with analyse_reward");
  }
  for (std::size_t g = 0; g < names.size(); ++g) {
    const analysis::FeatureGroup& mine = features_->groups()[g];
    const analysis::FeatureGroup& theirs = vdn_->groups()[g];
    if (mine.dim != theirs.dim || mine.offset != theirs.offset) {
      throw ConfigError("the vdn file '" + vdn_path + "' has group '" + theirs.name + "' of " +
                        std::to_string(theirs.dim) + " dimension(s) at offset " + std::to_string(theirs.offset) +
                        ", but the feature set's has " + std::to_string(mine.dim) + " at offset " +
                        std::to_string(mine.offset) +
                        " (a model of another feature layout or version); refit it "
                        "with analyse_reward");
    }
  }

  analysis::setTorchThreads(config_.torch_threads);
  ig_.steps = config_.ig_steps;
  ig_.method = analysis::parseIgMethod(config_.ig_method);
  ig_.baseline = analysis::baselineOf(*vdn_, analysis::parseBaselineType(config_.baseline));
  ig_.validate();
  x_.assign(features_->dim(), 0.0);
  // one attribution now: a model that cannot run fails here, not in a callback (and the first
  // step is not slowed by LibTorch's lazy set-up)
  analysis::integratedGradients(*vdn_, ig_.baseline, ig_);

  createFeatureAttributionLayout(*features_, reward_ ? reward_->source() : "", reward_ ? reward_->version() : 0,
                                 vdn_path,
                                 "integrated_gradients " + config_.ig_method + " " + std::to_string(ig_.steps) +
                                     " steps, " + config_.baseline + " baseline",
                                 layout_);
  ROS_INFO_STREAM("feature_attribution: " << features_->dim() << " features in " << names.size() << " groups, "
                                          << analysis::toString(vdn_->config().mixer) << " model " << vdn_path
                                          << ", r_theta "
                                          << (reward_ ? reward_->source() : std::string("not given (NaN)")) << ", "
                                          << layout_.attribution_method);

  pub_ = pnh.advertise<FeatureAttribution>("attribution", 100);
  target_sub_ = nh.subscribe("pd_target", 100, &StepStream::onTarget, &pairer_, ::ros::TransportHints().tcpNoDelay());
  state_sub_ = nh.subscribe("state", 100, &StepStream::onState, &pairer_, ::ros::TransportHints().tcpNoDelay());
}

void AttributionNode::onStep(const env::ControlStep& k) {
  const std::uint64_t episode = k.episode, step = k.step;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const analysis::StepInputs in = analysis::stepInputs(*view_, k.state, k.target.q, step);
    const analysis::LocomotionFeatures f = features_->computeAll(k.state, in.delta_a);
    features_->flatten(f, x_.data());
    const analysis::Attributions a = analysis::integratedGradients(*vdn_, x_, ig_);
    const analysis::Decomposition d = vdn_->decompose(x_);
    if (gait_episode_ != episode) {
      gait_.reset();
      gait_episode_ = episode;
    }
    const std::vector<analysis::GaitEvent> events = gait_.update(f.foot_force);

    AttributionStep s;
    s.stamp = rosTime(k.next_stamp_ns);
    s.episode = episode;
    s.step = step;
    s.r_theta = reward_ ? reward_->evaluate(in.observation.data(), in.action.data()) : kNaN;
    s.contact = {gait_.inContact()[0], gait_.inContact()[1]};
    s.compute_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    FeatureAttribution out = layout_;
    createFeatureAttributionMsg(s, x_, a, d, events, out);
    pub_.publish(out);
    ++published_;
  } catch (const std::exception& e) {
    ROS_WARN_STREAM_THROTTLE(1.0, "feature_attribution: could not attribute episode "
                                      << episode << " step " << step << " (" << e.what() << "), " << ++failed_
                                      << " step(s) skipped so far");
  }
}

}  // namespace cassie_irl::graph
