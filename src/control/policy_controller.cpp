#include "cassie_irl/control/policy_controller.h"

#include <Eigen/Geometry>
#include <cmath>

#include "cassie_irl/common/errors.h"

namespace cassie_irl::control {

void buildPhaseObservation(const sim::SensorSnapshot& s, double phase, Eigen::VectorXd& out) {
  out.resize(kObservationSize);
  int k = 0;
  for (double v : s.q) out[k++] = v;
  for (double v : s.qd) out[k++] = v;
  for (double v : s.pelvis_orientation) out[k++] = v;
  for (double v : s.imu_gyro) out[k++] = v;
  // the estimator's world-frame velocity, seen from the pelvis
  const Eigen::Quaterniond q(s.pelvis_orientation[0], s.pelvis_orientation[1], s.pelvis_orientation[2],
                             s.pelvis_orientation[3]);
  const Eigen::Vector3d v_world(s.pelvis_linear_velocity[0], s.pelvis_linear_velocity[1], s.pelvis_linear_velocity[2]);
  const Eigen::Vector3d v_body = q.normalized().conjugate() * v_world;
  for (int a = 0; a < 3; ++a) out[k++] = v_body[a];
  out[k++] = s.pelvis_position[2];
  out[k++] = std::sin(2.0 * M_PI * phase);
  out[k++] = std::cos(2.0 * M_PI * phase);
}

PolicyController::PolicyController(std::unique_ptr<PolicyNetwork> network, const PolicyControllerConfig& config)
    : network_(std::move(network)), config_(config) {
  if (!network_) throw InvalidArgument("PolicyController needs a network");
  if (network_->inputSize() != kObservationSize || network_->outputSize() != static_cast<int>(model::kNumMotors)) {
    throw InvalidArgument("the policy network maps " + std::to_string(network_->inputSize()) + " -> " +
                          std::to_string(network_->outputSize()) + ", expected " + std::to_string(kObservationSize) +
                          " -> " + std::to_string(model::kNumMotors) + " (observation -> motor residual)");
  }
  config_.base.validate();
  obs_.resize(kObservationSize);
  action_.resize(network_->outputSize());
}

sim::MotorCommand PolicyController::act(const sim::SensorSnapshot& state) noexcept {
  const double phase = std::fmod(state.time / config_.phase_period, 1.0);
  buildPhaseObservation(state, phase, obs_);
  network_->evaluate(obs_, action_);
  if (!action_.allFinite()) return sim::MotorCommand::damping();
  sim::MotorCommand t = config_.base;
  for (std::size_t m = 0; m < model::kNumMotors; ++m) {
    t.q[m] += config_.action_scale * action_[static_cast<Eigen::Index>(m)];
  }
  return t;
}

}  // namespace cassie_irl::control
