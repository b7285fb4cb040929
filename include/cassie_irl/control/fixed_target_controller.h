// A controller that answers every state with one fixed PD target (the standing posture by
// default). It does not balance: the gantry must hold the robot. The policy node's `hold` mode
// (`stand` is the balancing StandingController).
#pragma once

#include <string>

#include "cassie_irl/control/controller.h"
#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl::control {

// the standing posture's motor targets (left leg mirrored to the right: roll and yaw change sign)
// with the published gains: what CassieSim::standingTarget() holds for the same pose
sim::MotorCommand standingMotorCommand(const sim::StandingPose& pose);

class FixedTargetController : public Controller {
 public:
  // throws InvalidArgument when the target holds a non-finite value or a negative gain
  explicit FixedTargetController(const sim::MotorCommand& target, std::string name = "fixed_target");

  void reset() override {}
  sim::MotorCommand act(const sim::SensorSnapshot& state) noexcept override { return target_; }
  std::string name() const override { return name_; }

 private:
  sim::MotorCommand target_;
  std::string name_;
};

}  // namespace cassie_irl::control
