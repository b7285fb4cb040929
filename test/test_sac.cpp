// SAC learns pendulum swing-up (a task with a known reward) within a CI budget, and a
// checkpoint round trip continues a run exactly.
#include <gtest/gtest.h>

#include <algorithm>

#include <filesystem>
#include <fstream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/control/imitation_policy_controller.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/env/pendulum.h"

#include <cmath>
#include <random>
#include <regex>
#include "cassie_irl/rl/learner.h"

using namespace cassie_irl;

namespace {

rl::SacConfig smallSac(std::uint64_t seed) {
  rl::SacConfig c;
  c.policy.hidden = c.critic.hidden = {64, 64};
  c.batch = 128;
  c.seed = seed;
  return c;
}

std::vector<std::unique_ptr<env::Env>> pendulums(int n, std::uint64_t seed) {
  std::vector<std::unique_ptr<env::Env>> envs;
  for (int i = 0; i < n; ++i)
    envs.push_back(std::make_unique<env::PendulumEnv>(env::PendulumConfig{"urdf/pendulum.xml", 200, 5, seed + i}));
  return envs;
}

rl::LearnerConfig pendulumLearner(const std::string& dir, long eval_every, long checkpoint_every) {
  rl::LearnerConfig lc;
  lc.total_steps = 12000;
  lc.start_steps = 1000;
  lc.update_after = 500;
  lc.eval_every = eval_every;
  lc.eval_episodes = 5;
  lc.checkpoint_every = checkpoint_every;
  lc.out_dir = dir;
  lc.resume = false;
  lc.progress = false;
  std::filesystem::remove_all(dir);
  return lc;
}

}  // namespace

TEST(Sac, LearnsPendulumSwingUp) {
  env::VecEnv vec(pendulums(1, 1), 1);
  rl::VecEnvSource source(vec);
  rl::Sac sac(3, 1, smallSac(1));
  const rl::LearnerConfig lc = pendulumLearner("/tmp/cassie_irl_test_sac", 2000, 0);
  env::PendulumEnv eval_env(env::PendulumConfig{"urdf/pendulum.xml", 200, 5, 99});
  // the random policy's score on the same evaluation episodes, for reference
  const rl::TrainResult r =
      rl::Learner(source, sac, lc).run([&](rl::Sac& s) { return rl::evaluatePolicy(s, eval_env, lc.eval_episodes); });
  ASSERT_FALSE(r.evals.empty());
  // a uniformly random policy on the same evaluation episodes
  env::PendulumEnv random_env(env::PendulumConfig{"urdf/pendulum.xml", 200, 5, 99});
  std::mt19937 rng(0);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  double random_return = 0.0, obs[3];
  for (int e = 0; e < lc.eval_episodes; ++e) {
    random_env.reset(obs);
    for (int t = 0; t < 200; ++t) {
      const double a = u(rng);
      random_return += random_env.step(&a, obs).reward / lc.eval_episodes;
    }
  }
  std::cout << "[ sac ] random policy on the evaluation episodes: " << random_return << "\n";
  std::cout << "[ sac ] pendulum, " << r.steps << " steps, " << r.updates << " updates, " << r.wall_seconds
            << " s wall; eval returns:";
  for (const auto& e : r.evals) std::cout << " " << e.mean_return;
  std::cout << "\n";
  EXPECT_GT(r.evals.back().mean_return, -400.0);
  EXPECT_GT(r.evals.back().mean_return, 0.5 * random_return);  // at least halves the cost
}

