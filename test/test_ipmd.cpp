// IPMD: the average-reward TD target, the reward loss's direction, and the ground-truth check on
// the pendulum (an IRL agent trained only on r_theta from SAC-expert demonstrations).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/env/pendulum.h"
#include "cassie_irl/rl/imitation_irl.h"
#include "cassie_irl/rl/ipmd.h"
#include "cassie_irl/rl/learner.h"
#include "cassie_irl/rl/pendulum_irl.h"
#include "cassie_irl/rl/reward_model.h"
#include "rl/sac_hooks.h"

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
  rl::Ipmd before(3, 1, c, expert);  // the initial network (both seeded alike)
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

TEST(Ipmd, SquaredPenaltyBoundsTheRewardScaleWhereTheRmsPenaltyDoesNot) {
  // an expert and an agent that stay apart: the separation term pushes r_theta apart forever;
  // lambda mean(r^2) stops it near +-1/lambda, lambda sqrt(mean r^2) does not (lambda < 2)
  rl::ReplayBuffer expert(256, 3, 1);
  for (int i = 0; i < 256; ++i) {
    double o[3] = {1.0, 0.0, 0.0}, a = 0.5;
    expert.add(o, &a, 0.0, o, false);
  }
  torch::Tensor ao = torch::zeros({64, 3}), aa = torch::full({64, 1}, -0.5f);
  ao.select(1, 0).fill_(-1.0f);
  auto scaleAfter = [&](const std::string& penalty) {
    rl::IpmdConfig c;
    c.reward_net.hidden = {32, 32};
    c.reward_batch = 64;
    c.reward_every = 1;
    c.lr_reward = 1e-2;
    c.reward_l2 = 0.5;
    c.reward_penalty = penalty;
    rl::Ipmd ipmd(3, 1, c, expert);
    for (int i = 0; i < 1500; ++i) ipmd.hooks().after_update(ao, aa);
    double e_obs[3] = {1, 0, 0}, e_act = 0.5, r;
    ipmd.reward(e_obs, &e_act, 1, &r);
    return r;
  };
  const double square = scaleAfter("square"), rms = scaleAfter("rms");
  std::cout << "[penalty] expert r_theta after 1500 reward steps (lambda 0.5): square " << square << ", rms " << rms
            << "\n";
  EXPECT_NEAR(square, 1.0 / 0.5, 0.5);
  EXPECT_GT(rms, 3.0 * square);
}

TEST(Ipmd, MirrorDescentTermIsTheKlToThePreviousPolicy) {
  // closed form: zero for equal Gaussians; KL(N(0, 1) || N(1, 2^2)) = ln 2 + 2/8 - 1/2
  const torch::Tensor m = torch::tensor({{0.3f, -0.2f}}), l = torch::tensor({{-0.5f, 0.1f}});
  EXPECT_EQ(rl::gaussianKl(m, l, m, l).item<float>(), 0.0f);
  EXPECT_NEAR(rl::gaussianKl(torch::zeros({1, 1}), torch::zeros({1, 1}), torch::ones({1, 1}),
                             torch::full({1, 1}, std::log(2.0f)))
                  .item<float>(),
              std::log(2.0) + 0.25 - 0.5, 1e-6);
  // eta = 0: the SAC step, no KL computed; eta > 0: the policy stays nearer pi_k
  rl::ReplayBuffer buffer(512, 3, 1);
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int i = 0; i < 512; ++i) {
    double o[3] = {g(rng), g(rng), g(rng)}, a = std::tanh(g(rng)), o2[3] = {g(rng), g(rng), g(rng)};
    buffer.add(o, &a, o[0] - a * a, o2, false);
  }
  rl::SacConfig sc;
  sc.policy.hidden = sc.critic.hidden = {32, 32};
  sc.batch = 64;
  sc.lr_policy = 3e-3;
  auto klAfter = [&](double eta) {
    rl::Sac sac(3, 1, sc);
    rl::UpdateHooks h;
    h.mirror_eta = eta;
    h.mirror_period = 1000;  // pi_k stays the initial policy for the whole run
    rl::SacMetrics first, last;
    for (int i = 0; i < 60; ++i) (i == 0 ? first : last) = sac.update(buffer, nullptr, eta >= 0 ? &h : nullptr);
    EXPECT_EQ(first.mirror_kl, 0.0);  // pi_k is a copy of the policy before its first step
    return last.mirror_kl;
  };
  EXPECT_EQ(klAfter(-1), 0.0);  // no hooks: no KL term
  const double free_kl = klAfter(1e-9), held_kl = klAfter(50.0);
  std::cout << "[mirror] KL to pi_0 after 60 updates: eta ~0 " << free_kl << ", eta 50 " << held_kl << "\n";
  EXPECT_GT(free_kl, 1e-4);
  EXPECT_LT(held_kl, 0.5 * free_kl) << "eta 50 KL " << held_kl << " vs eta ~0 KL " << free_kl;
}

