// Imitation-environment throughput: control steps per second with one environment on one core
// and with N environments on two worker threads, on flat and rough terrain, plus the share of
// time spent outside mj_step (CassieSim's profiling clock around every mj_step call) and, as the
// machine's own ceiling, the scaling of two unsynchronised single-env loops run at once.
//
//   bench_env [--seconds S] [--envs N] [--out FILE.yaml]
#include <chrono>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <random>
#include <thread>

#include "bench_record.h"
#include "cassie_irl/env/vec_env.h"

using namespace cassie_irl;
using Clock = std::chrono::steady_clock;

namespace {

// control steps/s of a VecEnv under small random residuals
double rate(env::VecEnv& vec, double seconds) {
  std::mt19937 rng(0);
  std::normal_distribution<double> n(0.0, 0.02);
  std::vector<double> actions(static_cast<std::size_t>(vec.size()) * vec.actDim());
  vec.reset();
  long steps = 0;
  const auto t0 = Clock::now();
  double elapsed = 0.0;
  while (elapsed < seconds) {
    for (double& a : actions) a = n(rng);
    vec.step(actions);
    steps += vec.size();
    elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  return steps / elapsed;
}

// the machine's own ceiling: two unsynchronised single-env loops on two threads at once
double independentPairRate(const env::ImitationEnvConfig& c, double seconds) {
  double rates[2] = {0, 0};
  std::vector<std::thread> threads;
  for (int k = 0; k < 2; ++k) {
    threads.emplace_back([&, k] {
      env::ImitationEnvConfig ck = c;
      ck.seed = c.seed + 100 + k;
      env::VecEnv one(ck, 1, 1);
      rates[k] = rate(one, seconds);
    });
  }
  for (auto& t : threads) t.join();
  return rates[0] + rates[1];
}

}  // namespace

int main(int argc, char** argv) {
  bench::Record record("bench_env", argc, argv);
  double seconds = 3.0;
  int envs = 4;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--seconds") && i + 1 < argc)
      seconds = std::stod(argv[++i]);
    else if (!std::strcmp(argv[i], "--envs") && i + 1 < argc)
      envs = std::stoi(argv[++i]);
    else {
      std::cerr << "usage: bench_env [--seconds S] [--envs N] [--out FILE.yaml]\n";
      return 1;
    }
  }
  std::cout << "bench_env: imitation env control steps/s (60 physics steps each), " << seconds << " s per figure\n"
            << std::fixed << std::setprecision(0);
  for (const char* terrain : {"flat", "gravel"}) {
    env::ImitationEnvConfig c = env::loadImitationEnvConfig(sim::resolvePath("config/imitation.yaml"));
    c.sim.terrain = terrain;
    env::VecEnv one(c, 1, 1);
    static_cast<env::ImitationEnv&>(one.env(0)).sim().setProfiling(true);
    const auto t0 = Clock::now();
    const double r1 = rate(one, seconds);
    const double total = std::chrono::duration<double>(Clock::now() - t0).count();
    const double outside = 1.0 - static_cast<env::ImitationEnv&>(one.env(0)).sim().mjStepSeconds() / total;
    env::VecEnv many(c, envs, 2);
    const double rn = rate(many, seconds);
    const double pair = independentPairRate(c, seconds);
    std::cout << "  " << std::setw(6) << terrain << ": 1 env 1 core " << std::setw(5) << r1 << "   " << envs
              << " envs 2 threads " << std::setw(5) << rn << "   scaling " << std::setprecision(2) << rn / r1
              << "x (two independent loops: " << pair / r1 << "x)   time outside mj_step (1 env) "
              << std::setprecision(1) << 100.0 * outside << "%\n"
              << std::setprecision(0);
    const std::string t(terrain);
    record.figure(t + "_1env_steps_per_s", r1, "control steps/s, one core");
    record.figure(t + "_" + std::to_string(envs) + "envs_2threads_steps_per_s", rn, "control steps/s, two threads");
    record.figure(t + "_scaling", rn / r1, "x");
    record.figure(t + "_independent_pair_scaling", pair / r1, "x (the machine's ceiling)");
    record.figure(t + "_outside_mj_step_percent", 100.0 * outside, "% of one env's time");
  }
  return record.write() ? 0 : 1;
}
