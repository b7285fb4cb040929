// The fused SAC update (src/rl/sac_fused.h) against LibTorch's autograd update: the same batch and
// normal draws give the same losses, parameters, optimiser states and temperature to float
// rounding, with and without IPMD's hooks (a learned reward, the average-reward criterion, the
// mirror-descent KL); and a checkpoint written by either update continues in the other.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <ATen/Parallel.h>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/provenance.h"
#include "cassie_irl/rl/ipmd.h"
#include "cassie_irl/rl/sac.h"
#include "nn/networks.h"
#include "rl/sac_fused.h"
#include "rl/sac_hooks.h"

using namespace cassie_irl;

namespace {

constexpr int kObs = 12, kAct = 4;

rl::ReplayBuffer randomBuffer() {
  rl::ReplayBuffer buffer(1000, kObs, kAct);
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> o(kObs), n(kObs), a(kAct);
  for (int i = 0; i < 1000; ++i) {
    for (double& v : o) v = g(rng);
    for (double& v : n) v = g(rng);
    for (double& v : a) v = std::tanh(g(rng));
    buffer.add(o.data(), a.data(), g(rng), n.data(), i % 37 == 0);
  }
  return buffer;
}

rl::SacConfig config(const std::string& update, const std::string& activation) {
  rl::SacConfig c;
  c.policy.hidden = c.critic.hidden = {32, 24};
  c.policy.activation = c.critic.activation = activation;
  c.batch = 64;
  c.seed = 3;
  c.update = update;
  return c;
}

// the networks of a checkpoint, loaded into modules of the test's sizes
struct Networks {
  nn::SquashedGaussianPolicy policy;
  nn::TwinQ critic, target;
  torch::Tensor log_alpha;
};

Networks load(const std::string& path, const rl::SacConfig& c) {
  nn::MlpConfig m{c.policy.hidden, c.policy.activation};
  Networks n{nn::SquashedGaussianPolicy(kObs, kAct, m), nn::TwinQ(kObs, kAct, m), nn::TwinQ(kObs, kAct, m), {}};
  torch::serialize::InputArchive ar;
  ar.load_from(path);
  auto sub = [&](const char* key, torch::nn::Module& module) {
    torch::serialize::InputArchive a;
    ar.read(key, a);
    module.load(a);
  };
  sub("policy", *n.policy);
  sub("critic", *n.critic);
  sub("target", *n.target);
  ar.read("log_alpha", n.log_alpha);
  return n;
}

// the largest difference between two modules' parameters, relative to the parameters' scale
double largestDifference(const torch::nn::Module& a, const torch::nn::Module& b) {
  double worst = 0.0;
  const auto pa = a.parameters(), pb = b.parameters();
  for (std::size_t i = 0; i < pa.size(); ++i) {
    const double scale = std::max(1.0, pa[i].abs().max().item<double>());
    worst = std::max(worst, (pa[i] - pb[i]).abs().max().item<double>() / scale);
  }
  return worst;
}

void expectNear(double a, double b, const char* what) { EXPECT_NEAR(a, b, 2e-5 * std::max(1.0, std::abs(a))) << what; }

// n updates of each learner on the same batches and the same normal draws
void stepBoth(rl::Sac& x, rl::Sac& y, const rl::ReplayBuffer& buffer, int n, const rl::UpdateHooks* hooks, int seed) {
  for (int i = 0; i < n; ++i) {
    torch::manual_seed(seed + i);
    const rl::SacMetrics mx = x.update(buffer, nullptr, hooks);
    torch::manual_seed(seed + i);
    const rl::SacMetrics my = y.update(buffer, nullptr, hooks);
    expectNear(mx.q_loss, my.q_loss, "q_loss");
    expectNear(mx.policy_loss, my.policy_loss, "policy_loss");
    expectNear(mx.alpha, my.alpha, "alpha");
    expectNear(mx.entropy, my.entropy, "entropy");
    expectNear(mx.q_mean, my.q_mean, "q_mean");
    expectNear(mx.reward_mean, my.reward_mean, "reward_mean");
    expectNear(mx.rho, my.rho, "rho");
    expectNear(mx.mirror_kl, my.mirror_kl, "mirror_kl");
  }
}

void expectSameNetworks(rl::Sac& x, rl::Sac& y, const rl::SacConfig& c) {
  const std::string px = "/tmp/cassie_irl_fused_x.pt", py = "/tmp/cassie_irl_fused_y.pt";
  x.save(px);
  y.save(py);
  const Networks a = load(px, c), b = load(py, c);
  EXPECT_LT(largestDifference(*a.policy, *b.policy), 1e-5);
  EXPECT_LT(largestDifference(*a.critic, *b.critic), 1e-5);
  EXPECT_LT(largestDifference(*a.target, *b.target), 1e-5);
  EXPECT_NEAR(a.log_alpha.item<double>(), b.log_alpha.item<double>(), 1e-6);
  // the updates moved the networks: the comparison is not of two untouched initialisations
  const Networks fresh = [&] {
    rl::Sac untouched(kObs, kAct, c);
    untouched.save("/tmp/cassie_irl_fused_fresh.pt");
    return load("/tmp/cassie_irl_fused_fresh.pt", c);
  }();
  EXPECT_GT(largestDifference(*a.policy, *fresh.policy), 1e-4);
  EXPECT_GT(largestDifference(*a.critic, *fresh.critic), 1e-4);
}

}  // namespace