TEST(Ipmd, ExportedRewardEvaluatesAlikeWithoutLibTorch) {
  rl::ReplayBuffer expert(64, 5, 2);
  std::mt19937 rng(2);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int i = 0; i < 64; ++i) {
    double o[5] = {g(rng), g(rng), g(rng), g(rng), g(rng)}, a[2] = {std::tanh(g(rng)), std::tanh(g(rng))};
    expert.add(o, a, 0.0, o, false);
  }
  rl::IpmdConfig c;
  c.reward_net.hidden = {16, 16};
  rl::Ipmd ipmd(5, 2, c, expert);
  const std::string dir = testing::TempDir() + "/cassie_irl_reward_export";
  std::filesystem::create_directories(dir);
  ipmd.exportReward(dir + "/reward.yaml", {{"version", "3"}});
  const rl::RewardModel model = rl::RewardModel::fromFile(dir + "/reward.yaml", 5, 2);
  EXPECT_EQ(model.version(), 3u);
  EXPECT_FALSE(model.stateOnly());
  for (int i = 0; i < 64; ++i) {
    const std::vector<double> o(expert.obs(i), expert.obs(i) + 5), a(expert.action(i), expert.action(i) + 2);
    double torch_r;
    ipmd.reward(o.data(), a.data(), 1, &torch_r);
    EXPECT_NEAR(model.evaluate(o.data(), a.data()), torch_r, 1e-5);
  }
  // a reward of other sizes, a policy file given as a reward: clear errors
  EXPECT_THROW(rl::RewardModel::fromFile(dir + "/reward.yaml", 69, 10), ConfigError);
  EXPECT_THROW(rl::RewardModel::fromFile("config/policies/example_mlp.yaml"), ConfigError);
  EXPECT_THROW(rl::RewardModel::fromFile(dir + "/missing.yaml"), ConfigError);
  // LibTorch checkpoint round trip, and one of another network shape refused
  ipmd.saveReward(dir + "/reward.pt");
  rl::Ipmd other(5, 2, c, expert);
  other.loadReward(dir + "/reward.pt");
  double r1, r2, o0[5] = {0.1, -0.2, 0.3, 0.0, 1.0}, a0[2] = {0.5, -0.5};
  ipmd.reward(o0, a0, 1, &r1);
  other.reward(o0, a0, 1, &r2);
  EXPECT_EQ(r1, r2);
  rl::IpmdConfig wide = c;
  wide.reward_net.hidden = {32, 32};
  rl::Ipmd wrong(5, 2, wide, expert);
  EXPECT_THROW(wrong.loadReward(dir + "/reward.pt"), ConfigError);
  { std::ofstream(dir + "/truncated.pt") << "not an archive"; }
  EXPECT_THROW(other.loadReward(dir + "/truncated.pt"), ConfigError);
}

