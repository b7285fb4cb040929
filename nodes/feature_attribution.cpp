// feature_attribution: per control step of the stream, the locomotion features, the
// value-decomposition approximation of r_theta and its Integrated Gradients (see
// include/cassie_irl/ros/attribution_node.h).
#include <ros/ros.h>

#include "cassie_irl/ros/attribution_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "feature_attribution");
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<cassie_irl::graph::AttributionNode> node;
  try {
    node = std::make_unique<cassie_irl::graph::AttributionNode>(nh, pnh);
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("feature_attribution: " << e.what());
    return 1;
  }
  ros::spin();
  return 0;
}
