#include "cassie_irl/analysis/reward_analysis.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <numeric>
#include <ostream>
#include <set>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/files.h"

namespace cassie_irl::analysis {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// the q-quantile of values (nearest rank on the sorted copy); 0 for none
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())));
  return v[i];
}

std::string describeGroups(const std::vector<FeatureGroup>& groups) {
  std::string s;
  for (const FeatureGroup& g : groups) s += (s.empty() ? "" : ", ") + g.name + " (" + std::to_string(g.dim) + ")";
  return s;
}

void emitMetrics(YAML::Emitter& y, const FitMetrics& m) {
  y << YAML::Flow << YAML::BeginMap << YAML::Key << "r2" << YAML::Value << m.r2 << YAML::Key << "rmse" << YAML::Value
    << m.rmse << YAML::EndMap;
}

void emitRanking(YAML::Emitter& y, const std::vector<RankedFeature>& ranking, std::size_t top) {
  y << YAML::BeginSeq;
  for (std::size_t i = 0; i < std::min(top, ranking.size()); ++i) {
    y << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << ranking[i].name << YAML::Key
      << "mean_abs" << YAML::Value << ranking[i].mean_abs << YAML::Key << "mean" << YAML::Value << ranking[i].mean
      << YAML::EndMap;
  }
  y << YAML::EndSeq;
}

// a table written whole or not at all (AtomicFileWriter: commit() checks and renames it into place)
std::unique_ptr<AtomicFileWriter> openForWriting(const std::string& path) {
  auto w = std::make_unique<AtomicFileWriter>(path);
  w->stream() << std::setprecision(10);
  return w;
}

}  // namespace

StepInputs stepInputs(const env::ImitationStreamView& view, const sim::SensorSnapshot& state,
                      const sim::MotorArray& target, std::uint64_t step) {
  StepInputs in;
  view.observation(state, step, in.observation.data());
  view.action(target, step, in.action.data());
  for (std::size_t k = 0; k < in.delta_a.size(); ++k) in.delta_a[k] = in.action[k] * view.actionScale();
  return in;
}

BaselineType parseBaselineType(const std::string& name) {
  if (name == "zero") return BaselineType::kZero;
  if (name == "mean") return BaselineType::kMean;
  throw ConfigError("unknown attribution baseline '" + name +
                    "'; use zero (all features 0, Captum's default) or mean (the fitted samples' mean)");
}

std::string toString(BaselineType type) { return type == BaselineType::kZero ? "zero" : "mean"; }

std::vector<double> baselineOf(const ValueDecomposition& model, BaselineType type) {
  return type == BaselineType::kMean ? model.featureMean() : std::vector<double>(model.inputDim(), 0.0);
}

void RewardAnalysisConfig::validate() const {
  ig.validate();
  if (!(holdout_episodes >= 0.0 && holdout_episodes < 1.0)) {
    throw ConfigError("holdout_episodes must be in [0, 1) (a fraction of the episodes), got " +
                      std::to_string(holdout_episodes));
  }
  gait.validate();
}

CompletenessStats completenessStats(const Attributions& a) {
  std::vector<double> abs_delta, rel;
  int within = 0;
  for (int i = 0; i < a.samples; ++i) {
    const double d = std::abs(a.delta[i]);
    const double span = std::abs(a.output[i] - a.baseline_output[i]);
    abs_delta.push_back(d);
    // a sample at the baseline has nothing to attribute: its relative error counts as 0
    rel.push_back(span > 1e-12 ? d / span : 0.0);
    within += rel.back() <= 0.01;
  }
  CompletenessStats s;
  s.abs_median = quantile(abs_delta, 0.5);
  s.abs_p90 = quantile(abs_delta, 0.9);
  s.abs_max = abs_delta.empty() ? 0.0 : *std::max_element(abs_delta.begin(), abs_delta.end());
  s.rel_median = quantile(rel, 0.5);
  s.rel_p90 = quantile(rel, 0.9);
  s.rel_max = rel.empty() ? 0.0 : *std::max_element(rel.begin(), rel.end());
  s.within_1pct = a.samples > 0 ? static_cast<double>(within) / a.samples : 0.0;
  return s;
}