TEST(Ipmd, NeverWritesNonFiniteRewardWeights) {
  rl::ReplayBuffer expert(16, 3, 1);
  double o[3] = {0.1, 0.2, 0.3}, a = 0.5;
  for (int i = 0; i < 16; ++i) expert.add(o, &a, 0.0, o, false);
  rl::IpmdConfig c;
  c.reward_net.hidden = {8};
  c.reward_every = 1;
  rl::Ipmd ipmd(3, 1, c, expert);
  const std::string path = testing::TempDir() + "/cassie_irl_nan_reward.pt";
  ipmd.saveReward(path);
  const auto good_size = std::filesystem::file_size(path);
  double before;
  ipmd.reward(o, &a, 1, &before);
  // an agent batch holding NaN makes the reward loss NaN: the step is refused, the hooks report
  // it (the learner stops), the weights stay as they were and nothing non-finite is written
  torch::Tensor bad_obs = torch::full({4, 3}, std::nanf("")), bad_act = torch::zeros({4, 1});
  ipmd.hooks().after_update(bad_obs, bad_act);
  EXPECT_FALSE(ipmd.healthy());
  EXPECT_FALSE(ipmd.hooks().healthy());
  EXPECT_FALSE(rl::hooksHealthy(&ipmd.hooks()));
  double after;
  ipmd.reward(o, &a, 1, &after);
  EXPECT_EQ(before, after);
  EXPECT_THROW(ipmd.saveReward(path), SimulationError);
  EXPECT_THROW(ipmd.exportReward(path + ".yaml", {}), SimulationError);
  EXPECT_EQ(std::filesystem::file_size(path), good_size);
  EXPECT_FALSE(std::filesystem::exists(path + ".yaml"));
}

TEST(Ipmd, CassieStageTwoWritesVersionedWeightsAndResumes) {
  // the plumbing of stage two on Cassie at a tiny budget: demonstrations from reference-tracking
  // rollouts (delta-a = 0), two sittings, weights written at every checkpoint with rising versions
  env::ImitationEnvConfig ec = env::loadImitationEnvConfig("config/imitation.yaml");
  env::ImitationEnv env(ec);
  rl::ReplayBuffer demos(400, env::kObsDim, env::kActDim);
  std::vector<double> obs(env::kObsDim), next(env::kObsDim), zero(env::kActDim, 0.0);
  env.reset(obs.data());
  while (demos.size() < 300) {
    const env::StepResult r = env.step(zero.data(), next.data());
    demos.add(obs.data(), zero.data(), 0.0, next.data(), r.terminated);
    obs = next;
    if (r.terminated || r.truncated) env.reset(obs.data());
  }
  rl::ImitationIrlConfig c = rl::loadImitationIrlConfig("config/ipmd_cassie.yaml");
  c.num_envs = 2;
  c.sac.policy.hidden = c.sac.critic.hidden = {32};
  c.sac.batch = 64;
  c.ipmd.reward_net.hidden = {32};
  c.ipmd.reward_batch = 64;
  c.learner.total_steps = 400;
  c.learner.start_steps = 100;
  c.learner.update_after = 100;
  c.learner.eval_every = 0;
  c.learner.checkpoint_every = 200;
  c.learner.replay_capacity = 2000;
  c.learner.concurrent = false;
  c.learner.progress = false;
  c.learner.out_dir = testing::TempDir() + "/cassie_irl_stage_two";
  std::filesystem::remove_all(c.learner.out_dir);
  std::vector<rl::IrlCheckpoint> seen;
  auto record = [&](const rl::IrlCheckpoint& k) { seen.push_back(k); };
  const rl::ImitationIrlResult first = rl::trainImitationIrl(c, demos, "test", record);
  EXPECT_EQ(first.train.steps, 400);
  EXPECT_EQ(first.demonstrations, 300);
  ASSERT_GE(seen.size(), 2u);
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GT(seen[i].version, seen[i - 1].version);
  const rl::RewardModel reward = rl::RewardModel::fromFile(seen.back().reward_file, env::kObsDim, env::kActDim);
  EXPECT_EQ(reward.version(), seen.back().version);
  EXPECT_TRUE(std::filesystem::exists(c.learner.out_dir + "/provenance.yaml"));
  // a second sitting continues the run: the versions go on rising
  const std::uint32_t last = seen.back().version;
  c.learner.total_steps = 600;
  const rl::ImitationIrlResult second = rl::trainImitationIrl(c, demos, "test", record);
  EXPECT_TRUE(second.train.resumed);
  EXPECT_EQ(second.train.steps, 600);
  EXPECT_GT(seen.back().version, last);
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
