// IPMD: the average-reward TD target, the reward loss's direction, and the ground-truth check on
// the pendulum (an IRL agent trained only on r_theta from SAC-expert demonstrations).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/env/pendulum.h"
#include "cassie_irl/rl/ipmd.h"
#include "cassie_irl/rl/learner.h"
#include "cassie_irl/rl/pendulum_irl.h"
#include "cassie_irl/rl/sac_hooks.h"

using namespace cassie_irl;


TEST(Ipmd, TdTargetUnderBothCriteria) {
  const torch::Tensor r = torch::tensor({{1.0f}, {2.0f}}), v = torch::tensor({{10.0f}, {10.0f}});
  const torch::Tensor done = torch::tensor({{0.0f}, {1.0f}});
  const torch::Tensor avg = rl::tdTarget(r, v, done, true, 0.99, 1.5);
  EXPECT_FLOAT_EQ(avg[0][0].item<float>(), 1.0f - 1.5f + 10.0f);  // r - rho + v', no discount
  EXPECT_FLOAT_EQ(avg[1][0].item<float>(), 2.0f - 1.5f);          // nothing after a termination
  const torch::Tensor disc = rl::tdTarget(r, v, done, false, 0.99, 1.5);
  EXPECT_FLOAT_EQ(disc[0][0].item<float>(), 1.0f + 0.99f * 10.0f);
  EXPECT_FLOAT_EQ(disc[1][0].item<float>(), 2.0f);
}

TEST(Ipmd, RewardStepPushesExpertUpAndAgentDown) {
  rl::ReplayBuffer expert(256, 3, 1);
  std::mt19937 rng(1);
  std::normal_distribution<double> g(0.0, 0.1);
  for (int i = 0; i < 256; ++i) {  // the expert lives near (1, 0, 0) with action +0.5
    double o[3] = {1.0 + g(rng), g(rng), g(rng)}, a = 0.5 + g(rng);
    expert.add(o, &a, 0.0, o, false);
  }
  rl::IpmdConfig c;
  c.reward_net.hidden = {32, 32};
  c.reward_batch = 64;
  c.reward_every = 1;
  rl::Ipmd before(3, 1, c, expert);   // the initial network (both seeded alike)
  rl::Ipmd trained(3, 1, c, expert);
  // the agent lives near (-1, 0, 0) with action -0.5
  torch::Tensor ao = torch::zeros({64, 3}), aa = torch::full({64, 1}, -0.5f);
  ao.select(1, 0).fill_(-1.0f);
  for (int i = 0; i < 200; ++i) trained.hooks().after_update(ao, aa);
  double e_obs[3] = {1, 0, 0}, e_act = 0.5, a_obs[3] = {-1, 0, 0}, a_act = -0.5;
  double re0, ra0, re1, ra1;
  before.reward(e_obs, &e_act, 1, &re0);
  before.reward(a_obs, &a_act, 1, &ra0);
  trained.reward(e_obs, &e_act, 1, &re1);
  trained.reward(a_obs, &a_act, 1, &ra1);
  EXPECT_GT(re1, re0);
  EXPECT_LT(ra1, ra0);
  EXPECT_GT(re1 - ra1, 1.0);
  EXPECT_EQ(trained.rewardSteps(), 200);
  // with reward_every = 10 only every tenth learner update steps the reward
  c.reward_every = 10;
  rl::Ipmd sparse(3, 1, c, expert);
  for (int i = 0; i < 200; ++i) sparse.hooks().after_update(ao, aa);
  EXPECT_EQ(sparse.rewardSteps(), 20);
}

TEST(Ipmd, RefusesUnusableDemonstrations) {
  rl::ReplayBuffer empty(10, 3, 1);
  EXPECT_THROW(rl::Ipmd(3, 1, {}, empty), InvalidArgument);
  rl::ReplayBuffer other(10, 4, 1);
  double o[4] = {0, 0, 0, 0}, a = 0;
  other.add(o, &a, 0, o, false);
  EXPECT_THROW(rl::Ipmd(3, 1, {}, other), InvalidArgument);
  rl::ReplayBuffer bad(10, 3, 1);
  double n[3] = {0, std::nan(""), 0};
  bad.add(n, &a, 0, n, false);
  EXPECT_THROW(rl::Ipmd(3, 1, {}, bad), InvalidArgument);
}

TEST(Ipmd, RecoversThePendulumRewardFromDemonstrations) {
  // the CI budget: a 12 000-step SAC expert, then 30 000 IPMD steps (average reward,
  // lr_reward 3e-5, a reward step every 10 updates) that never see the true reward
  const rl::PendulumExpert expert = rl::trainPendulumExpert(12000, 1);
  const rl::PendulumIrlResult r = rl::runPendulumIrl(expert, {"average", true, 3e-5, false, 10}, 30000, 1);
  std::cout << "[ ipmd ] pendulum: expert " << expert.expert_return << ", random " << expert.random_return
            << ", IRL agent (last 3 evals) " << r.irl_return << " -> " << 100 * r.progress
            << "% of the way; Pearson(r_theta, r) over expert + agent " << r.pearson_visited << ", over the box "
            << r.pearson_box << "; " << r.wall_seconds << " s; evals:";
  for (const auto& e : r.evals) std::cout << " " << e.mean_return;
  std::cout << "\n";
  EXPECT_GE(r.progress, 0.8);
  EXPECT_GE(r.pearson_visited, 0.4);
}
