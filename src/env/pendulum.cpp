#include "cassie_irl/env/pendulum.h"

#include <algorithm>
#include <cmath>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl::env {
namespace {
double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }
}  // namespace

PendulumEnv::PendulumEnv(const PendulumConfig& config) : config_(config), rng_(config.seed) {
  model_ = model::loadMjcf(sim::resolvePath(config_.model_path)).model;
  data_ = model::makeData(model_.get());
}

double PendulumEnv::angle() const { return wrap(data_->qpos[0]); }

void PendulumEnv::observe(double* obs) const {
  obs[0] = std::cos(data_->qpos[0]);
  obs[1] = std::sin(data_->qpos[0]);
  obs[2] = data_->qvel[0];
}

double PendulumEnv::trueReward(const double* obs, const double* action) {
  const double theta = std::atan2(obs[1], obs[0]);
  const double u = std::clamp(action[0], -kMaxTorque, kMaxTorque);
  return -(theta * theta + 0.1 * obs[2] * obs[2] + 0.001 * u * u);
}

void PendulumEnv::reset(double* obs) {
  mj_resetData(model_.get(), data_.get());
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), speed(-1.0, 1.0);
  data_->qpos[0] = angle(rng_);
  data_->qvel[0] = speed(rng_);
  mj_forward(model_.get(), data_.get());
  steps_ = 0;
  observe(obs);
}

StepResult PendulumEnv::step(const double* action, double* obs) {
  if (!std::isfinite(action[0])) throw InvalidArgument("pendulum action is not finite");
  double before[kObs];
  observe(before);
  const double u = std::clamp(action[0], -kMaxTorque, kMaxTorque);
  StepResult r;
  r.reward = trueReward(before, &u);
  data_->ctrl[0] = u;
  for (int i = 0; i < config_.substeps; ++i) mj_step(model_.get(), data_.get());
  ++steps_;
  r.truncated = steps_ >= config_.episode_steps;
  observe(obs);
  return r;
}

}  // namespace cassie_irl::env