TEST(Sac, LearnsPendulumWithConcurrentUpdates) {
  // updates on their own thread while the environment steps: not bit-reproducible; the
  // update-to-data ratio is checked exactly, the learning loosely (below)
  env::VecEnv vec(pendulums(1, 2), 1);
  rl::VecEnvSource source(vec);
  rl::Sac sac(3, 1, smallSac(2));
  rl::LearnerConfig lc = pendulumLearner("/tmp/cassie_irl_test_sac_concurrent", 4000, 6000);
  lc.total_steps = 16000;  // 4000 more than the synchronous test: the interleaving slows some runs' learning
  lc.concurrent = true;
  lc.max_lag = 50;
  env::PendulumEnv eval_env(env::PendulumConfig{"urdf/pendulum.xml", 200, 5, 99});
  const rl::TrainResult r =
      rl::Learner(source, sac, lc).run([&](rl::Sac& s) { return rl::evaluatePolicy(s, eval_env, lc.eval_episodes); });
  std::cout << "[ sac ] concurrent: " << r.updates << " updates for " << r.steps << " steps in " << r.wall_seconds
            << " s; eval returns:";
  for (const auto& e : r.evals) std::cout << " " << e.mean_return;
  std::cout << "\n";
  EXPECT_NEAR(static_cast<double>(r.updates), 15500.0, 60.0);  // ratio 1 after update_after, within max_lag
  // the thread interleaving changes the run with the machine's load: at 12000 steps, finals of
  // -319, -296 and, in clean-clone CI runs, -569 (after -7088, -694) and -871 (after -5413,
  // -8570), hence the longer run. The synchronous test holds the -400 bar; this one asserts that
  // concurrent training learns: well above the random policy's -976, and up from its first
  // evaluation
  ASSERT_GE(r.evals.size(), 2u);
  EXPECT_GT(r.evals.back().mean_return, -700.0);
  EXPECT_GT(r.evals.back().mean_return, r.evals.front().mean_return);
  EXPECT_TRUE(std::filesystem::exists(lc.out_dir + "/checkpoints/000000012000/checkpoint.pt"));
  EXPECT_TRUE(std::filesystem::exists(lc.out_dir + "/checkpoints/000000016000/checkpoint.pt"));
}

namespace {
// a source that hands everything to an inner one; the test sources below change what they need
class ForwardingSource : public rl::SampleSource {
 public:
  explicit ForwardingSource(rl::SampleSource& inner) : inner_(inner) {}
  int numEnvs() const override { return inner_.numEnvs(); }
  int obsDim() const override { return inner_.obsDim(); }
  int actDim() const override { return inner_.actDim(); }
  void reset() override { inner_.reset(); }
  void step(const std::vector<double>& actions) override { inner_.step(actions); }
  const std::vector<double>& obs() const override { return inner_.obs(); }
  const std::vector<double>& finalObs() const override { return inner_.finalObs(); }
  const std::vector<double>& rewards() const override { return inner_.rewards(); }
  const std::vector<char>& terminated() const override { return inner_.terminated(); }
  const std::vector<char>& truncated() const override { return inner_.truncated(); }

 protected:
  rl::SampleSource& inner_;
};

// environment 1 away every other 50 steps, as an actor group that dropped out
// (graph::GroupsSource): its slot marked invalid, holding a NaN reward the learner must not take
class DropOutSource : public ForwardingSource {
 public:
  explicit DropOutSource(rl::SampleSource& inner) : ForwardingSource(inner), valid_(inner.numEnvs(), 1) {}
  void step(const std::vector<double>& actions) override {
    inner_.step(actions);
    ++t_;
    rewards_ = inner_.rewards();
    valid_[1] = (t_ / 50) % 2 == 0;
    if (!valid_[1]) rewards_[1] = NAN;
    real_ += std::count(valid_.begin(), valid_.end(), 1);
  }
  const std::vector<double>& rewards() const override { return rewards_; }
  const std::vector<char>* valid() const override { return &valid_; }
  long real() const { return real_; }

 private:
  std::vector<double> rewards_;
  std::vector<char> valid_;
  long t_ = 0, real_ = 0;
};
}  // namespace

TEST(Sac, LearnerSkipsAndDoesNotCountInvalidTransitions) {
  env::VecEnv vec(pendulums(2, 5), 1);
  rl::VecEnvSource inner(vec);
  DropOutSource source(inner);
  rl::Sac sac(3, 1, smallSac(5));
  rl::LearnerConfig lc = pendulumLearner("/tmp/cassie_irl_test_sac_dropout", 0, 0);
  lc.total_steps = 3000;
  lc.log_every = 500;
  // a NaN reward in the buffer would make the critic's loss non-finite: the learner throws then
  const rl::TrainResult r = rl::Learner(source, sac, lc).run([](rl::Sac&) { return rl::EvalResult{}; });
  EXPECT_EQ(r.steps, source.real());  // the samples counted are the valid ones
  EXPECT_GE(r.steps, lc.total_steps);
  EXPECT_LE(r.steps, lc.total_steps + 1);
  EXPECT_GT(r.updates, 2000);
  EXPECT_TRUE(sac.finite());
  std::ifstream metrics(lc.out_dir + "/metrics.csv");
  std::string line, last;
  while (std::getline(metrics, line)) last = line;
  ASSERT_FALSE(last.empty());
  EXPECT_EQ(last.find("nan,nan,nan,nan,nan"), std::string::npos) << last;  // the losses and the return are numbers
  EXPECT_EQ(last.substr(0, last.find(',')), std::to_string(r.steps));
}

