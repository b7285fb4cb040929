// sim_bridge: CassieSim on the robot's topics (see include/cassie_irl/ros/sim_bridge.h).
#include <ros/ros.h>

#include "cassie_irl/ros/sim_bridge.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_bridge");
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<cassie_irl::graph::SimBridge> bridge;
  try {
    bridge = std::make_unique<cassie_irl::graph::SimBridge>(nh, pnh);
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("sim_bridge: " << e.what());
    return 1;
  }
  // callbacks (targets, services, stats) on their own threads; the simulation on its own
  ros::AsyncSpinner spinner(2);
  spinner.start();
  bridge->start();
  ros::waitForShutdown();
  bridge->stop();
  return 0;
}