RewardAnalysis analyseReward(const std::vector<env::ControlStep>& steps, const env::ImitationStreamView& view,
                             const rl::RewardModel& reward, FeatureSet& features, ValueDecomposition& model,
                             const RewardAnalysisConfig& config) {
  config.validate();
  if (steps.size() < 10) {
    throw InvalidArgument("reward analysis: needs at least 10 control steps to fit the value decomposition, got " +
                          std::to_string(steps.size()) + "; record a longer bag");
  }
  if (reward.obsDim() != env::kObsDim || (!reward.stateOnly() && reward.actDim() != env::kActDim)) {
    throw InvalidArgument("reward analysis: the reward '" + reward.source() + "' takes obs_dim " +
                          std::to_string(reward.obsDim()) + ", act_dim " + std::to_string(reward.actDim()) +
                          "; the imitation MDP's are 69 and 10 (env/imitation.h): use a reward trained on it");
  }
  const std::vector<FeatureGroup>& fg = features.groups();
  const std::vector<FeatureGroup>& mg = model.groups();
  bool same = fg.size() == mg.size();
  for (std::size_t g = 0; same && g < fg.size(); ++g) same = fg[g].name == mg[g].name && fg[g].dim == mg[g].dim;
  if (!same) {
    throw InvalidArgument("reward analysis: the model's groups [" + describeGroups(mg) + "] are not the features' [" +
                          describeGroups(fg) + "]; build the model on FeatureSet::groups()");
  }
  std::ostream* log = config.log;
  RewardAnalysis r;
  const int n = static_cast<int>(steps.size()), dim = features.dim();
  r.samples = n;
  r.dim = dim;
  r.episode.resize(n);
  r.step.resize(n);
  r.time.resize(n);
  r.features.resize(static_cast<std::size_t>(n) * dim);
  r.r_theta.resize(n);
  r.r_imitation.resize(n);
  r.held_out.assign(n, 0);
  std::vector<std::array<double, model::kNumLegs>> force(n);

  // 1-2. inputs, features, r_theta and r_I of every step
  auto t0 = Clock::now();
  for (int i = 0; i < n; ++i) {
    const env::ControlStep& s = steps[i];
    const StepInputs in = stepInputs(view, s.state, s.target.q, s.step);
    const LocomotionFeatures f = features.computeAll(s.state, in.delta_a);
    features.flatten(f, &r.features[static_cast<std::size_t>(i) * dim]);
    force[i] = f.foot_force;
    r.episode[i] = s.episode;
    r.step[i] = s.step;
    r.time[i] = s.state.time;
    r.r_theta[i] = reward.evaluate(in.observation.data(), in.action.data());
    r.r_imitation[i] = view.reward(s.next_state, s.step).total;
    if (!std::isfinite(r.r_theta[i])) {
      throw InvalidArgument("reward analysis: r_theta is not finite at episode " + std::to_string(s.episode) +
                            " step " + std::to_string(s.step) + " (a diverged reward network?)");
    }
  }
  r.seconds_features = since(t0);

  // 3. the fit, with the last episodes held out when there are enough
  std::vector<std::uint64_t> episodes;
  {
    const std::set<std::uint64_t> distinct(r.episode.begin(), r.episode.end());
    episodes.assign(distinct.begin(), distinct.end());
  }
  r.episodes = static_cast<int>(episodes.size());
  int hold = 0;
  // round(fraction x episodes), so that a stream of two episodes is not cut in half
  hold = std::min(static_cast<int>(std::lround(config.holdout_episodes * episodes.size())),
                  static_cast<int>(episodes.size()) - 1);
  if (hold > 0) {
    const std::uint64_t first_held = episodes[episodes.size() - hold];
    int train = 0;
    for (int i = 0; i < n; ++i) train += r.episode[i] < first_held;
    if (train < 20) {
      hold = 0;
    } else {
      for (int i = 0; i < n; ++i) r.held_out[i] = r.episode[i] >= first_held;
    }
  }
  r.episodes_held_out = hold;
  std::vector<double> x_fit, y_fit, x_hold, y_hold;
  for (int i = 0; i < n; ++i) {
    const double* x = &r.features[static_cast<std::size_t>(i) * dim];
    std::vector<double>& xs = r.held_out[i] ? x_hold : x_fit;
    xs.insert(xs.end(), x, x + dim);
    (r.held_out[i] ? y_hold : y_fit).push_back(r.r_theta[i]);
  }
  if (log) {
    *log << "reward analysis: " << n << " steps in " << r.episodes << " episode(s), " << dim << " features in "
         << fg.size() << " groups; fitting " << toString(model.config().mixer) << " on " << y_fit.size() << " steps"
         << (hold ? " (" + std::to_string(hold) + " episode(s), " + std::to_string(y_hold.size()) + " steps held out)"
                  : std::string())
         << std::endl;
  }
  t0 = Clock::now();
  FitConfig fc = config.fit;
  if (!fc.log) fc.log = log;
  r.fit = model.fit(x_fit, y_fit, fc);
  if (hold) {
    r.episode_holdout = model.score(x_hold, y_hold);
    r.episode_holdout_samples = static_cast<int>(y_hold.size());
  }
  r.all = model.score(r.features, r.r_theta);
  r.seconds_fit = since(t0);
  if (log) {
    *log << std::setprecision(4) << "reward analysis: fit R^2 " << r.fit.holdout.r2 << " RMSE " << r.fit.holdout.rmse
         << " on the random held-out split";
    if (r.episode_holdout)
      *log << ", R^2 " << r.episode_holdout->r2 << " RMSE " << r.episode_holdout->rmse << " on held-out episodes";
    *log << " (" << r.fit.seconds << " s)" << std::endl;
  }

  // 4. attributions, rankings, completeness, gait events
  t0 = Clock::now();
  IgConfig ig = config.ig;
  r.baseline = baselineOf(model, config.baseline);
  ig.baseline = r.baseline;
  r.attributions = integratedGradients(model, r.features, ig);
  r.seconds_ig = since(t0);
  r.completeness = completenessStats(r.attributions);
  r.group_ranking = rankGroups(r.attributions, model.groups());
  r.dimension_ranking = rankDimensions(r.attributions, features.dimensionNames());
  for (std::uint64_t e : episodes) {
    std::vector<std::size_t> rows;
    std::vector<std::array<double, model::kNumLegs>> f;
    for (int i = 0; i < n; ++i) {
      if (r.episode[i] == e) rows.push_back(i), f.push_back(force[i]);
    }
    for (const GaitEvent& g : detectGaitEvents(f, config.gait)) {
      const std::size_t row = rows[static_cast<std::size_t>(g.sample)];
      r.gait_events.push_back({row, e, r.step[row], r.time[row], g.leg, g.type});
    }
  }
  if (log) {
    *log << "reward analysis: IG on " << n << " steps in " << r.seconds_ig << " s; |delta| / |F(x) - F(x')| median "
         << r.completeness.rel_median << ", max " << r.completeness.rel_max << "; " << r.gait_events.size()
         << " gait events" << std::endl;
  }
  return r;
}