TEST(Sac, CheckpointRoundTripContinuesExactly) {
  rl::ReplayBuffer buffer(2000, 3, 1);
  std::mt19937 rng(4);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    double o[3] = {g(rng), g(rng), g(rng)}, n[3] = {g(rng), g(rng), g(rng)}, a = std::tanh(g(rng));
    buffer.add(o, &a, g(rng), n, i % 50 == 0);
  }
  rl::Sac a(3, 1, smallSac(7));
  for (int i = 0; i < 20; ++i) a.update(buffer);
  const std::string path = "/tmp/cassie_irl_test_ckpt.pt";
  a.save(path);
  const rl::SacMetrics next_a = a.update(buffer);

  rl::Sac b(3, 1, smallSac(123));  // another seed: everything must come from the checkpoint
  b.load(path);
  EXPECT_EQ(b.updates(), 20);
  const rl::SacMetrics next_b = b.update(buffer);
  EXPECT_EQ(next_a.q_loss, next_b.q_loss);
  EXPECT_EQ(next_a.policy_loss, next_b.policy_loss);
  EXPECT_EQ(next_a.alpha, next_b.alpha);
  double obs[3] = {0.1, -0.2, 0.3}, act_a, act_b;
  a.act(obs, 1, &act_a, true);
  b.act(obs, 1, &act_b, true);
  EXPECT_EQ(act_a, act_b);
}

TEST(Sac, RefusesCheckpointsOfAnotherShapeOrMissingFiles) {
  rl::Sac a(3, 1, smallSac(1));
  const std::string path = "/tmp/cassie_irl_test_ckpt_shape.pt";
  a.save(path);
  rl::SacConfig other = smallSac(1);
  other.policy.hidden = {32, 32};
  rl::Sac b(3, 1, other);
  try {
    b.load(path);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("another shape"), std::string::npos) << e.what();
  }
  rl::Sac c(4, 1, smallSac(1));
  EXPECT_THROW(c.load(path), ConfigError);
  EXPECT_THROW(a.load("/nonexistent/ckpt.pt"), ConfigError);
  // no temporary file is left behind by an atomic save
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(Sac, ExportedPolicyRunsInTheImitationControllerAsInTheMdp) {
  // a (randomly initialised) SAC policy of the imitation MDP, exported to the Eigen MLP format
  rl::SacConfig sc = smallSac(5);
  rl::Sac sac(env::kObsDim, env::kActDim, sc);
  const std::string path = "/tmp/cassie_irl_test_policy_mlp.yaml";
  sac.exportPolicyMlp(path, {{"action_scale", "0.25"}});
  control::ImitationPolicyConfig pc;
  pc.policy_file = path;
  control::ImitationPolicyController ctl(pc);
  EXPECT_DOUBLE_EQ(ctl.actionScale(), 0.25);

  env::ImitationEnvConfig ec = env::loadImitationEnvConfig("config/imitation.yaml");
  ec.random_phase = false;  // phase 0, as the controller's clock
  env::ImitationEnv e(ec);
  std::vector<double> obs(env::kObsDim), a(env::kActDim);
  e.reset(obs.data());
  for (int step = 0; step < 5; ++step) {
    // what the MDP's policy would command, and what the controller commands from the state
    sac.act(obs.data(), 1, a.data(), true);
    const gait::ReferenceSample& next = e.nextReference();
    const sim::MotorCommand t = ctl.act(e.sim().sensors());
    for (int k = 0; k < env::kActDim; ++k) {
      EXPECT_NEAR(t.q[k], next.motor_target[k] + 0.25 * a[k], 1e-5) << "step " << step << " motor " << k;
    }
    env::Action da{};
    for (int k = 0; k < env::kActDim; ++k) da[k] = 0.25 * a[k];
    if (e.step(da, obs.data()).terminated) break;
  }
  // a file without action_scale, or of another size, is refused with the reason
  sac.exportPolicyMlp(path);
  EXPECT_THROW(control::ImitationPolicyController{pc}, ConfigError);
  rl::Sac small(3, 1, smallSac(5));
  small.exportPolicyMlp(path, {{"action_scale", "2"}});
  EXPECT_THROW(control::ImitationPolicyController{pc}, ConfigError);
}

