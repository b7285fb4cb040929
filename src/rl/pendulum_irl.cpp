#include "cassie_irl/rl/pendulum_irl.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <random>

#include "cassie_irl/env/pendulum.h"

namespace cassie_irl::rl {
namespace {

SacConfig sacConfig(std::uint64_t seed) {
  SacConfig c;
  c.policy.hidden = c.critic.hidden = {64, 64};
  c.batch = 128;
  c.seed = seed;
  return c;
}

LearnerConfig learner(const std::string& dir, long steps, std::uint64_t seed) {
  LearnerConfig lc;
  lc.total_steps = steps;
  lc.start_steps = 1000;
  lc.update_after = 500;
  lc.eval_every = 3000;
  lc.checkpoint_every = 0;
  lc.out_dir = dir;
  lc.resume = false;
  lc.progress = false;
  lc.seed = seed;
  std::filesystem::remove_all(dir);
  return lc;
}

env::VecEnv pendulum(std::uint64_t seed) {
  std::vector<std::unique_ptr<env::Env>> envs;
  envs.push_back(std::make_unique<env::PendulumEnv>(env::PendulumConfig{"urdf/pendulum.xml", 200, 5, seed}));
  return env::VecEnv(std::move(envs), 1);
}

void rollout(Sac& policy, int episodes, std::uint64_t seed, ReplayBuffer& out) {
  env::PendulumEnv e(env::PendulumConfig{"urdf/pendulum.xml", 200, 5, seed});
  double obs[3], next[3], a, u;
  for (int ep = 0; ep < episodes; ++ep) {
    e.reset(obs);
    for (;;) {
      policy.act(obs, 1, &a, false);
      u = a * env::PendulumEnv::kMaxTorque;
      const env::StepResult r = e.step(&u, next);
      out.add(obs, &a, r.reward, next, r.terminated);
      std::copy(next, next + 3, obs);
      if (r.terminated || r.truncated) break;
    }
  }
}

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size());
  double ma = 0, mb = 0, sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) ma += a[i] / n, mb += b[i] / n;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb), saa += (a[i] - ma) * (a[i] - ma), sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

}  // namespace

EvalResult evaluateOnFixedPendulumEpisodes(Sac& policy) {
  env::PendulumEnv fixed(env::PendulumConfig{"urdf/pendulum.xml", 200, 5, 99});
  return evaluatePolicy(policy, fixed, 10);
}

PendulumExpert trainPendulumExpert(long steps, std::uint64_t seed) {
  PendulumExpert out;
  env::VecEnv vec = pendulum(seed);
  VecEnvSource source(vec);
  out.policy = std::make_unique<Sac>(3, 1, sacConfig(seed));
  Learner(source, *out.policy, learner("/tmp/cassie_irl_pendulum_expert", steps, seed))
      .run(evaluateOnFixedPendulumEpisodes);
  out.demonstrations = std::make_unique<ReplayBuffer>(4000, 3, 1);
  rollout(*out.policy, 10, 500, *out.demonstrations);
  out.expert_return = evaluateOnFixedPendulumEpisodes(*out.policy).mean_return;
  env::PendulumEnv random_env(env::PendulumConfig{"urdf/pendulum.xml", 200, 5, 99});
  std::mt19937 rng(0);
  std::uniform_real_distribution<double> u(-env::PendulumEnv::kMaxTorque, env::PendulumEnv::kMaxTorque);
  double obs[3];
  for (int e = 0; e < 10; ++e) {
    random_env.reset(obs);
    for (int t = 0; t < 200; ++t) {
      const double a = u(rng);
      out.random_return += random_env.step(&a, obs).reward / 10;
    }
  }
  return out;
}

PendulumIrlResult runPendulumIrl(const PendulumExpert& expert, const PendulumIrlSetting& setting, long steps,
                                 std::uint64_t seed) {
  IpmdConfig ic;
  ic.reward_net.hidden = {64, 64};
  ic.reward_batch = 128;
  ic.lr_reward = setting.lr_reward;
  ic.average_reward = setting.average_reward;
  ic.state_only = setting.state_only;
  ic.reward_every = setting.reward_every;
  ic.seed = seed;
  Ipmd ipmd(3, 1, ic, *expert.demonstrations);
  env::VecEnv vec = pendulum(seed + 1);
  VecEnvSource source(vec);
  Sac agent(3, 1, sacConfig(seed + 1));
  const TrainResult r = Learner(source, agent, learner("/tmp/cassie_irl_pendulum_irl", steps, seed + 1), &ipmd.hooks())
                            .run(evaluateOnFixedPendulumEpisodes);
  PendulumIrlResult out;
  out.evals = r.evals;
  out.wall_seconds = r.wall_seconds;
  const int n = static_cast<int>(r.evals.size());
  for (int i = std::max(0, n - 3); i < n; ++i) out.irl_return += r.evals[i].mean_return / std::min(3, n);
  out.progress = (out.irl_return - expert.random_return) / (expert.expert_return - expert.random_return);
  // r_theta against the true reward where the expert and the agent go, and over the whole box
  ReplayBuffer agent_sa(4000, 3, 1);
  rollout(agent, 10, 600, agent_sa);
  std::vector<double> learned, truth;
  auto score = [&](const double* o, double a) {
    double out_r, u = a * env::PendulumEnv::kMaxTorque;
    ipmd.reward(o, &a, 1, &out_r);
    learned.push_back(out_r);
    truth.push_back(env::PendulumEnv::trueReward(o, &u));
  };
  for (const ReplayBuffer* b : {expert.demonstrations.get(), &agent_sa}) {
    for (long i = 0; i < b->size(); ++i) {
      const double o[3] = {b->obs(i)[0], b->obs(i)[1], b->obs(i)[2]};
      score(o, b->action(i)[0]);
    }
  }
  out.pearson_visited = pearson(learned, truth);
  learned.clear(), truth.clear();
  std::mt19937 rng(0);
  std::uniform_real_distribution<double> th(-M_PI, M_PI), thd(-8.0, 8.0), ua(-1.0, 1.0);
  for (int i = 0; i < 10000; ++i) {
    const double t = th(rng);
    const double o[3] = {std::cos(t), std::sin(t), thd(rng)};
    score(o, ua(rng));
  }
  out.pearson_box = pearson(learned, truth);
  return out;
}

}  // namespace cassie_irl::rl
