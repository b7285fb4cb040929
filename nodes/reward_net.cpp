// reward_net: r_theta (and the hand-made terms) per control step of the stream, a batch
// service, and weights that switch when the trainer publishes (see include/cassie_irl/ros/reward_node.h).
#include <ros/ros.h>

#include "cassie_irl/ros/reward_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "reward_net");
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<cassie_irl::graph::RewardNode> node;
  try {
    node = std::make_unique<cassie_irl::graph::RewardNode>(nh, pnh);
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("reward_net: " << e.what());
    return 1;
  }
  ros::spin();
  return 0;
}