TEST(Sac, StochasticExportActsAsTheMeanAndExploresLikeTheActor) {
  // the whole actor (output: squashed_gaussian), as a trainer publishes it for actor groups
  rl::Sac sac(env::kObsDim, env::kActDim, smallSac(6));
  const std::string det = "/tmp/cassie_irl_test_actor_det.yaml", sto = "/tmp/cassie_irl_test_actor_sto.yaml";
  sac.exportPolicyMlp(det, {{"action_scale", "0.25"}});
  sac.exportPolicyMlp(sto, {{"action_scale", "0.25"}}, true);
  control::ImitationPolicyConfig pc;
  pc.policy_file = det;
  control::ImitationPolicyController mean(pc);
  pc.policy_file = sto;
  control::ImitationPolicyController stochastic_mean(pc);  // no explore: tanh(mean)
  EXPECT_FALSE(mean.stochastic());
  EXPECT_TRUE(stochastic_mean.stochastic());
  pc.explore = true;
  pc.explore_seed = 3;
  control::ImitationPolicyController explore_a(pc), explore_b(pc);
  pc.explore_seed = 4;
  control::ImitationPolicyController explore_c(pc);

  env::ImitationEnvConfig ec = env::loadImitationEnvConfig("config/imitation.yaml");
  ec.random_phase = false;
  env::ImitationEnv e(ec);
  std::vector<double> obs(env::kObsDim);
  e.reset(obs.data());
  const sim::SensorSnapshot state = e.sim().sensors();
  const gait::ReferenceSample& next = e.nextReference();
  const sim::MotorCommand m = mean.act(state), sm = stochastic_mean.act(state);
  for (int k = 0; k < env::kActDim; ++k) EXPECT_NEAR(sm.q[k], m.q[k], 1e-5) << "motor " << k;
  // exploring: the same seed the same stream, another seed another; the residuals spread around
  // the mean as tanh(mean + std N(0, 1)) does (std = exp(log std) of a fresh actor: about 1)
  double spread = 0.0;
  int differ = 0;
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    const sim::MotorCommand a = explore_a.act(state), b = explore_b.act(state), c = explore_c.act(state);
    for (int k = 0; k < env::kActDim; ++k) {
      EXPECT_EQ(a.q[k], b.q[k]);
      differ += a.q[k] != c.q[k];
      const double residual = (a.q[k] - next.motor_target[k]) / 0.25;  // in [-1, 1]
      EXPECT_LE(std::abs(residual), 1.0 + 1e-9);
      spread += (a.q[k] - m.q[k]) * (a.q[k] - m.q[k]);
    }
  }
  EXPECT_EQ(differ, n * env::kActDim);
  const double rms = std::sqrt(spread / (n * env::kActDim)) / 0.25;  // in policy units
  EXPECT_GT(rms, 0.2) << "the exploring policy does not spread around its mean";
  EXPECT_LT(rms, 1.2);
  // explore needs the stochastic file: the deterministic one is refused, naming why
  pc.policy_file = det;
  try {
    control::ImitationPolicyController refused(pc);
    FAIL() << "explore accepted a deterministic policy file";
  } catch (const ConfigError& err) {
    EXPECT_NE(std::string(err.what()).find("squashed_gaussian"), std::string::npos) << err.what();
  }
  // an unknown output kind, and a deterministic network that calls itself stochastic, are refused
  auto text = [](const std::string& path) {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const std::string bad = "/tmp/cassie_irl_test_actor_bad.yaml";
  pc.explore = false;
  pc.policy_file = bad;
  std::ofstream(bad) << std::regex_replace(text(sto), std::regex("output: squashed_gaussian"), "output: gaussian");
  EXPECT_THROW(control::ImitationPolicyController{pc}, ConfigError);
  std::ofstream(bad) << "output: squashed_gaussian\n" << text(det);
  try {
    control::ImitationPolicyController refused(pc);
    FAIL() << "a 69 -> 10 network accepted as a squashed Gaussian";
  } catch (const ConfigError& err) {
    EXPECT_NE(std::string(err.what()).find("20 outputs"), std::string::npos) << err.what();
  }
}

