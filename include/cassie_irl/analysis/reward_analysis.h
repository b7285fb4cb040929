// The reward analysis of a recorded stream, as the analyse_reward command and the
// feature_attribution node run it (ROS-free; the bag reading is in ros/demonstrations.h):
//
//   1. for every control step k (state k, the PD target answering it, state k + 1): the inputs
//      of r_theta (the imitation observation of state k and the action in policy units,
//      env/imitation.h) and the locomotion features of state k and the action as delta-a in rad
//      (analysis/features.h), both from stepInputs() so that the node and the command agree;
//   2. r_theta on every step (rl/reward_model.h) and r_I of state k + 1, for reference;
//   3. the value decomposition fitted to r_theta (analysis/value_decomposition.h), with its
//      random-split held-out fit and, when the stream has several episodes, a fit on whole
//      episodes held out (neighbouring control steps are nearly equal, so a random split
//      flatters the fit; held-out episodes say how it generalises);
//   4. Integrated Gradients of the fitted model on every step, the rankings of groups and
//      dimensions by mean |attribution|, the completeness statistics, and the gait events of each
//      episode (analysis/gait_events.h) for the plots.
// writeRewardAnalysis() writes the result as CSV and YAML files (the column layout is documented
// there).
#pragma once

#include <array>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "cassie_irl/analysis/features.h"
#include "cassie_irl/analysis/gait_events.h"
#include "cassie_irl/analysis/integrated_gradients.h"
#include "cassie_irl/analysis/value_decomposition.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/env/step_pairing.h"
#include "cassie_irl/rl/reward_model.h"

namespace cassie_irl::analysis {

// the steps analysed are env::ControlStep (env/step_pairing.h): state k, the PD target answering
// it (its position set points are the action), state k + 1

// what r_theta and the features take for one step
struct StepInputs {
  std::array<double, env::kObsDim> observation{};
  std::array<double, env::kActDim> action{};  // policy units, (target - a-hat) / action_scale
  MotorAction delta_a{};                      // rad, action * action_scale: the features' action
};
StepInputs stepInputs(const env::ImitationStreamView& view, const sim::SensorSnapshot& state,
                      const sim::MotorArray& target, std::uint64_t step);

enum class BaselineType { kZero, kMean };
// "zero" | "mean"; throws ConfigError naming the choices
BaselineType parseBaselineType(const std::string& name);
std::string toString(BaselineType type);
// the IG baseline of a model: zeros, or the training split's feature mean
std::vector<double> baselineOf(const ValueDecomposition& model, BaselineType type);

struct RewardAnalysisConfig {
  FitConfig fit;
  IgConfig ig;  // ig.baseline is set from `baseline` after the fit
  BaselineType baseline = BaselineType::kZero;
  // fraction of the episodes (the last round(fraction x episodes), by episode number) left out of
  // the fit and scored, when that is at least one episode and the others hold at least 20 steps
  // (with the default 0.2: from 3 episodes on); 0: none
  double holdout_episodes = 0.2;
  GaitEventConfig gait;
  std::ostream* log = nullptr;  // progress lines when given
  // throws ConfigError naming the value
  void validate() const;
};

struct AnalysisGaitEvent {
  std::size_t sample = 0;  // row of the analysis (attributions.csv)
  std::uint64_t episode = 0, step = 0;
  double time = 0.0;  // episode time of the state (s)
  int leg = 0;        // 0 left, 1 right
  GaitEventType type = GaitEventType::kTouchdown;
};

// |delta| over the samples, absolute (reward units) and relative to |F(x) - F(x')|
struct CompletenessStats {
  double abs_median = 0.0, abs_p90 = 0.0, abs_max = 0.0;
  double rel_median = 0.0, rel_p90 = 0.0, rel_max = 0.0;
  double within_1pct = 0.0;  // fraction of samples with |delta| <= 1% of |F(x) - F(x')|
};
CompletenessStats completenessStats(const Attributions& a);

struct RewardAnalysis {
  int samples = 0, dim = 0, episodes = 0;
  // per sample (one per stream step, in (episode, step) order)
  std::vector<std::uint64_t> episode, step;
  std::vector<double> time;      // episode time of state k (s)
  std::vector<double> features;  // samples x dim
  std::vector<double> r_theta, r_imitation;
  std::vector<char> held_out;  // 1: the sample's episode was left out of the fit
  // the fit: fit() on the fitted episodes (its own random split), and the held-out episodes
  FitReport fit;
  std::optional<FitMetrics> episode_holdout;
  int episode_holdout_samples = 0, episodes_held_out = 0;
  FitMetrics all;  // the fitted model on every sample
  // attributions on every sample (attributions.output is the model's F(x))
  Attributions attributions;
  std::vector<double> baseline;  // x'
  CompletenessStats completeness;
  std::vector<RankedFeature> group_ranking, dimension_ranking;
  std::vector<AnalysisGaitEvent> gait_events;
  double seconds_features = 0.0, seconds_fit = 0.0, seconds_ig = 0.0;
};

// runs steps 1-4 above; `model` (built on features.groups()) is fitted in place. Throws
// InvalidArgument when there are fewer than 10 steps or the reward does not take the imitation
// observation and action (obs_dim 69, act_dim 10), or the model's layout is not the features';
// ConfigError on a bad config.
RewardAnalysis analyseReward(const std::vector<env::ControlStep>& steps, const env::ImitationStreamView& view,
                             const rl::RewardModel& reward, FeatureSet& features, ValueDecomposition& model,
                             const RewardAnalysisConfig& config);

// what the files record about how the analysis was made
struct AnalysisProvenance {
  std::string command, commit, machine;
  std::string bag, reward_file, vdn_file;
  std::uint32_t reward_version = 0;
  double seconds_read = 0.0, seconds_total = 0.0;
};

// writes into dir (created when missing):
//   attributions.csv  one row per sample: episode, step, time, held_out, r_theta, r_imitation,
//                     vdn (F(x)), baseline_vdn (F(x')), delta, then value.<dimension> (D),
//                     attr.<dimension> (D) and group.<group> (G attributions)
//   ranking.csv       level (group | dimension), rank (1 = largest), name, unit, mean_abs, mean
//   gait_events.csv   sample, episode, step, time, leg (left | right), event (touchdown | liftoff)
//   summary.yaml      provenance, sizes, model and fit, IG and completeness, top features,
//                     gait event counts, timings
// Throws ConfigError when the folder or a file cannot be written.
void writeRewardAnalysis(const std::string& dir, const RewardAnalysis& analysis, const FeatureSet& features,
                         const ValueDecomposition& model, const RewardAnalysisConfig& config,
                         const AnalysisProvenance& provenance);

// LibTorch's intra-op thread count (process-wide); n <= 0 leaves it. The node keeps it at 1 so
// that attribution does not compete with the graph's other nodes for cores.
void setTorchThreads(int n);

}  // namespace cassie_irl::analysis
