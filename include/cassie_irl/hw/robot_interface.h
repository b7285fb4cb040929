// One robot behind the graph's robot side, in the manner of ros_control's RobotHW: the realtime
// loop (ros/robot_side.h) calls read() once per tick of the robot's 2 kHz PD loop, command() when
// a new command is to be held, then write(). sim_bridge's simulation (SimRobot, realtime mode)
// and the UDP driver's Cassie (UdpRobot) are the two implementations: state publishing, target
// intake, the command watchdog and the figures are the robot side's, written once, so the
// simulated and the real robot cannot drift apart.
//
// Both calls run inside the control loop: they never throw and never allocate after the first
// tick; a fault is a status, and the command the robot is left with is a safe one.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "cassie_irl/sim/cassie_sim.h"

namespace cassie_irl::hw {

enum class ReadStatus {
  kOk,      // a new reading: sensors() is current
  kSilent,  // nothing came from the robot within the timeout: no command may be sent
  kFault,   // a reading came but cannot be trusted (non-finite or out-of-range values): the loop
            // commands damping
};

inline const char* toString(ReadStatus status) {
  switch (status) {
    case ReadStatus::kOk:
      return "ok";
    case ReadStatus::kSilent:
      return "silent";
    case ReadStatus::kFault:
      return "fault";
  }
  return "?";
}

class RobotInterface {
 public:
  virtual ~RobotInterface() = default;

  // waits for the robot's next tick (the simulation's deadline, the robot's next packet), at most
  // timeout_s seconds
  virtual ReadStatus read(double timeout_s) noexcept = 0;
  // the last reading, in the project's units and conventions (pelvis pose and velocity from the
  // simulator's ground truth or a state estimator)
  virtual const sim::SensorSnapshot& sensors() const noexcept = 0;
  // the command to hold from now on: the PD set points run by the drives (simulation) or by the
  // driver's PD law on the robot's measurements (UDP); a non-finite one becomes damping
  virtual void command(const sim::MotorCommand& command) noexcept = 0;
  // one tick's output under the held command: the simulation integrates one physics step; the
  // UDP robot runs the PD law on the newest reading and sends the torque (after a kFault reading:
  // the damping torque; motors disabled: zero)
  virtual void write() noexcept = 0;

  // ticks of the PD loop per control period (a state is published every this many ticks)
  virtual int ticksPerControlPeriod() const noexcept = 0;
  // s per tick (0.0005 at 2 kHz)
  virtual double tickPeriod() const noexcept = 0;
  // false while the robot's motors are disabled (radio SA switch off / STO): torque is zero
  virtual bool motorsEnabled() const noexcept { return true; }
  // the link to the robot since the last call (called from the figures' thread, not the loop:
  // implementations lock): packets in and out, datagrams dropped (wrong length, stale or out of
  // order), and the link's round trips (command sent -> the robot's reading that acknowledges it)
  struct LinkFigures {
    std::uint64_t packets_in = 0, packets_out = 0, packets_dropped = 0;
    std::vector<double> round_trip_us;
  };
  virtual void takeLinkFigures(LinkFigures& out) { out = LinkFigures{}; }
  // robot-specific figures for /diagnostics, as (name, value) pairs (figures' thread: lock)
  virtual void diagnostics(std::vector<std::pair<std::string, std::string>>& out) {}
  // one line saying what the robot is ("CassieSim urdf/scene.xml", "Cassie at 10.10.10.3:25000")
  virtual std::string describe() const = 0;
};

}  // namespace cassie_irl::hw
