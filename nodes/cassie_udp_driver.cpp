// cassie_udp_driver: a Cassie behind Agility's UDP interface on the robot's topics (see
// include/cassie_irl/ros/udp_driver.h).
#include <ros/ros.h>

#include "cassie_irl/ros/udp_driver.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "cassie_udp_driver");
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<cassie_irl::graph::UdpDriver> driver;
  try {
    driver = std::make_unique<cassie_irl::graph::UdpDriver>(nh, pnh);
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("cassie_udp_driver: " << e.what());
    return 1;
  }
  // targets and figures on the spinner's threads, the 2 kHz loop on its own
  ros::AsyncSpinner spinner(2);
  spinner.start();
  driver->start();
  ros::waitForShutdown();
  driver->stop();
  return 0;
}
