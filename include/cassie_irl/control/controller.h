// The seam between whatever decides the motor commands and whatever executes them.
//
// A Controller sees only what Cassie's sensors and state estimator report (SensorSnapshot, the
// core twin of the robot-state message) and answers with the PD target for the motor drives.
// The policy node wraps one; CassieSim, the ROS graph or a hardware driver executes its output.
#pragma once

#include <string>

#include "cassie_irl/sim/cassie_sim.h"

namespace cassie_irl::control {

class Controller {
 public:
  virtual ~Controller() = default;
  // forget any internal state (phase clocks, filters) at an episode start
  virtual void reset() = 0;
  // the command for this state; must not throw (inside the control loop): on trouble it returns
  // sim::MotorCommand::damping()
  virtual sim::MotorCommand act(const sim::SensorSnapshot& state) noexcept = 0;
  virtual std::string name() const = 0;
};

}  // namespace cassie_irl::control
