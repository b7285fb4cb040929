// A short stream for the reward-analysis tests: episodes of the imitation MDP from phase 0 with
// small random residuals (the robot walks a step or two, stumbles and falls), recorded as the
// graph would record them: a reading per control step and the PD target answering it.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "cassie_irl/analysis/reward_analysis.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl::test {

struct FixtureEpisode {
  std::vector<sim::SensorSnapshot> states;  // steps + 1 readings (0: the reset state)
  std::vector<sim::MotorCommand> targets;   // steps PD targets, answering states[k]
  std::vector<env::Action> delta_a;         // the residual of each target (rad)
};

// `episodes` episodes of `steps` control steps each (shorter if the physics diverges); the
// episode runs on after a fall, so that the feet leave and touch the ground
inline std::vector<FixtureEpisode> simulateEpisodes(int episodes, int steps, unsigned seed = 0) {
  env::ImitationEnvConfig c = env::loadImitationEnvConfig(sim::resolvePath("config/imitation.yaml"));
  c.random_phase = false;
  c.episode_steps = steps + 1;
  env::ImitationEnv e(c);
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 0.3);
  std::vector<FixtureEpisode> out(episodes);
  std::vector<double> obs(env::kObsDim);
  for (FixtureEpisode& ep : out) {
    e.reset(obs.data());
    ep.states.push_back(e.sim().sensors());
    for (int k = 0; k < steps; ++k) {
      env::Action da{};
      for (double& v : da) v = c.action_scale * std::clamp(g(rng), -1.0, 1.0);
      sim::MotorArray q{};
      for (int m = 0; m < env::kActDim; ++m) q[m] = e.nextReference().motor_target[m] + da[m];
      e.step(da, obs.data());
      const sim::SensorSnapshot& s = e.sim().sensors();
      if (!std::all_of(s.q.begin(), s.q.end(), [](double v) { return std::isfinite(v); })) break;
      ep.targets.push_back(sim::MotorCommand::withDefaultGains(q));
      ep.delta_a.push_back(da);
      ep.states.push_back(s);
    }
  }
  return out;
}

// the (state k, target k, state k + 1) steps of the episodes, numbered 0, 1, ...
inline std::vector<env::ControlStep> toSteps(const std::vector<FixtureEpisode>& episodes) {
  std::vector<env::ControlStep> steps;
  for (std::size_t e = 0; e < episodes.size(); ++e) {
    const FixtureEpisode& ep = episodes[e];
    for (std::size_t k = 0; k < ep.targets.size(); ++k) {
      env::ControlStep s;
      s.episode = e;
      s.step = k;
      s.state = ep.states[k];
      s.next_state = ep.states[k + 1];
      s.target = ep.targets[k];
      steps.push_back(s);
    }
  }
  return steps;
}

}  // namespace cassie_irl::test