namespace {
// actors that act for themselves (graph::GroupsSource with acting local): the source ignores the
// learner's actions and takes its own, sampled as an exploring policy node does from the
// stochastic export of the learner's actor (output: squashed_gaussian), which the learner
// refreshes through LearnerConfig::on_publish
class SelfActingSource : public ForwardingSource {
 public:
  explicit SelfActingSource(rl::SampleSource& inner) : ForwardingSource(inner), rng_(42) {}
  void setActor(const std::string& file) { actor_ = control::loadPolicyNetwork(file); }
  void step(const std::vector<double>& learner_actions) override {
    taken_.resize(learner_actions.size());
    std::normal_distribution<double> normal(0.0, 1.0);
    Eigen::VectorXd o(obsDim()), out;
    for (int i = 0; i < numEnvs(); ++i) {
      for (int k = 0; k < obsDim(); ++k) o(k) = inner_.obs()[static_cast<std::size_t>(i * obsDim() + k)];
      actor_->evaluate(o, out);  // the means, then the log std
      for (int k = 0; k < actDim(); ++k) {
        const double log_std = std::clamp(out(actDim() + k), control::kLogStdMin, control::kLogStdMax);
        taken_[static_cast<std::size_t>(i * actDim() + k)] = std::tanh(out(k) + std::exp(log_std) * normal(rng_));
      }
    }
    for (double a : taken_) log_.push_back(a);
    inner_.step(taken_);
  }
  const std::vector<double>* actionsTaken() const override { return &taken_; }
  const std::vector<double>& log() const { return log_; }

 private:
  std::unique_ptr<control::PolicyNetwork> actor_;
  std::mt19937_64 rng_;
  std::vector<double> taken_, log_;
};
}  // namespace

TEST(Sac, LearnerStoresTheActionsTheActorsTookAndPublishesItsActor) {
  // the swing-up of LearnsPendulumSwingUp (one pendulum, 12 000 samples), collected by the source
  env::VecEnv vec(pendulums(1, 1), 1);
  rl::VecEnvSource inner(vec);
  SelfActingSource source(inner);
  rl::Sac sac(3, 1, smallSac(1));
  rl::LearnerConfig lc = pendulumLearner("/tmp/cassie_irl_test_sac_self_acting", 2000, 6000);
  const std::string actor_file = lc.out_dir + "/actor_mlp.yaml";
  std::vector<long> published;
  lc.publish_every = 500;
  lc.on_publish = [&](const rl::Sac& s, long steps) {
    published.push_back(steps);
    s.exportPolicyMlp(actor_file, {}, true);
    source.setActor(actor_file);
  };
  env::PendulumEnv eval_env(env::PendulumConfig{"urdf/pendulum.xml", 200, 5, 99});
  const rl::TrainResult r =
      rl::Learner(source, sac, lc).run([&](rl::Sac& s) { return rl::evaluatePolicy(s, eval_env, 5); });
  // the actor went out before the first sample and every 500 samples
  ASSERT_FALSE(published.empty());
  EXPECT_EQ(published.front(), 0);
  EXPECT_EQ(static_cast<long>(published.size()), 1 + lc.total_steps / lc.publish_every);
  // the buffer holds the actors' actions, in order (the last checkpoint's replay: every transition)
  const rl::ReplayBuffer replay = rl::ReplayBuffer::fromFile(lc.out_dir + "/checkpoints/000000012000/replay.bin");
  ASSERT_EQ(replay.size(), r.steps);
  ASSERT_EQ(static_cast<long>(source.log().size()), r.steps);
  for (long i = 0; i < replay.size(); ++i) {
    ASSERT_FLOAT_EQ(replay.action(i)[0], static_cast<float>(source.log()[static_cast<std::size_t>(i)])) << i;
  }
  std::cout << "[ sac ] acting in the source, the actor refreshed every " << lc.publish_every << " samples ("
            << published.size() << " publications); eval returns:";
  for (const auto& e : r.evals) std::cout << " " << e.mean_return;
  std::cout << "\n";
  // and it learns from them as the learner acting itself does (LearnsPendulumSwingUp: -1524 -> -189;
  // a random policy -976 on these episodes)
  ASSERT_GE(r.evals.size(), 2u);
  EXPECT_GT(r.evals.back().mean_return, -500.0);
  EXPECT_GT(r.evals.back().mean_return, r.evals.front().mean_return);
}
