// A learned residual policy as a Controller: a = â + δa, the base (reference) motor targets plus
// the network's residual, with the published gains. The observation uses only what the state
// message carries (Cassie's sensors and state estimator) and the controller's own phase clock.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>

#include "cassie_irl/control/controller.h"
#include "cassie_irl/control/policy_network.h"

namespace cassie_irl::control {

// observation layout (kObservationSize entries):
//   joint positions (14), joint velocities (14), pelvis orientation quaternion w,x,y,z (4),
//   IMU angular velocity (3), pelvis linear velocity in the pelvis frame (3), pelvis height (1),
//   reference phase sin, cos (2)
constexpr int kObservationSize = 41;
void buildPhaseObservation(const sim::SensorSnapshot& state, double phase, Eigen::VectorXd& out);

struct PolicyControllerConfig {
  sim::MotorCommand base;     // â: the reference motor targets (standing posture for now)
  double action_scale = 0.1;  // rad per unit of network output
  double phase_period = 0.8;  // s, one gait cycle of the reference phase clock
};

class PolicyController : public Controller {
 public:
  // throws InvalidArgument when the network's sizes are not kObservationSize -> 10
  PolicyController(std::unique_ptr<PolicyNetwork> network, const PolicyControllerConfig& config);

  void reset() override {}
  sim::MotorCommand act(const sim::SensorSnapshot& state) noexcept override;
  std::string name() const override { return "policy(" + network_->describe() + ")"; }

 private:
  std::unique_ptr<PolicyNetwork> network_;
  PolicyControllerConfig config_;
  Eigen::VectorXd obs_, action_;
};

}  // namespace cassie_irl::control