void writeRewardAnalysis(const std::string& dir, const RewardAnalysis& a, const FeatureSet& features,
                         const ValueDecomposition& model, const RewardAnalysisConfig& config,
                         const AnalysisProvenance& p) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw ConfigError("cannot create the output folder '" + dir + "': " + ec.message());
  const std::vector<std::string> names = features.dimensionNames();
  const std::vector<std::string> units = features.dimensionUnits();
  const std::vector<FeatureGroup>& groups = model.groups();
  const int d = a.dim, ng = static_cast<int>(groups.size());

  {
    const auto out = openForWriting(dir + "/attributions.csv");
    std::ostream& f = out->stream();
    f << "episode,step,time,held_out,r_theta,r_imitation,vdn,baseline_vdn,delta";
    for (const std::string& s : names) f << ",value." << s;
    for (const std::string& s : names) f << ",attr." << s;
    for (const FeatureGroup& g : groups) f << ",group." << g.name;
    f << "\n";
    const Attributions& at = a.attributions;
    for (int i = 0; i < a.samples; ++i) {
      f << a.episode[i] << "," << a.step[i] << "," << a.time[i] << "," << int(a.held_out[i]) << "," << a.r_theta[i]
        << "," << a.r_imitation[i] << "," << at.output[i] << "," << at.baseline_output[i] << "," << at.delta[i];
      for (int j = 0; j < d; ++j) f << "," << a.features[static_cast<std::size_t>(i) * d + j];
      for (int j = 0; j < d; ++j) f << "," << at.feature(i, j);
      for (int g = 0; g < ng; ++g) f << "," << at.groupValue(i, g);
      f << "\n";
    }
    out->commit();
  }
  {
    const auto out = openForWriting(dir + "/ranking.csv");
    std::ostream& f = out->stream();
    f << "level,rank,name,unit,mean_abs,mean\n";
    for (std::size_t i = 0; i < a.group_ranking.size(); ++i) {
      const RankedFeature& r = a.group_ranking[i];
      f << "group," << i + 1 << "," << r.name << "," << groups[r.index].unit << "," << r.mean_abs << "," << r.mean
        << "\n";
    }
    for (std::size_t i = 0; i < a.dimension_ranking.size(); ++i) {
      const RankedFeature& r = a.dimension_ranking[i];
      f << "dimension," << i + 1 << "," << r.name << "," << units[r.index] << "," << r.mean_abs << "," << r.mean
        << "\n";
    }
    out->commit();
  }
  std::map<std::string, int> event_counts;
  {
    const auto out = openForWriting(dir + "/gait_events.csv");
    std::ostream& f = out->stream();
    f << "sample,episode,step,time,leg,event\n";
    for (const AnalysisGaitEvent& e : a.gait_events) {
      const std::string leg = e.leg == 0 ? "left" : "right";
      f << e.sample << "," << e.episode << "," << e.step << "," << e.time << "," << leg << "," << toString(e.type)
        << "\n";
      ++event_counts[leg + "_" + toString(e.type)];
    }
    out->commit();
  }

  const ValueDecompositionConfig& mc = model.config();
  const double mean_r = std::accumulate(a.r_theta.begin(), a.r_theta.end(), 0.0) / a.samples;
  double var_r = 0.0;
  for (double v : a.r_theta) var_r += (v - mean_r) * (v - mean_r) / a.samples;
  YAML::Emitter y;
  y << YAML::BeginMap;
  y << YAML::Key << "command" << YAML::Value << p.command;
  y << YAML::Key << "commit" << YAML::Value << p.commit;
  y << YAML::Key << "machine" << YAML::Value << p.machine;
  y << YAML::Key << "bag" << YAML::Value << p.bag;
  y << YAML::Key << "reward" << YAML::Value << YAML::BeginMap << YAML::Key << "file" << YAML::Value << p.reward_file
    << YAML::Key << "version" << YAML::Value << p.reward_version << YAML::EndMap;
  y << YAML::Key << "vdn_file" << YAML::Value << p.vdn_file;
  y << YAML::Key << "samples" << YAML::Value << a.samples;
  y << YAML::Key << "episodes" << YAML::Value << a.episodes;
  y << YAML::Key << "r_theta" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "mean" << YAML::Value
    << mean_r << YAML::Key << "std" << YAML::Value << std::sqrt(var_r) << YAML::Key << "min" << YAML::Value
    << *std::min_element(a.r_theta.begin(), a.r_theta.end()) << YAML::Key << "max" << YAML::Value
    << *std::max_element(a.r_theta.begin(), a.r_theta.end()) << YAML::EndMap;
  y << YAML::Key << "features" << YAML::Value << YAML::BeginMap << YAML::Key << "dim" << YAML::Value << d << YAML::Key
    << "groups" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const FeatureGroup& g : groups) y << g.name;
  y << YAML::EndSeq << YAML::EndMap;
  y << YAML::Key << "model" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "mixer" << YAML::Value << toString(mc.mixer);
  y << YAML::Key << "utility_hidden" << YAML::Value << YAML::Flow << mc.utility_hidden;
  y << YAML::Key << "utility_activation" << YAML::Value << mc.utility_activation;
  if (mc.mixer == MixerType::kQmix) {
    y << YAML::Key << "embed" << YAML::Value << mc.embed;
    y << YAML::Key << "hypernet_hidden" << YAML::Value << mc.hypernet_hidden;
    y << YAML::Key << "hypernet_activation" << YAML::Value << mc.hypernet_activation;
    y << YAML::Key << "mixing_weights" << YAML::Value << mc.mixing_weights;
  }
  y << YAML::Key << "seed" << YAML::Value << mc.seed;
  y << YAML::EndMap;
  y << YAML::Key << "fit" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "lr" << YAML::Value << config.fit.lr << YAML::Key << "batch" << YAML::Value << config.fit.batch;
  y << YAML::Key << "epochs" << YAML::Value << a.fit.epochs << YAML::Key << "seconds" << YAML::Value << a.fit.seconds;
  y << YAML::Key << "train" << YAML::Value;
  emitMetrics(y, a.fit.train);
  y << YAML::Key << "train_samples" << YAML::Value << a.fit.train_samples;
  y << YAML::Key << "holdout_random" << YAML::Value;
  emitMetrics(y, a.fit.holdout);
  y << YAML::Comment("a random split of the fitted episodes' steps: optimistic, neighbouring steps are alike");
  y << YAML::Key << "holdout_random_samples" << YAML::Value << a.fit.holdout_samples;
  if (a.episode_holdout) {
    y << YAML::Key << "holdout_episodes" << YAML::Value << YAML::Comment("whole episodes left out of the fit")
      << YAML::BeginMap << YAML::Key << "episodes" << YAML::Value << a.episodes_held_out << YAML::Key << "samples"
      << YAML::Value << a.episode_holdout_samples << YAML::Key << "r2" << YAML::Value << a.episode_holdout->r2
      << YAML::Key << "rmse" << YAML::Value << a.episode_holdout->rmse << YAML::EndMap;
  } else {
    y << YAML::Key << "holdout_episodes" << YAML::Value
      << (config.holdout_episodes > 0
              ? "none: needs round(holdout_episodes x episodes) >= 1 and 20 steps outside the held-out episodes"
              : "none: holdout_episodes is 0");
  }
  y << YAML::Key << "all_samples" << YAML::Value;
  emitMetrics(y, a.all);
  y << YAML::EndMap;
  const CompletenessStats& c = a.completeness;
  y << YAML::Key << "attribution" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "method" << YAML::Value << "integrated_gradients";
  y << YAML::Key << "quadrature" << YAML::Value << toString(config.ig.method);
  y << YAML::Key << "steps" << YAML::Value << config.ig.steps;
  y << YAML::Key << "baseline" << YAML::Value << toString(config.baseline);
  y << YAML::Key << "baseline_output" << YAML::Value << (a.samples ? a.attributions.baseline_output[0] : 0.0);
  y << YAML::Key << "completeness" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "abs_delta" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "median" << YAML::Value
    << c.abs_median << YAML::Key << "p90" << YAML::Value << c.abs_p90 << YAML::Key << "max" << YAML::Value << c.abs_max
    << YAML::EndMap;
  y << YAML::Key << "relative" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "median" << YAML::Value
    << c.rel_median << YAML::Key << "p90" << YAML::Value << c.rel_p90 << YAML::Key << "max" << YAML::Value << c.rel_max
    << YAML::EndMap;
  y << YAML::Key << "within_1pct" << YAML::Value << c.within_1pct;
  y << YAML::EndMap << YAML::EndMap;
  y << YAML::Key << "top_groups" << YAML::Value;
  emitRanking(y, a.group_ranking, 5);
  y << YAML::Key << "top_dimensions" << YAML::Value;
  emitRanking(y, a.dimension_ranking, 8);
  y << YAML::Key << "gait_events" << YAML::Value << YAML::BeginMap;
  for (const char* k : {"left_touchdown", "left_liftoff", "right_touchdown", "right_liftoff"}) {
    y << YAML::Key << k << YAML::Value << event_counts[k];
  }
  y << YAML::Key << "touchdown_force" << YAML::Value << config.gait.touchdown_force;
  y << YAML::Key << "liftoff_force" << YAML::Value << config.gait.liftoff_force;
  y << YAML::Key << "min_samples" << YAML::Value << config.gait.min_samples;
  y << YAML::EndMap;
  y << YAML::Key << "seconds" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "read" << YAML::Value
    << p.seconds_read << YAML::Key << "features" << YAML::Value << a.seconds_features << YAML::Key << "fit"
    << YAML::Value << a.seconds_fit << YAML::Key << "attribution" << YAML::Value << a.seconds_ig << YAML::Key << "total"
    << YAML::Value << p.seconds_total << YAML::EndMap;
  y << YAML::EndMap;
  writeFileAtomic(dir + "/summary.yaml",
                  "# reward analysis (analyse_reward; include/cassie_irl/analysis/reward_analysis.h)\n" +
                      std::string(y.c_str()) + "\n");
}

}  // namespace cassie_irl::analysis