TEST(SacFused, MatchesTheAutogradUpdate) {
  const rl::ReplayBuffer buffer = randomBuffer();
  // two threads: the fused update's passes then run as tasks side by side (fused::tasks)
  for (const int threads : {1, 2}) {
    for (const std::string activation : {"relu", "tanh", "elu"}) {
      SCOPED_TRACE(activation + ", " + std::to_string(threads) + " thread(s)");
      rl::SacConfig fused_config = config("fused", activation), plain_config = config("autograd", activation);
      fused_config.torch_threads = plain_config.torch_threads = threads;
      rl::Sac fused(kObs, kAct, fused_config);
      rl::Sac plain(kObs, kAct, plain_config);
      stepBoth(fused, plain, buffer, 8, nullptr, 100);
      expectSameNetworks(fused, plain, fused_config);
    }
  }
  at::set_num_threads(1);
}

TEST(SacFused, AdamPassesAgreeWideAndPortable) {
  // the AVX2 pass (taken where the CPU has it) against the portable one, with and without weight
  // decay, over a length with a tail the wide pass does alone
  if (!rl::fused::kWide) GTEST_SKIP() << "this CPU has no AVX2 and FMA: only the portable pass runs";
  const long n = 1003;
  std::mt19937 rng(2);
  std::normal_distribution<float> g(0.0f, 1.0f);
  for (const float decay : {0.0f, 0.01f}) {
    std::vector<float> w(n), m(n), v(n), grad(n);
    for (long i = 0; i < n; ++i) w[i] = g(rng), m[i] = 0.1f * g(rng), v[i] = 0.01f * std::abs(g(rng)), grad[i] = g(rng);
    const std::vector<float> w0 = w;
    std::vector<float> w2 = w, m2 = m, v2 = v;
    const rl::fused::AdamConstants k{0.9f, 0.1f, 0.999f, 0.001f, 0.05f, 1e-8f, -3e-4f, decay};
    for (int step = 0; step < 3; ++step) {
      rl::fused::adamPass(w.data(), m.data(), v.data(), grad.data(), n, k, true);
      rl::fused::adamPass(w2.data(), m2.data(), v2.data(), grad.data(), n, k, false);
    }
    double worst = 0.0, moved = 0.0;
    for (long i = 0; i < n; ++i) {
      worst = std::max(
          {worst, std::abs(double(w[i]) - w2[i]), std::abs(double(m[i]) - m2[i]), std::abs(double(v[i]) - v2[i])});
      moved = std::max(moved, std::abs(double(w[i]) - w0[i]));
    }
    EXPECT_LT(worst, 1e-6) << "decay " << decay;
    EXPECT_GT(moved, 1e-4);  // the steps moved the weights
  }
}

