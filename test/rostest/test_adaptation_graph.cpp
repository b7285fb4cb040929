// rostest (adaptation.test): the adaptation MDP on a terrain map, in the graph and in process.
#include <cassie_irl/RewardTerms.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <map>
#include <mutex>

#include "cassie_irl/control/policy_network.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/ros/graph_source.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;

namespace {
std::string env_config = "test/data/adaptation_graph.yaml";
int evaluation_map = 3;
std::mutex mutex;
std::map<std::pair<std::uint64_t, std::uint64_t>, RewardTerms> published;  // (episode, step)

void onReward(const RewardTerms::ConstPtr& m) {
  std::lock_guard<std::mutex> l(mutex);
  published[{m->episode, m->step}] = *m;
}
}  // namespace

TEST(AdaptationGraph, SameTransitionsAndRewardTermsAsInProcessOnATerrainMap) {
  ros::NodeHandle nh;
  ros::Subscriber sub = nh.subscribe("/cassie/reward_net/reward", 1000, onReward);
  graph::GraphSourceConfig gc;
  gc.ns = "/cassie";
  gc.env_config = env_config;
  graph::GraphSource source(nh, gc);
  env::ImitationEnvConfig ec = env::loadImitationEnvConfig(sim::resolvePath(env_config));
  ec.sim.terrain_seed = sim::evaluationMapSeed(evaluation_map);  // the bridge's map, for every episode
  ASSERT_EQ(ec.terrain_maps, env::TerrainMaps::kStatic);
  env::ImitationEnv env(ec);
  const control::ImitationPolicyFile expert =
      control::loadImitationPolicyFile(sim::resolvePath("config/policies/expert_mlp.yaml"), env::kObsDim, env::kActDim);
  ASSERT_EQ(expert.action_scale, ec.action_scale);

  std::vector<double> obs(env::kObsDim), next(env::kObsDim);
  source.reset();
  env.reset(obs.data());
  ASSERT_GT(env.sim().heightfield().maxHeight(), 0.25);  // the gradual terrain, not the plane
  auto worstOf = [](const std::vector<double>& a, const std::vector<double>& b) {
    double w = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) w = std::max(w, std::abs(a[i] - b[i]));
    return w;
  };
  EXPECT_LT(worstOf(source.obs(), obs), 1e-9) << "first observation";
  std::map<std::pair<std::uint64_t, std::uint64_t>, env::RewardBreakdown> in_process;
  std::uint64_t episode = source.episode();
  int steps = 0, ends = 0;
  double worst_obs = 0.0, max_x = 0.0;
  Eigen::VectorXd o(env::kObsDim), out(env::kActDim);
  while (steps < 300) {
    for (int i = 0; i < env::kObsDim; ++i) o(i) = source.obs()[i];
    expert.network->evaluate(o, out);
    std::vector<double> a(env::kActDim);
    env::Action da{};
    for (int k = 0; k < env::kActDim; ++k) {
      a[k] = out(k);
      da[k] = ec.action_scale * a[k];
    }
    const env::StepResult r = env.step(da, next.data());
    source.step(a);
    ++steps;
    const std::string at = "step " + std::to_string(steps);
    const env::RewardBreakdown& b = env.lastRewards();
    in_process[{episode, static_cast<std::uint64_t>(env.steps() - 1)}] = b;
    max_x = std::max(max_x, env.sim().sensors().pelvis_position[0]);
    EXPECT_NEAR(source.rewards()[0], r.reward, 1e-9) << at;
    EXPECT_NEAR(source.lastRewards().hand, b.hand, 1e-9) << at;
    EXPECT_NEAR(source.lastRewards().learned, b.learned, 1e-9) << at;
    EXPECT_NEAR(source.lastRewards().regulariser, b.regulariser, 1e-9) << at;
    EXPECT_EQ(static_cast<bool>(source.terminated()[0]), r.terminated) << at;
    EXPECT_EQ(static_cast<bool>(source.truncated()[0]), r.truncated) << at;
    if (r.terminated || r.truncated) {
      worst_obs = std::max(worst_obs, worstOf(source.finalObs(), next));
      env.reset(obs.data());
      episode = source.episode();
      ++ends;
    } else {
      obs = next;
    }
    worst_obs = std::max(worst_obs, worstOf(source.obs(), obs));
  }
  EXPECT_LT(worst_obs, 1e-9);
  EXPECT_GE(ends, 2);
  EXPECT_GT(max_x, 2.0);  // walked off the flat spawn disc onto the terrain
  // reward_net's terms of every step it published
  ros::Duration(0.5).sleep();
  std::lock_guard<std::mutex> l(mutex);
  int checked = 0;
  for (const auto& [key, b] : in_process) {
    const auto p = published.find(key);
    if (p == published.end()) continue;
    const RewardTerms& m = p->second;
    const std::string at = "episode " + std::to_string(key.first) + " step " + std::to_string(key.second);
    EXPECT_NEAR(m.r_hand, b.hand, 1e-9) << at;
    EXPECT_NEAR(m.r_regulariser, b.regulariser, 1e-9) << at;
    EXPECT_NEAR(m.r_theta, b.learned, 1e-9) << at;
    EXPECT_NEAR(m.r_imitation, b.imitation, 1e-9) << at;
    EXPECT_NEAR(m.r_total, b.total, 1e-9) << at;
    ++checked;
  }
  std::cout << "[adaptation graph] " << steps << " steps, " << ends << " episode ends, furthest pelvis x " << max_x
            << " m; worst observation difference " << worst_obs << "; reward_net terms checked on " << checked
            << " steps\n";
  EXPECT_GE(checked, 250);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_adaptation_graph");
  ros::NodeHandle pnh("~");
  pnh.getParam("env_config", env_config);
  pnh.getParam("evaluation_map", evaluation_map);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
