#include "cassie_irl/env/rollout.h"

#include <cmath>

namespace cassie_irl::env {

EpisodeSummary runEpisode(ImitationEnv& env, const control::PolicyNetwork& network, double action_scale,
                          const std::function<void(const StepResult&)>& on_step) {
  EpisodeSummary ep;
  Eigen::VectorXd obs(kObsDim), out(kActDim);
  Action a{};
  env.reset(obs.data());
  const sim::Vec3 start = env.sim().sensors().com_position;
  const double dt = env.config().sim.control_steps * env.sim().physicsTimestep();
  for (;;) {
    network.evaluate(obs, out);
    for (int k = 0; k < kActDim; ++k) a[k] = action_scale * out(k);
    const StepResult r = env.step(a, obs.data());
    const ImitationTerms& t = env.lastTerms();
    ++ep.length;
    ep.r_i += t.total;
    ep.joint += t.joint;
    ep.com += t.com;
    ep.orient += t.orient;
    if (on_step) on_step(r);
    if (r.terminated) {
      const sim::SensorSnapshot& s = env.sim().sensors();
      const double ground = env.sim().heightfield().heightAt(s.pelvis_position[0], s.pelvis_position[1]);
      ep.fell = true;
      if (s.pelvis_position[2] - ground < env.config().min_height)
        ep.ended = "fell (pelvis low)";
      else if (t.total < env.config().min_reward)
        ep.ended = "r_I below min_reward";
      else
        ep.ended = "simulation unstable";
      break;
    }
    if (r.truncated) break;
  }
  const sim::Vec3& end = env.sim().sensors().com_position;
  ep.speed = (end[0] - start[0]) / (ep.length * dt);
  ep.lateral_drift = std::abs(end[1] - start[1]);
  return ep;
}

}  // namespace cassie_irl::env
