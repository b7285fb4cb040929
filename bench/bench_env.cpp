// Imitation-environment throughput: control steps per second with one environment on one core
// and with N environments on two worker threads, on flat and rough terrain, plus the share of
// time spent outside mj_step (measured against bare mj_step on the same model in the same run).
//
//   bench_env [--seconds S] [--envs N]
#include <chrono>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <random>

#include "cassie_irl/env/vec_env.h"

using namespace cassie_irl;
using Clock = std::chrono::steady_clock;

namespace {

// control steps/s of a VecEnv under small random residuals
double rate(env::VecEnv& vec, double seconds) {
  std::mt19937 rng(0);
  std::normal_distribution<double> n(0.0, 0.02);
  std::vector<double> actions(static_cast<std::size_t>(vec.size()) * env::kActDim);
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

// bare mj_step/s on the env's own model from its current state (a reset walking pose)
double bareRate(env::ImitationEnv& e, double seconds) {
  std::vector<double> obs(env::kObsDim);
  e.reset(obs.data());
  const mjModel* m = e.sim().model();
  model::MjDataPtr d = model::makeData(m);
  std::vector<double> q0(e.sim().data()->qpos, e.sim().data()->qpos + m->nq);
  std::vector<double> v0(e.sim().data()->qvel, e.sim().data()->qvel + m->nv);
  long steps = 0;
  const auto t0 = Clock::now();
  double elapsed = 0.0;
  while (elapsed < seconds) {
    mj_resetData(m, d.get());
    std::copy(q0.begin(), q0.end(), d->qpos);
    std::copy(v0.begin(), v0.end(), d->qvel);
    for (int i = 0; i < 600; ++i) mj_step(m, d.get());  // 10 control periods, like an episode start
    steps += 600;
    elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  return steps / elapsed;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 3.0;
  int envs = 4;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--seconds") && i + 1 < argc) seconds = std::stod(argv[++i]);
    else if (!std::strcmp(argv[i], "--envs") && i + 1 < argc) envs = std::stoi(argv[++i]);
    else {
      std::cerr << "usage: bench_env [--seconds S] [--envs N]\n";
      return 1;
    }
  }
  std::cout << "bench_env: imitation env control steps/s (60 physics steps each), " << seconds
            << " s per figure\n" << std::fixed << std::setprecision(0);
  for (const char* terrain : {"flat", "gravel"}) {
    env::ImitationEnvConfig c = env::loadImitationEnvConfig(sim::resolvePath("config/imitation.yaml"));
    c.sim.terrain = terrain;
    env::VecEnv one(c, 1, 1);
    const double r1 = rate(one, seconds);
    const double bare = bareRate(one.env(0), seconds) / c.sim.control_steps;
    env::VecEnv many(c, envs, 2);
    const double rn = rate(many, seconds);
    std::cout << "  " << std::setw(6) << terrain << ": 1 env 1 core " << std::setw(5) << r1
              << "   " << envs << " envs 2 threads " << std::setw(5) << rn << "   scaling "
              << std::setprecision(2) << rn / r1 << "x   bare mj_step equivalent " << std::setprecision(0)
              << bare << "   time outside mj_step " << std::setprecision(1) << 100.0 * (1.0 - r1 / bare)
              << "%\n" << std::setprecision(0);
  }
  return 0;
}
