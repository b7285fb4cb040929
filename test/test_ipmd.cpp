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
#include "cassie_irl/rl/sac_hooks.h"

using namespace cassie_irl;

namespace {

rl::SacConfig smallSac(std::uint64_t seed) {
  rl::SacConfig c;
  c.policy.hidden = c.critic.hidden = {64, 64};
  c.batch = 128;
  c.seed = seed;
  return c;
}

rl::LearnerConfig pendulumLearner(const std::string& dir, long steps) {
  rl::LearnerConfig lc;
  lc.total_steps = steps;
  lc.start_steps = 1000;
  lc.update_after = 500;
  lc.eval_every = 3000;
  lc.eval_episodes = 5;
  lc.checkpoint_every = 0;
  lc.out_dir = dir;
  lc.resume = false;
  lc.progress = false;
  std::filesystem::remove_all(dir);
  return lc;
}

std::vector<std::unique_ptr<env::Env>> pendulums(std::uint64_t seed) {
  std::vector<std::unique_ptr<env::Env>> envs;
  envs.push_back(std::make_unique<env::PendulumEnv>(env::PendulumConfig{"urdf/pendulum.xml", 200, 5, seed}));
  return envs;
}

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size());
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) ma += a[i] / n, mb += b[i] / n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

// rollouts of a policy into a buffer of (s, a in policy units, true r, s')
void rollout(rl::Sac& policy, int episodes, std::uint64_t seed, rl::ReplayBuffer& out, bool deterministic) {
  env::PendulumEnv e(env::PendulumConfig{"urdf/pendulum.xml", 200, 5, seed});
  double obs[3], next[3], a, u;
  for (int ep = 0; ep < episodes; ++ep) {
    e.reset(obs);
    for (;;) {
      policy.act(obs, 1, &a, deterministic);
      u = a * env::PendulumEnv::kMaxTorque;
      const env::StepResult r = e.step(&u, next);
      out.add(obs, &a, r.reward, next, r.terminated);
      std::copy(next, next + 3, obs);
      if (r.terminated || r.truncated) break;
    }
  }
}

}  // namespace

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
  rl::Ipmd ipmd(3, 1, c, expert);
  // the agent lives near (-1, 0, 0) with action -0.5
  torch::Tensor ao = torch::zeros({64, 3}), aa = torch::full({64, 1}, -0.5f);
  ao.select(1, 0).fill_(-1.0f);
  double e_obs[3] = {1, 0, 0}, e_act = 0.5, a_obs[3] = {-1, 0, 0}, a_act = -0.5;
  double re0, ra0, re1, ra1;
  ipmd.reward(e_obs, &e_act, 1, &re0);
  ipmd.reward(a_obs, &a_act, 1, &ra0);
  for (int i = 0; i < 200; ++i) ipmd.hooks().after_update(ao, aa);
  ipmd.reward(e_obs, &e_act, 1, &re1);
  ipmd.reward(a_obs, &a_act, 1, &ra1);
  EXPECT_GT(re1, re0);
  EXPECT_LT(ra1, ra0);
  EXPECT_GT(re1 - ra1, 1.0);
  EXPECT_EQ(ipmd.rewardSteps(), 200);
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
  // 1. an expert by SAC on the true reward
  env::VecEnv expert_vec(pendulums(1), 1);
  rl::VecEnvSource expert_src(expert_vec);
  rl::Sac expert(3, 1, smallSac(1));
  // every evaluation, and the expert's and random policy's scores, on the same 10 episodes
  auto eval = [](rl::Sac& s) {
    env::PendulumEnv fixed(env::PendulumConfig{"urdf/pendulum.xml", 200, 5, 99});
    return rl::evaluatePolicy(s, fixed, 10);
  };
  rl::trainSac(expert_src, expert, pendulumLearner("/tmp/cassie_irl_test_ipmd_expert", 12000), eval);
  // 2. its demonstrations (the stochastic policy, as maximum entropy IRL assumes)
  rl::ReplayBuffer demos(4000, 3, 1);
  rollout(expert, 10, 500, demos, false);
  // 3. IPMD: a fresh agent that never sees the true reward
  rl::IpmdConfig ic;
  ic.reward_net.hidden = {64, 64};
  ic.reward_batch = 128;
  ic.lr_reward = 3e-5;
  rl::Ipmd ipmd(3, 1, ic, demos);
  env::VecEnv agent_vec(pendulums(12), 1);
  rl::VecEnvSource agent_src(agent_vec);
  rl::Sac agent(3, 1, smallSac(12));
  const rl::TrainResult r = rl::trainSac(agent_src, agent, pendulumLearner("/tmp/cassie_irl_test_ipmd", 21000), eval, &ipmd.hooks());
  // 4. returns under the true reward, on the same evaluation episodes
  const double expert_return = eval(expert).mean_return;
  std::mt19937 rng(0);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  env::PendulumEnv random_env(env::PendulumConfig{"urdf/pendulum.xml", 200, 5, 99});
  double random_return = 0.0, obs[3];
  for (int e = 0; e < 10; ++e) {
    random_env.reset(obs);
    for (int t = 0; t < 200; ++t) {
      const double a = u(rng);
      random_return += random_env.step(&a, obs).reward / 10;
    }
  }
  double irl_return = 0.0;
  const int n_evals = static_cast<int>(r.evals.size());
  for (int i = std::max(0, n_evals - 3); i < n_evals; ++i) irl_return += r.evals[i].mean_return / std::min(3, n_evals);
  const double progress = (irl_return - random_return) / (expert_return - random_return);
  // 5. correlation of r_theta with the true reward over expert and agent state-actions
  rl::ReplayBuffer agent_sa(4000, 3, 1);
  rollout(agent, 10, 600, agent_sa, false);
  std::vector<double> learned, truth;
  for (const rl::ReplayBuffer* b : {&demos, &agent_sa}) {
    for (long i = 0; i < b->size(); ++i) {
      double o[3] = {b->obs(i)[0], b->obs(i)[1], b->obs(i)[2]}, a = b->action(i)[0], out;
      ipmd.reward(o, &a, 1, &out);
      const double u_env = a * env::PendulumEnv::kMaxTorque;
      learned.push_back(out);
      truth.push_back(env::PendulumEnv::trueReward(o, &u_env));
    }
  }
  const double corr = pearson(learned, truth);
  std::cout << "[ ipmd ] pendulum: expert " << expert_return << ", random " << random_return << ", IRL agent (last 3 evals) "
            << irl_return << " -> " << 100 * progress << "% of the way; Pearson(r_theta, r) over expert + agent "
            << corr << "; " << r.steps << " steps, " << ipmd.rewardSteps() << " reward steps, " << r.wall_seconds
            << " s; IRL evals:";
  for (const auto& e : r.evals) std::cout << " " << e.mean_return;
  std::cout << "\n";
  EXPECT_GE(progress, 0.8);
  EXPECT_GE(corr, 0.4);
}
