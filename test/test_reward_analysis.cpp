// The reward analysis of a stream (analysis/reward_analysis.h), the core of analyse_reward and
// of the feature_attribution node: its inputs are those of r_theta and of the features, its
// outputs are consistent with the parts it is made of, and its files hold what they say.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cassie_irl/analysis/reward_analysis.h"
#include "cassie_irl/common/errors.h"
#include "cassie_irl/env/stream_view_factory.h"
#include "cassie_irl/sim/sim_config.h"
#include "stream_fixture.h"

using namespace cassie_irl;
using namespace cassie_irl::analysis;

namespace {

const char* kReward = "test/data/reward_small_a.yaml";

// config/imitation.yaml, urdf/cassie.xml, config/gait/walk.traj, start phase 0
env::ImitationStreamView makeView() { return env::loadStreamView({}).view; }

// a small model: the tests check the plumbing, not the fit
ValueDecompositionConfig smallModel(MixerType mixer) {
  ValueDecompositionConfig c;
  c.mixer = mixer;
  c.utility_hidden = {16};
  c.embed = 8;
  c.hypernet_hidden = 16;
  return c;
}

RewardAnalysisConfig quickConfig() {
  RewardAnalysisConfig c;
  c.fit.epochs = 30;
  c.fit.batch = 32;
  c.fit.lr = 3e-3;
  return c;
}

std::vector<std::string> readLines(const std::string& path) {
  std::ifstream f(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(f, l);) lines.push_back(l);
  return lines;
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string part; std::getline(in, part, ',');) out.push_back(part);
  return out;
}

// the fixture stream and its analysis, computed once for the tests below
struct Analysed {
  std::vector<test::FixtureEpisode> episodes = test::simulateEpisodes(3, 30, 1);
  std::vector<env::ControlStep> steps = test::toSteps(episodes);
  env::ImitationStreamView view = makeView();
  rl::RewardModel reward = rl::RewardModel::fromFile(sim::resolvePath(kReward), env::kObsDim, env::kActDim);
  FeatureSet features;
  ValueDecomposition model{features.groups(), smallModel(MixerType::kQmix)};
  RewardAnalysisConfig config = quickConfig();
  RewardAnalysis result = analyseReward(steps, view, reward, features, model, config);
};

const Analysed& analysed() {
  static const Analysed a;
  return a;
}

}  // namespace

TEST(RewardAnalysis, StepInputsGiveTheFeaturesTheResidualInRadians) {
  const auto episodes = test::simulateEpisodes(1, 5, 2);
  const env::ImitationStreamView view = makeView();
  FeatureSet features;
  const int action = features.groups()[features.groupIndex("action")].offset;
  for (std::size_t k = 0; k < episodes[0].targets.size(); ++k) {
    const StepInputs in = stepInputs(view, episodes[0].states[k], episodes[0].targets[k].q, k);
    const std::vector<double> x = features.compute(episodes[0].states[k], in.delta_a);
    for (int m = 0; m < env::kActDim; ++m) {
      EXPECT_NEAR(in.delta_a[m], episodes[0].delta_a[k][m], 1e-12) << "step " << k << " motor " << m;
      EXPECT_NEAR(in.action[m] * view.actionScale(), episodes[0].delta_a[k][m], 1e-12);
      EXPECT_DOUBLE_EQ(x[action + m], in.delta_a[m]);
    }
  }
}

