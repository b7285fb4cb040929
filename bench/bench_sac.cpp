// SAC cost on this machine, in one run: one update at batch 512 with the paper's sizes (ms), its
// FLOPs over the measured sgemm throughput (efficiency), an IPMD update against it (ratio),
// batch-1 policy inference (us), and
// end-to-end training throughput on Cassie (samples/s, updates/s) with the share of time in
// simulation vs learning.
//
//   bench_sac [--updates N] [--threads T]
#include <malloc.h>

#include <chrono>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <random>

#include <torch/torch.h>

#include "cassie_irl/env/imitation.h"
#include "cassie_irl/rl/ipmd.h"
#include "cassie_irl/rl/learner.h"

using namespace cassie_irl;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// multiply-adds x 2 of one forward pass of an MLP with the given layer widths
double mlpFlops(int batch, const std::vector<int>& widths) {
  double f = 0.0;
  for (std::size_t i = 0; i + 1 < widths.size(); ++i) f += 2.0 * batch * widths[i] * widths[i + 1];
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
  int updates = 200, threads = 1;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--updates") && i + 1 < argc) updates = std::stoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) threads = std::stoi(argv[++i]);
    else {
      std::cerr << "usage: bench_sac [--updates N] [--threads T]\n";
      return 1;
    }
  }
  at::set_num_threads(threads);
  const int obs = env::kObsDim, act = env::kActDim, batch = 512;
  std::cout << "bench_sac: obs " << obs << ", act " << act << ", MLPs 256x256, batch " << batch << ", "
            << threads << " torch thread(s)\n" << std::fixed;

  // sgemm throughput of the shape that dominates an update
  {
    torch::Tensor a = torch::randn({512, 256}), b = torch::randn({256, 256});
    for (int i = 0; i < 20; ++i) torch::mm(a, b);
    const auto t0 = Clock::now();
    const int reps = 2000;
    for (int i = 0; i < reps; ++i) torch::mm(a, b);
    const double gflops = reps * 2.0 * 512 * 256 * 256 / seconds(t0) / 1e9;
    std::cout << "  sgemm 512x256x256: " << std::setprecision(1) << gflops << " GFLOP/s\n";

    rl::SacConfig sc;
    sc.batch = batch;
    sc.torch_threads = threads;
    rl::Sac sac(obs, act, sc);
    rl::ReplayBuffer buffer(20000, obs, act);
    std::mt19937 rng(0);
    std::normal_distribution<double> g(0.0, 1.0);
    std::vector<double> o(obs), n(obs), u(act);
    for (int i = 0; i < 20000; ++i) {
      for (double& v : o) v = g(rng);
      for (double& v : n) v = g(rng);
      for (double& v : u) v = std::tanh(g(rng));
      buffer.add(o.data(), u.data(), g(rng), n.data(), false);
    }
    for (int i = 0; i < 10; ++i) sac.update(buffer);
    const auto t1 = Clock::now();
    for (int i = 0; i < updates; ++i) sac.update(buffer);
    const double ms = seconds(t1) / updates * 1e3;
    const double f_pol = mlpFlops(batch, {obs, 256, 256, 2 * act});
    const double f_q = mlpFlops(batch, {obs + act, 256, 256, 1});
    // target (policy + 2 Q forward), critic step (2 Q fwd + bwd), policy step (policy and
    // 2 Q forward and backward); a backward pass costs about twice its forward
    const double flops = (f_pol + 2 * f_q) + 3 * (2 * f_q) + 3 * (f_pol + 2 * f_q);
    std::cout << "  SAC update: " << std::setprecision(2) << ms << " ms, " << std::setprecision(2)
              << flops / 1e9 << " GFLOP -> " << std::setprecision(1) << flops / (ms * 1e-3) / 1e9
              << " GFLOP/s = " << 100.0 * flops / (ms * 1e-3) / 1e9 / gflops << "% of sgemm\n";

    // IPMD on the same batch: r_theta (256x256 on (s, a)) in the TD target and a reward step
    for (int every : {1, 10}) {
      rl::IpmdConfig ic;
      ic.reward_batch = batch;
      ic.reward_every = every;
      rl::Ipmd ipmd(obs, act, ic, buffer);
      for (int i = 0; i < 10; ++i) sac.update(buffer, nullptr, &ipmd.hooks());
      const auto ti = Clock::now();
      for (int i = 0; i < updates; ++i) sac.update(buffer, nullptr, &ipmd.hooks());
      const double ipmd_ms = seconds(ti) / updates * 1e3;
      std::cout << "  IPMD update (reward step every " << every << "): " << std::setprecision(2) << ipmd_ms
                << " ms = " << ipmd_ms / ms << " x the SAC update\n";
    }

    std::vector<double> a1(act);
    for (int i = 0; i < 100; ++i) sac.act(o.data(), 1, a1.data(), true);
    const auto t2 = Clock::now();
    const int infer = 5000;
    for (int i = 0; i < infer; ++i) sac.act(o.data(), 1, a1.data(), true);
    std::cout << "  policy inference, batch 1: " << std::setprecision(1) << seconds(t2) / infer * 1e6 << " us\n";
  }

  // end to end on Cassie: 4 envs on 2 threads, one update per 4 transitions
  {
    env::ImitationEnvConfig ec = env::loadImitationEnvConfig(sim::resolvePath("config/imitation.yaml"));
    env::VecEnv vec(ec, 4, 2);
    rl::VecEnvSource source(vec);
    rl::SacConfig sc;
    sc.batch = batch;
    sc.torch_threads = threads;
    rl::Sac sac(obs, act, sc);
    rl::ReplayBuffer buffer(100000, obs, act);
    source.reset();
    std::vector<double> actions(4 * act), prev;
    double t_sim = 0.0, t_learn = 0.0;
    long samples = 0, n_updates = 0;
    const auto t0 = Clock::now();
    while (seconds(t0) < 20.0) {
      prev = source.obs();
      auto ta = Clock::now();
      sac.act(prev.data(), 4, actions.data(), false);
      t_learn += seconds(ta);
      auto ts = Clock::now();
      source.step(actions);
      t_sim += seconds(ts);
      for (int i = 0; i < 4; ++i) {
        const bool done = source.terminated()[i] || source.truncated()[i];
        buffer.add(prev.data() + i * obs, actions.data() + i * act, source.rewards()[i],
                   (done ? source.finalObs().data() : source.obs().data()) + i * obs, source.terminated()[i]);
      }
      samples += 4;
      if (buffer.size() >= 1024) {
        auto tl = Clock::now();
        sac.update(buffer);
        t_learn += seconds(tl);
        ++n_updates;
      }
    }
    const double total = seconds(t0);
    std::cout << "  Cassie imitation, 4 envs / 2 threads, 1 update per 4 samples: " << std::setprecision(0)
              << samples / total << " samples/s, " << n_updates / total << " updates/s; time in simulation "
              << std::setprecision(0) << 100 * t_sim / total << "%, learning " << 100 * t_learn / total << "%\n";
  }
  return 0;
}
