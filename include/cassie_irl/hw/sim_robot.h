// CassieSim as the robot behind the robot side's realtime loop (sim_bridge's realtime mode): the PD
// loop of the motor drives at wall-clock rate, one physics step per tick.
#pragma once

#include <time.h>

#include "cassie_irl/hw/robot_interface.h"

namespace cassie_irl::hw {

class SimRobot : public RobotInterface {
 public:
  // ticks at physics_rate Hz of wall time (> 0); the simulation outlives this object
  SimRobot(sim::CassieSim& sim, double physics_rate);

  // sleeps until the next tick's deadline (far behind, 20 ticks: resynchronises instead of
  // bursting); always kOk
  ReadStatus read(double timeout_s) noexcept override;
  // what the simulated robot reports: CassieSim::observed() (the truth unless the sim config's
  // perturbation delays or corrupts the sensing), read when asked for (once per control period:
  // the ticks in between skip the sensors, as a lockstep control period does)
  const sim::SensorSnapshot& sensors() const noexcept override {
    sim_.refreshSensors();
    return sim_.observed();
  }
  void command(const sim::MotorCommand& command) noexcept override { sim_.setTargetSafe(command); }
  // one physics step under the held target, without reading the sensors
  void write() noexcept override;
  int ticksPerControlPeriod() const noexcept override { return sim_.config().control_steps; }
  double tickPeriod() const noexcept override { return 1.0 / rate_; }
  std::string describe() const override;

  // the last physics step's status (kUnstable: the episode must end)
  sim::StepStatus lastStatus() const { return last_status_; }

 private:
  sim::CassieSim& sim_;
  double rate_;
  long period_ns_;
  timespec next_{};
  bool started_ = false;
  sim::StepStatus last_status_ = sim::StepStatus::kOk;
};

}  // namespace cassie_irl::hw
