// rostest (graph_source.test): GraphSource against ImitationEnv on the same actions.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <random>

#include "cassie_irl/env/imitation.h"
#include "cassie_irl/ros/graph_source.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;

namespace {
int episode_steps = 40;
}

TEST(GraphSource, SameTransitionsAsTheInProcessMdp) {
  ros::NodeHandle nh;
  graph::GraphSourceConfig gc;
  gc.ns = "/cassie";
  graph::GraphSource source(nh, gc);
  env::ImitationEnvConfig ec = env::loadImitationEnvConfig(sim::resolvePath(gc.env_config));
  ec.random_phase = false;
  ec.episode_steps = episode_steps;
  env::ImitationEnv env(ec);
  std::vector<double> obs(env::kObsDim), next(env::kObsDim);
  source.reset();
  env.reset(obs.data());
  auto expectSame = [](const std::vector<double>& a, const std::vector<double>& b, const std::string& what) {
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
    EXPECT_LT(worst, 1e-9) << what;
    return worst;
  };
  expectSame(source.obs(), obs, "first observation");
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0.0, 0.4);
  int fell = 0, low_reward = 0, time_limit = 0, steps = 0;
  double worst = 0.0;
  while (steps < 300 && !(fell && low_reward && time_limit && steps >= 150)) {
    std::vector<double> a(env::kActDim);
    // mostly small actions (long episodes, the time limit), now and then large ones (falls)
    const double gain = (steps / 50) % 3 == 2 ? 2.5 : 0.3;
    for (double& v : a) v = std::clamp(gain * g(rng), -1.0, 1.0);
    env::Action da{};
    for (int k = 0; k < env::kActDim; ++k) da[k] = ec.action_scale * a[k];
    const env::StepResult r = env.step(da, next.data());
    source.step(a);
    ++steps;
    const std::string at = "step " + std::to_string(steps);
    EXPECT_NEAR(source.rewards()[0], r.reward, 1e-9) << at;
    EXPECT_EQ(static_cast<bool>(source.terminated()[0]), r.terminated) << at;
    EXPECT_EQ(static_cast<bool>(source.truncated()[0]), r.truncated) << at;
    if (r.terminated || r.truncated) {
      worst = std::max(worst, expectSame(source.finalObs(), next, "final observation, " + at));
      const sim::SensorSnapshot& s = env.sim().sensors();
      if (r.truncated)
        ++time_limit;
      else if (s.pelvis_position[2] < ec.min_height)
        ++fell;
      else
        ++low_reward;
      env.reset(obs.data());
    } else {
      obs = next;
    }
    worst = std::max(worst, expectSame(source.obs(), obs, "observation, " + at));
  }
  std::cout << "[graph source] " << steps << " steps: " << fell << " falls, " << low_reward
            << " ends on r_I < min_reward, " << time_limit << " time limits; worst observation difference " << worst
            << "\n";
  EXPECT_GE(fell + low_reward, 1);
  EXPECT_GE(time_limit, 1);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_graph_source");
  ros::NodeHandle pnh("~");
  pnh.getParam("episode_steps", episode_steps);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
