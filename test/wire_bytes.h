// A ROS message as the bytes roscpp puts on the wire (the body, without the 4-byte length
// prefix): for the tests that feed the wire checks, the bag readers and the streams' comparisons.
#pragma once

#include <ros/serialization.h>

#include <cstdint>
#include <vector>

namespace cassie_irl::test {

template <class M>
std::vector<std::uint8_t> wireBytes(const M& m) {
  std::vector<std::uint8_t> bytes(::ros::serialization::serializationLength(m));
  ::ros::serialization::OStream out(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  ::ros::serialization::serialize(out, m);
  return bytes;
}

}  // namespace cassie_irl::test
