// Loopback-only listening sockets for a process whose ROS address is loopback.
//
// roscpp keeps its TCPROS listener on 127.0.0.1 when ROS_IP / ROS_HOSTNAME (or __ip:= /
// __hostname:=) name loopback, but its XML-RPC server (xmlrpcpp's XmlRpcSocket::bind) always binds
// 0.0.0.0: anyone on the network can then call the node's slave API (publisherUpdate: make it
// subscribe to a fake publisher, whose caller id it cannot check; shutdown; paramUpdate).
// libcassie_irl_loopback defines bind(): while the address override is loopback, a bind to the
// any-address (0.0.0.0 or ::) binds the loopback address instead, same port; otherwise, and for
// every other address, it is the C library's bind. cassie_irl_ros links it, so every node of this
// package (and its test programs) gets it; other roscpp programs (rosout, the nodelet manager,
// robot_state_publisher, rosbag) get it with LD_PRELOAD=$CASSIE_IRL_LOOPBACK_LIB (env-hooks/).
#pragma once

namespace cassie_irl {
namespace graph {

// true when this process's ROS address override is loopback: the first of __hostname:= / __ip:=
// on its command line, ROS_HOSTNAME, ROS_IP is localhost, 127.x.y.z or ::1 (read once)
bool loopbackOnlyNetwork();

}  // namespace graph
}  // namespace cassie_irl