TEST(RewardAnalysis, OutputsAgreeWithTheirParts) {
  const Analysed& a = analysed();
  const RewardAnalysis& r = a.result;
  const int n = static_cast<int>(a.steps.size()), d = a.features.dim();
  ASSERT_GE(n, 60);
  ASSERT_EQ(r.samples, n);
  ASSERT_EQ(r.dim, 45);
  EXPECT_EQ(r.episodes, 3);
  FeatureSet features;
  std::vector<double> x(d);
  for (int i = 0; i < n; ++i) {
    const env::ControlStep& s = a.steps[i];
    EXPECT_EQ(r.episode[i], s.episode);
    EXPECT_EQ(r.step[i], s.step);
    const StepInputs in = stepInputs(a.view, s.state, s.target.q, s.step);
    EXPECT_DOUBLE_EQ(r.r_theta[i], a.reward.evaluate(in.observation.data(), in.action.data())) << "sample " << i;
    EXPECT_DOUBLE_EQ(r.r_imitation[i], a.view.reward(s.next_state, s.step).total);
    features.compute(s.state, in.delta_a, x.data());
    for (int j = 0; j < d; ++j) EXPECT_DOUBLE_EQ(r.features[static_cast<std::size_t>(i) * d + j], x[j]);
    // group attributions are the sums of their dimensions'
    for (const FeatureGroup& g : a.features.groups()) {
      double sum = 0.0;
      for (int j = g.offset; j < g.offset + g.dim; ++j) sum += r.attributions.feature(i, j);
      EXPECT_NEAR(r.attributions.groupValue(i, a.features.groupIndex(g.name)), sum, 1e-6 * (1.0 + std::abs(sum)));
    }
    // the model computes in float32: agreement to its precision, not bit for bit across batch sizes
    const double f = a.model.evaluateOne(x);
    EXPECT_NEAR(r.attributions.output[i], f, 1e-6 * (1.0 + std::abs(f)));
    // the last of the three episodes is left out of the fit
    EXPECT_EQ(bool(r.held_out[i]), s.episode == 2);
  }
  EXPECT_EQ(r.episodes_held_out, 1);
  ASSERT_TRUE(r.episode_holdout.has_value());
  EXPECT_TRUE(std::isfinite(r.episode_holdout->r2));
  EXPECT_EQ(r.fit.train_samples + r.fit.holdout_samples + r.episode_holdout_samples, n);
  // zero baseline: F(x') the same for all; completeness as the acceptance asks on the model
  const double f0 = r.attributions.baseline_output[0];
  for (int i = 0; i < n; ++i) EXPECT_NEAR(r.attributions.baseline_output[i], f0, 1e-6 * (1.0 + std::abs(f0)));
  EXPECT_GE(r.completeness.within_1pct, 0.95);
  EXPECT_LE(r.completeness.rel_median, 1e-3);
  // rankings: every group / dimension once, largest mean |attribution| first
  ASSERT_EQ(r.group_ranking.size(), a.features.groups().size());
  ASSERT_EQ(r.dimension_ranking.size(), static_cast<std::size_t>(d));
  for (std::size_t i = 1; i < r.dimension_ranking.size(); ++i) {
    EXPECT_GE(r.dimension_ranking[i - 1].mean_abs, r.dimension_ranking[i].mean_abs);
  }
  // gait events: those of the detector on each episode's foot forces, dated to their rows
  std::size_t next = 0;
  for (std::uint64_t e = 0; e < 3; ++e) {
    std::vector<std::array<double, model::kNumLegs>> force;
    std::vector<int> rows;
    for (int i = 0; i < n; ++i) {
      if (a.steps[i].episode != e) continue;
      rows.push_back(i);
      force.push_back({a.steps[i].state.foot_wrench[0][2], a.steps[i].state.foot_wrench[1][2]});
    }
    for (const GaitEvent& g : detectGaitEvents(force)) {
      ASSERT_LT(next, r.gait_events.size());
      const AnalysisGaitEvent& got = r.gait_events[next++];
      EXPECT_EQ(got.sample, static_cast<std::size_t>(rows[g.sample]));
      EXPECT_EQ(got.episode, e);
      EXPECT_EQ(got.step, a.steps[rows[g.sample]].step);
      EXPECT_EQ(got.leg, g.leg);
      EXPECT_EQ(got.type, g.type);
    }
  }
  EXPECT_EQ(next, r.gait_events.size());
  EXPECT_GT(r.gait_events.size(), 0u) << "the stumbling fixture should lift and plant its feet";
}

TEST(RewardAnalysis, WritesTheDocumentedFiles) {
  const Analysed& a = analysed();
  const std::string dir = "/tmp/cassie_irl_test_reward_analysis";
  std::filesystem::remove_all(dir);
  AnalysisProvenance p;
  p.command = "test";
  p.bag = "in-process";
  p.reward_file = kReward;
  writeRewardAnalysis(dir, a.result, a.features, a.model, a.config, p);
  const int n = a.result.samples, d = a.features.dim(), g = static_cast<int>(a.features.groups().size());

  const std::vector<std::string> rows = readLines(dir + "/attributions.csv");
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(n + 1));
  const std::vector<std::string> header = splitCsv(rows[0]);
  ASSERT_EQ(header.size(), static_cast<std::size_t>(9 + 2 * d + g));
  EXPECT_EQ(header[4], "r_theta");
  EXPECT_EQ(header[6], "vdn");
  EXPECT_EQ(header[8], "delta");
  EXPECT_EQ(header[9], "value.state.left_hip_roll");
  EXPECT_EQ(header[9 + d], "attr.state.left_hip_roll");
  EXPECT_EQ(header[9 + 2 * d], "group.state");
  const std::vector<std::string> first = splitCsv(rows[1]);
  ASSERT_EQ(first.size(), header.size());
  EXPECT_NEAR(std::stod(first[4]), a.result.r_theta[0], 1e-9 * (1 + std::abs(a.result.r_theta[0])));
  EXPECT_NEAR(std::stod(first[9 + d]), a.result.attributions.feature(0, 0), 1e-8);

  const std::vector<std::string> ranking = readLines(dir + "/ranking.csv");
  ASSERT_EQ(ranking.size(), static_cast<std::size_t>(1 + g + d));
  EXPECT_EQ(ranking[0], "level,rank,name,unit,mean_abs,mean");
  EXPECT_EQ(splitCsv(ranking[1])[0], "group");
  EXPECT_EQ(splitCsv(ranking[1])[2], a.result.group_ranking[0].name);
  EXPECT_EQ(splitCsv(ranking[1 + g])[2], a.result.dimension_ranking[0].name);

  const std::vector<std::string> events = readLines(dir + "/gait_events.csv");
  ASSERT_EQ(events.size(), a.result.gait_events.size() + 1);
  EXPECT_EQ(events[0], "sample,episode,step,time,leg,event");

  const YAML::Node s = YAML::LoadFile(dir + "/summary.yaml");
  EXPECT_EQ(s["samples"].as<int>(), n);
  EXPECT_EQ(s["episodes"].as<int>(), 3);
  EXPECT_NEAR(s["fit"]["holdout_random"]["r2"].as<double>(), a.result.fit.holdout.r2, 1e-6);
  EXPECT_TRUE(s["fit"]["holdout_episodes"]["r2"].IsDefined());
  EXPECT_EQ(s["attribution"]["baseline"].as<std::string>(), "zero");
  EXPECT_EQ(s["attribution"]["steps"].as<int>(), 50);
  EXPECT_EQ(s["top_dimensions"].size(), 8u);
  EXPECT_EQ(s["top_dimensions"][0]["name"].as<std::string>(), a.result.dimension_ranking[0].name);
  EXPECT_EQ(s["features"]["groups"].size(), static_cast<std::size_t>(g));
  EXPECT_TRUE(s["gait_events"]["left_touchdown"].IsDefined());
  EXPECT_TRUE(s["seconds"]["fit"].IsDefined());
}

