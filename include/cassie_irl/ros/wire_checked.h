// A message read through its wire-layout check (wire_layout.h) before roscpp deserializes it:
// roscpp sizes an array from its length prefix before it looks whether the bytes are there, so one
// garbled prefix asks for gigabytes (the fuzz finding of demonstration_bag; on a live topic, any
// publisher that reaches the master can send one). WireChecked<M> has M's type on the wire (its
// md5sum and datatype), so it is what a bag reader instantiates (ros/demonstrations.cpp) and what
// every subscriber to states and PD targets takes: the driver-facing nodes (ros/robot_side.cpp:
// sim_bridge's and the UDP driver's PD targets; ros/policy_node.cpp: the policy's states), the
// scoring nodes (ros/step_pairer.h: reward_net, feature_attribution) and the trainers' sources
// (ros/graph_source.h). Reading one walks the layout over the bytes
// and deserializes the message only when they fit; otherwise `problem` names the field. A
// publisher in the same process (nodelets) then reaches it serialized, not by pointer.
#pragma once

#include <cassie_irl/CassieState.h>
#include <cassie_irl/PDTarget.h>
#include <ros/message_traits.h>
#include <ros/serialization.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "cassie_irl/ros/wire_layout.h"

namespace cassie_irl::graph::wire {

template <class Message>
struct WireChecked {
  Message msg;
  std::string problem;  // empty when the bytes fit the layout (msg then holds them)
};
// what a subscriber's callback takes
template <class Message>
using CheckedPtr = boost::shared_ptr<const WireChecked<Message>>;

inline std::string wireProblem(const CassieState*, const std::uint8_t* data, std::size_t size) {
  return cassieStateWireProblem(data, size);
}
inline std::string wireProblem(const PDTarget*, const std::uint8_t* data, std::size_t size) {
  return pdTargetWireProblem(data, size);
}

}  // namespace cassie_irl::graph::wire

namespace ros::message_traits {
template <class M>
struct MD5Sum<cassie_irl::graph::wire::WireChecked<M>> {
  static const char* value() { return MD5Sum<M>::value(); }
  static const char* value(const cassie_irl::graph::wire::WireChecked<M>&) { return value(); }
};
template <class M>
struct DataType<cassie_irl::graph::wire::WireChecked<M>> {
  static const char* value() { return DataType<M>::value(); }
  static const char* value(const cassie_irl::graph::wire::WireChecked<M>&) { return value(); }
};
template <class M>
struct Definition<cassie_irl::graph::wire::WireChecked<M>> {
  static const char* value() { return Definition<M>::value(); }
  static const char* value(const cassie_irl::graph::wire::WireChecked<M>&) { return value(); }
};
}  // namespace ros::message_traits

namespace ros::serialization {
template <class M>
struct Serializer<cassie_irl::graph::wire::WireChecked<M>> {
  template <typename Stream>
  static void read(Stream& stream, cassie_irl::graph::wire::WireChecked<M>& m) {
    m.problem = cassie_irl::graph::wire::wireProblem(&m.msg, stream.getData(), stream.getLength());
    if (m.problem.empty()) deserialize(stream, m.msg);
  }
};
}  // namespace ros::serialization