TEST(SacFused, TasksRunOncePerThreadSideBySide) {
  at::set_num_threads(2);
  std::vector<int> ran(2, 0), thread(2, -1);
  std::vector<bool> nested_parallel(2, true);
  rl::fused::tasks(2, [&](int i) {
    ++ran[i];
    thread[i] = at::get_thread_num();
    nested_parallel[i] = !at::in_parallel_region();  // the tasks' own ops then run serially
  });
  EXPECT_EQ(ran, std::vector<int>({1, 1}));
  EXPECT_NE(thread[0], thread[1]) << "two threads, but both tasks ran on one";
  EXPECT_EQ(nested_parallel, std::vector<bool>({false, false}));
  at::set_num_threads(1);
  rl::fused::tasks(2, [&](int i) { thread[i] = at::get_thread_num(); });
  EXPECT_EQ(thread, std::vector<int>({0, 0}));
  EXPECT_THROW(rl::fused::tasks(2,
                                [](int i) {
                                  if (i == 1) throw std::runtime_error("task 1");
                                }),
               std::runtime_error);
}

TEST(SacFused, MatchesTheAutogradUpdateWithIpmdHooks) {
  const rl::ReplayBuffer buffer = randomBuffer();
  // a fixed learned reward of (s, a), the average-reward criterion with a rho of its own, and the
  // mirror-descent KL refreshed every 3 updates (so both a fresh and a stale pi_k are compared)
  torch::manual_seed(9);
  torch::nn::Linear reward_net(kObs + kAct, 1);
  rl::UpdateHooks hooks;
  hooks.reward = [&](const torch::Tensor& o, const torch::Tensor& a) {
    return torch::tanh(reward_net->forward(torch::cat({o, a}, -1)));
  };
  hooks.average_reward = true;
  hooks.rho = [](const torch::Tensor& r) { return 0.5 * r.mean().item<double>(); };
  hooks.mirror_eta = 0.3;
  hooks.mirror_period = 3;
  int after = 0;
  hooks.after_update = [&](const torch::Tensor& o, const torch::Tensor& a) {
    EXPECT_EQ(o.size(0), 64);
    EXPECT_EQ(a.size(1), kAct);
    EXPECT_TRUE(torch::GradMode::is_enabled());  // IPMD's reward step runs autograd here
    ++after;
  };
  rl::Sac fused(kObs, kAct, config("fused", "relu"));
  rl::Sac plain(kObs, kAct, config("autograd", "relu"));
  stepBoth(fused, plain, buffer, 8, &hooks, 200);
  EXPECT_EQ(after, 16);
  expectSameNetworks(fused, plain, config("fused", "relu"));
}

TEST(SacFused, CheckpointsContinueAcrossTheTwoUpdates) {
  const rl::ReplayBuffer buffer = randomBuffer();
  // a checkpoint of the autograd update (every checkpoint before the fused one) continues under
  // the fused update as under autograd, and the reverse
  for (const auto& [writer, reader] :
       {std::pair<std::string, std::string>{"autograd", "fused"}, {"fused", "autograd"}}) {
    SCOPED_TRACE(writer + " -> " + reader);
    rl::Sac first(kObs, kAct, config(writer, "relu"));
    torch::manual_seed(1);
    for (int i = 0; i < 5; ++i) first.update(buffer);
    const std::string path = "/tmp/cassie_irl_fused_ckpt.pt";
    first.save(path);
    rl::SacConfig other = config(reader, "relu");
    other.seed = 77;  // everything must come from the checkpoint
    rl::Sac second(kObs, kAct, other);
    second.load(path);
    EXPECT_EQ(second.updates(), 5);
    stepBoth(first, second, buffer, 4, nullptr, 300);
    expectSameNetworks(first, second, config(writer, "relu"));
  }
}

