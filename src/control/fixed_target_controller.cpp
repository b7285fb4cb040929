#include "cassie_irl/control/fixed_target_controller.h"

#include <utility>

namespace cassie_irl::control {

sim::MotorCommand standingMotorCommand(const sim::StandingPose& pose) {
  sim::MotorArray q{};
  for (std::size_t i = 0; i < 5; ++i) {
    q[i] = pose.motors[i];
    q[5 + i] = (i < 2) ? -pose.motors[i] : pose.motors[i];
  }
  return sim::MotorCommand::withDefaultGains(q);
}

FixedTargetController::FixedTargetController(const sim::MotorCommand& target, std::string name)
    : target_(target), name_(std::move(name)) {
  target_.validate();
}

}  // namespace cassie_irl::control
