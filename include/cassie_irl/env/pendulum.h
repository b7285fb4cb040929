// Pendulum swing-up in MuJoCo: the small control task with a known reward, used to check that
// the learners learn (SAC) and that inverse RL recovers a reward (IPMD).
//
// theta = 0 is upright. Observation (3): cos theta, sin theta, theta-dot. Action (1): torque in
// [-2, 2] N m. Reward: -(theta^2 + 0.1 theta-dot^2 + 0.001 u^2) per 0.05 s step, theta wrapped
// to [-pi, pi]; episodes of 200 steps from a uniformly random angle and speed in [-1, 1] rad/s.
// A random policy scores about -1200 per episode; a good swing-up about -150.
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <string>

#include "cassie_irl/env/env.h"
#include "cassie_irl/model/mujoco_model.h"

namespace cassie_irl::env {

struct PendulumConfig {
  std::string model_path = "urdf/pendulum.xml";
  int episode_steps = 200;
  int substeps = 5;  // 5 x 10 ms per step
  std::uint64_t seed = 0;
};

class PendulumEnv : public Env {
 public:
  static constexpr int kObs = 3;
  static constexpr int kAct = 1;
  static constexpr double kMaxTorque = 2.0;

  explicit PendulumEnv(const PendulumConfig& config = {});
  int obsDim() const override { return kObs; }
  int actDim() const override { return kAct; }
  double actionScale(int) const override { return kMaxTorque; }
  void reset(double* obs) override;
  StepResult step(const double* action, double* obs) override;

  // the true reward of the state (obs layout) and action (N m), as the task defines it
  static double trueReward(const double* obs, const double* action);
  double angle() const;  // wrapped to [-pi, pi]

 private:
  void observe(double* obs) const;

  PendulumConfig config_;
  model::MjModelPtr model_;
  model::MjDataPtr data_;
  std::mt19937_64 rng_;
  int steps_ = 0;
};

}  // namespace cassie_irl::env