TEST(SacFused, IpmdRewardStepMatchesAutograd) {
  // the fused reward step (ipmd.update: fused) against autograd's: the same expert batches (the
  // same seed), the same agent batches; after 20 steps the same loss and the same r_theta, with
  // both penalties, on (s, a) and on s alone
  const rl::ReplayBuffer expert = randomBuffer();
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  for (const std::string penalty : {"rms", "square"}) {
    for (const bool state_only : {false, true}) {
      SCOPED_TRACE(penalty + (state_only ? ", state only" : ", (s, a)"));
      rl::IpmdConfig c;
      c.reward_net.hidden = {32, 24};
      c.reward_batch = 48;
      c.reward_every = 1;
      c.reward_penalty = penalty;
      c.state_only = state_only;
      c.update = "fused";
      rl::Ipmd fused(kObs, kAct, c, expert);
      c.update = "autograd";
      rl::Ipmd plain(kObs, kAct, c, expert);
      for (int i = 0; i < 20; ++i) {
        // as Sac::update calls them: the TD target's reward of the batch, then the step. A batch
        // of at most reward_batch rows is the step's whole agent batch: the fused learner then
        // keeps the TD target's pass for the step (a larger one falls back to a pass of its own)
        const long rows = i % 2 ? 64 : 40;
        torch::Tensor o = torch::randn({rows, kObs}), a = torch::tanh(torch::randn({rows, kAct}));
        if (i % 4 != 3) {
          const torch::Tensor rf = fused.hooks().reward(o, a), rp = plain.hooks().reward(o, a);
          EXPECT_LT((rf - rp).abs().max().item<double>(), 1e-5);
        }
        fused.hooks().after_update(o, a);
        plain.hooks().after_update(o, a);
        expectNear(fused.lastRewardLoss(), plain.lastRewardLoss(), "reward loss");
      }
      EXPECT_EQ(fused.rewardSteps(), 20);
      std::vector<double> o(kObs), a(kAct);
      double worst = 0.0, moved = 0.0;
      rl::Ipmd fresh(kObs, kAct, c, expert);
      for (int k = 0; k < 50; ++k) {
        for (double& v : o) v = g(rng);
        for (double& v : a) v = std::tanh(g(rng));
        double rf, rp, r0;
        fused.reward(o.data(), a.data(), 1, &rf);
        plain.reward(o.data(), a.data(), 1, &rp);
        fresh.reward(o.data(), a.data(), 1, &r0);
        worst = std::max(worst, std::abs(rf - rp) / std::max(1.0, std::abs(rp)));
        moved = std::max(moved, std::abs(rp - r0));
      }
      EXPECT_LT(worst, 1e-5);
      EXPECT_GT(moved, 1e-3);  // the steps changed r_theta: the comparison is not of two fresh networks
      // and the fused reward in the TD target (the hook) is the same function
      const torch::Tensor to = torch::randn({16, kObs}), ta = torch::tanh(torch::randn({16, kAct}));
      const torch::Tensor hf = fused.hooks().reward(to, ta), hp = plain.hooks().reward(to, ta);
      EXPECT_LT((hf - hp).abs().max().item<double>(), 1e-5);
    }
  }
}

// the learners' provenance names the BLAS kernels the updates run on (their speed depends on them)
TEST(SacFused, ProvenanceNamesTheBlasKernelsTheUpdatesRunOn) {
  const torch::Tensor a = torch::randn({64, 64});
  EXPECT_TRUE(torch::allclose(torch::mm(a, torch::eye(64)), a));  // a product: BLAS is loaded and used
  const std::string blas = cassie_irl::blasDescription();
  std::cout << "[sac_fused] BLAS: " << blas << "\n";
  // scripts/install_deps.sh points libblas.so.3 at OpenBLAS
  EXPECT_EQ(blas.rfind("OpenBLAS, ", 0), 0u) << blas;
  EXPECT_NE(blas.find(" kernels"), std::string::npos) << blas;
  const char* forced = std::getenv("OPENBLAS_CORETYPE");
  EXPECT_NE(blas.find(forced ? std::string("OPENBLAS_CORETYPE=") + forced : std::string("OPENBLAS_CORETYPE unset")),
            std::string::npos)
      << blas;
}

TEST(SacFused, RefusesAnUnknownUpdate) {
  rl::SacConfig c = config("fast", "relu");
  try {
    rl::Sac sac(kObs, kAct, c);
    FAIL() << "an unknown update was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("fused or autograd"), std::string::npos) << e.what();
  }
}
