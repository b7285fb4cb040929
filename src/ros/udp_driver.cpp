#include "cassie_irl/ros/udp_driver.h"

#include <cstring>
#include <sstream>

#include "cassie_irl/model/cassie_index.h"
#include "cassie_irl/model/mujoco_model.h"
#include "cassie_irl/ros/node_priority.h"
#include "cassie_irl/ros/params.h"
#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl::graph {

UdpDriverConfig loadUdpDriverConfig(const ::ros::NodeHandle& pnh) {
  ParamReader p(pnh);
  UdpDriverConfig c;
  hw::UdpRobotConfig& r = c.robot;
  p.read("bind_address", r.bind_address);
  p.read("bind_port", r.bind_port);
  p.require(r.bind_port >= 0 && r.bind_port <= 65535, "bind_port", "in [0, 65535]");
  p.read("robot_address", r.robot_address);
  p.read("robot_port", r.robot_port);
  p.require(r.robot_port >= 1 && r.robot_port <= 65535, "robot_port", "in [1, 65535]");
  p.read("ticks_per_control_period", r.ticks_per_control_period);
  p.require(r.ticks_per_control_period >= 1, "ticks_per_control_period", ">= 1 (60: the policy's 33.3 Hz)");
  double rate = 1.0 / r.tick_period;
  p.read("tick_rate", rate);
  p.require(rate >= 100.0 && rate <= 20000.0, "tick_rate", "in [100, 20000] Hz (the robot's 2000)");
  r.tick_period = 1.0 / rate;
  p.read("calibration", r.calibration);
  p.read("estimator_config", r.estimator_config);
  p.read("model_path", r.model_path);
  p.read("joint_range_margin", r.joint_range_margin);
  p.require(r.joint_range_margin >= 0.0, "joint_range_margin", ">= 0 (rad)");
  p.read("max_joint_speed", r.max_joint_speed);
  p.require(r.max_joint_speed > 0.0, "max_joint_speed", "> 0 (rad/s)");
  p.read("announce_period", r.announce_period);
  p.require(r.announce_period > 0.0, "announce_period", "> 0 (s)");
  p.read("restart_silence", r.restart_silence);
  p.require(r.restart_silence > 0.0, "restart_silence", "> 0 (s)");
  p.read("realtime_priority", c.realtime_priority);
  readIoPriority(p, "io_priority", c.io_priority);
  p.read("wait_for_policy", c.wait_for_policy);
  c.side.mode = "hardware";
  readRobotSideConfig(p, "command_timeout", c.side);
  ROS_INFO_STREAM("cassie_udp_driver parameters (" << pnh.getNamespace() << "):\n" << p.log());
  return c;
}

UdpDriver::UdpDriver(::ros::NodeHandle nh, ::ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), config_(loadUdpDriverConfig(pnh)) {
  std::ostringstream log;
  robot_ = std::make_unique<hw::UdpRobot>(config_.robot, &log);
  ROS_INFO_STREAM("cassie_udp_driver: " << log.str());
  // the target limits' joint ranges from the same model the reading is checked against
  model::LoadedModel loaded = model::loadMjcf(sim::resolvePackagePath(config_.robot.model_path));
  const model::CassieIndex ix = model::CassieIndex::resolve(loaded.model.get(), false);
  side_ = std::make_unique<RobotSide>(nh_, pnh_, config_.side, loaded.model.get(), ix, "cassie_udp_driver");
}

UdpDriver::~UdpDriver() { stop(); }

void UdpDriver::start() {
  if (running_) return;
  running_ = true;
  raiseProcessPriority("cassie_udp_driver", "the node's threads", config_.io_priority);
  thread_ = std::thread([this] {
    raiseThreadPriority("cassie_udp_driver", "the PD loop", config_.realtime_priority ? kLoopPriority : 0);
    if (config_.wait_for_policy) {
      ROS_INFO_STREAM(
          "cassie_udp_driver: waiting for a policy (a state subscriber and a pd_target publisher) "
          "before taking the robot (~wait_for_policy)");
      while (running_ && ::ros::ok() &&
             (side_->statePublisher().getNumSubscribers() == 0 || side_->targetSubscriber().getNumPublishers() == 0)) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      // let the policy finish its handshake before the first state goes out
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      ROS_INFO_STREAM("cassie_udp_driver: a policy is connected; taking the robot");
    }
    RobotSide::Hooks hooks;
    hooks.publish_first_reading = true;
    hooks.restart_silence = config_.robot.restart_silence;
    side_->runRealtime(*robot_, running_, hooks);
  });
}

void UdpDriver::stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

}  // namespace cassie_irl::graph
