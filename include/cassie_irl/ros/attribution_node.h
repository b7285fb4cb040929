// feature_attribution: the learned reward explained on the live stream (or a bag replayed with
// --clock).
//
// For each control step k of an episode (state k, the PD target answering it, state k + 1, paired
// as reward_net pairs them) it publishes one FeatureAttribution message on ~attribution: the
// locomotion features x of state k and the action (analysis/features.h, the action as delta-a in
// rad), r_theta(s_k, a_k) of ~reward_file (rl/reward_model.h, optional), the value-decomposition
// output F(x) of ~vdn_file (analysis/value_decomposition.h, fitted by analyse_reward), and the
// Integrated Gradients of F per dimension and per group with the completeness delta
// (analysis/integrated_gradients.h), plus the gait contact state and events of each foot.
// Topics: state (CassieState), pd_target (PDTarget) in, ~attribution (FeatureAttribution) out.
// Parameters: config/feature_attribution.yaml. A vdn file that cannot be loaded or whose layout
// is not the locomotion features', a reward for other input sizes, or a bad parameter stop the
// node at start with the problem and the fix; the callbacks never throw (a step that cannot be
// attributed is skipped with a throttled warning).
#pragma once

#include <cassie_irl/FeatureAttribution.h>
#include <ros/ros.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cassie_irl/analysis/features.h"
#include "cassie_irl/analysis/gait_events.h"
#include "cassie_irl/analysis/integrated_gradients.h"
#include "cassie_irl/analysis/reward_analysis.h"
#include "cassie_irl/analysis/value_decomposition.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/env/stream_view_factory.h"
#include "cassie_irl/rl/reward_model.h"
#include "cassie_irl/ros/conversions.h"
#include "cassie_irl/ros/step_pairer.h"

namespace cassie_irl::graph {

struct AttributionNodeConfig {
  std::string vdn_file;             // required: a ValueDecomposition::save() file
  std::string reward_file;          // cassie_irl_mlp_v1 reward (optional)
  std::vector<std::string> groups;  // empty: the vdn file's; else must equal them
  int ig_steps = 50;
  std::string ig_method = "gausslegendre";  // analysis::parseIgMethod
  std::string baseline = "zero";            // zero | mean
  // ~trajectory (the reference of the imitation MDP), ~env_config (action_scale, r_I
  // coefficients), ~start_phase (sim_bridge's reference_phase)
  env::StreamViewFiles stream;
  int torch_threads = 1;
  analysis::GaitEventConfig gait;
};

// reads and checks the parameters; throws ConfigError naming the parameter
AttributionNodeConfig loadAttributionNodeConfig(const ::ros::NodeHandle& pnh);

class AttributionNode {
 public:
  // throws ConfigError / ModelError with the problem and the fix (see the header comment)
  AttributionNode(::ros::NodeHandle nh, ::ros::NodeHandle pnh);

  std::uint64_t published() const { return published_; }

 private:
  void onStep(const env::ControlStep& k);

  AttributionNodeConfig config_;
  std::unique_ptr<env::ImitationStreamView> view_;
  std::optional<rl::RewardModel> reward_;
  std::unique_ptr<analysis::ValueDecomposition> vdn_;
  std::unique_ptr<analysis::FeatureSet> features_;
  analysis::IgConfig ig_;
  analysis::GaitEventDetector gait_;
  std::optional<std::uint64_t> gait_episode_;  // the episode the detector follows
  FeatureAttribution layout_;                  // the constant fields, copied into each message
  ::ros::Subscriber state_sub_, target_sub_;
  ::ros::Publisher pub_;
  StepStream pairer_;
  std::vector<double> x_;
  std::uint64_t failed_ = 0, published_ = 0;
};

}  // namespace cassie_irl::graph