TEST(RewardAnalysis, MeanBaselineAndVdnMixerOnGroupSubset) {
  const auto episodes = test::simulateEpisodes(1, 25, 3);
  const std::vector<env::ControlStep> steps = test::toSteps(episodes);
  const env::ImitationStreamView view = makeView();
  const rl::RewardModel reward = rl::RewardModel::fromFile(sim::resolvePath(kReward), env::kObsDim, env::kActDim);
  FeatureSet features({"foot_force", "com_velocity", "pelvis_pitch"});
  ValueDecomposition model(features.groups(), smallModel(MixerType::kVdn));
  RewardAnalysisConfig c = quickConfig();
  c.baseline = BaselineType::kMean;
  const RewardAnalysis r = analyseReward(steps, view, reward, features, model, c);
  EXPECT_EQ(r.dim, 6);
  EXPECT_EQ(r.episodes_held_out, 0);  // one episode: nothing to hold out
  EXPECT_FALSE(r.episode_holdout.has_value());
  const std::vector<double> mean = model.featureMean();
  ASSERT_EQ(r.baseline.size(), mean.size());
  for (std::size_t j = 0; j < mean.size(); ++j) EXPECT_DOUBLE_EQ(r.baseline[j], mean[j]);
  EXPECT_NEAR(r.attributions.baseline_output[0], model.evaluateOne(mean),
              1e-6 * (1.0 + std::abs(model.evaluateOne(mean))));
  EXPECT_GE(r.completeness.within_1pct, 0.95);
}

TEST(RewardAnalysis, RefusesInputsItCannotUse) {
  const auto episodes = test::simulateEpisodes(1, 12, 4);
  const std::vector<env::ControlStep> steps = test::toSteps(episodes);
  const env::ImitationStreamView view = makeView();
  FeatureSet features;
  ValueDecomposition model(features.groups(), smallModel(MixerType::kVdn));
  // a reward of other input sizes (the same 79 inputs, split 70 + 9)
  std::ifstream f(sim::resolvePath(kReward));
  std::stringstream text;
  text << f.rdbuf();
  std::string yaml = text.str();
  yaml.replace(yaml.find("obs_dim: 69"), 11, "obs_dim: 70");
  yaml.replace(yaml.find("act_dim: 10"), 11, "act_dim: 9");
  const rl::RewardModel other = rl::RewardModel::fromText(yaml, "other sizes");
  try {
    analyseReward(steps, view, other, features, model, quickConfig());
    FAIL() << "a reward on 70 + 9 inputs should be refused";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("obs_dim 70"), std::string::npos) << e.what();
  }
  // too few steps to fit
  const rl::RewardModel reward = rl::RewardModel::fromFile(sim::resolvePath(kReward), env::kObsDim, env::kActDim);
  const std::vector<env::ControlStep> few(steps.begin(), steps.begin() + 5);
  EXPECT_THROW(analyseReward(few, view, reward, features, model, quickConfig()), InvalidArgument);
  // a model on other groups than the features'
  FeatureSet other_features({"foot_force"});
  EXPECT_THROW(analyseReward(steps, view, reward, other_features, model, quickConfig()), InvalidArgument);
  // a bad baseline name
  EXPECT_THROW(parseBaselineType("median"), ConfigError);
}
