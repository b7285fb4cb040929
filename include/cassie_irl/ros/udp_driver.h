// cassie_udp_driver: a Cassie behind Agility's UDP interface on the robot's topics. The same robot
// side as sim_bridge's realtime mode (robot_side.h: state publishing, target intake, the 50 ms
// command watchdog, ~stats and /diagnostics), with hw::UdpRobot as the robot: the policy node is
// the same in both, and cannot tell them apart but by the state's source.
//
// Topics (relative to the node's namespace): state (CassieState, every control period, pelvis pose
// and velocity from the state estimator), pd_target (PDTarget, in), joint_states, imu, odom, the
// foot wrenches (the estimator's vertical contact force), /tf, ~stats (BridgeStats), /diagnostics.
// Parameters: config/udp_driver.yaml (loopback, against cassie_udp_sim) and
// config/hardware/cassie_robot.yaml (the robot's addresses).
#pragma once

#include <ros/ros.h>

#include <atomic>
#include <memory>
#include <thread>

#include "cassie_irl/hw/udp_robot.h"
#include "cassie_irl/ros/robot_side.h"

namespace cassie_irl::graph {

struct UdpDriverConfig {
  hw::UdpRobotConfig robot;
  RobotSideConfig side;
  bool realtime_priority = false;  // try SCHED_FIFO for the loop thread (needs CAP_SYS_NICE / rtprio)
  int io_priority = 0;  // 1-79: the node's other threads (roscpp's target intake, timers) under SCHED_FIFO (0: off)
  // true: the driver takes the robot (sends its first packet) only once a policy subscribes to the
  // state and publishes PD targets; until then the robot's own heartbeat keeps its torque at zero
  bool wait_for_policy = true;
};

// reads the node's private parameters; throws ConfigError naming the parameter
UdpDriverConfig loadUdpDriverConfig(const ::ros::NodeHandle& pnh);

class UdpDriver {
 public:
  // throws ConfigError / NetworkError / ModelError naming the fix
  UdpDriver(::ros::NodeHandle nh, ::ros::NodeHandle pnh);
  ~UdpDriver();
  void start();  // the 2 kHz loop on its own thread
  void stop();

 private:
  ::ros::NodeHandle nh_, pnh_;
  UdpDriverConfig config_;
  std::unique_ptr<hw::UdpRobot> robot_;
  std::unique_ptr<RobotSide> side_;
  std::thread thread_;
  std::atomic<bool> running_{false};
};

}  // namespace cassie_irl::graph
