// policy: state stream -> PD targets through a control::Controller, with the safety checks
// (see include/cassie_irl/ros/policy_node.h).
#include <ros/ros.h>

#include "cassie_irl/ros/policy_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "policy");
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<cassie_irl::graph::PolicyNode> node;
  try {
    node = std::make_unique<cassie_irl::graph::PolicyNode>(nh, pnh);
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("policy: " << e.what());
    return 1;
  }
  ros::spin();
  return 0;
}
