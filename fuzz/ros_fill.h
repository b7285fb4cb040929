// Incoming messages filled field by field from the fuzz input: every float64 one of the awkward
// values (NaN, Inf, huge, subnormal, raw bits) or an ordinary one, every array of the expected
// size or of any other up to twice it.
#pragma once

#include <cassie_irl/CassieState.h>
#include <cassie_irl/PDTarget.h>

#include "cassie_irl/model/cassie_layout.h"
#include "fuzz_common.h"

namespace cassie_irl::fuzz {

inline void fill(FuzzedDataProvider& in, geometry_msgs::Vector3& v) {
  v.x = awkwardDouble(in), v.y = awkwardDouble(in), v.z = awkwardDouble(in);
}
inline void fill(FuzzedDataProvider& in, geometry_msgs::Point& v) {
  v.x = awkwardDouble(in), v.y = awkwardDouble(in), v.z = awkwardDouble(in);
}
inline void fill(FuzzedDataProvider& in, geometry_msgs::Quaternion& q) {
  q.w = awkwardDouble(in), q.x = awkwardDouble(in), q.y = awkwardDouble(in), q.z = awkwardDouble(in);
}

inline void fillState(FuzzedDataProvider& in, CassieState& m) {
  m.header.seq = in.ConsumeIntegral<std::uint32_t>();
  m.header.stamp.sec = in.ConsumeIntegral<std::uint32_t>();
  m.header.stamp.nsec = in.ConsumeIntegralInRange<std::uint32_t>(0, 999999999);
  m.episode = in.ConsumeIntegral<std::uint64_t>();
  m.step = in.ConsumeBool() ? in.ConsumeIntegralInRange<std::uint64_t>(0, 1000) : in.ConsumeIntegral<std::uint64_t>();
  m.episode_time = awkwardDouble(in);
  fillDoubles(in, m.joint_position, model::kNumJoints);
  fillDoubles(in, m.joint_velocity, model::kNumJoints);
  fillDoubles(in, m.motor_torque, model::kNumMotors);
  fill(in, m.imu_orientation);
  fill(in, m.imu_angular_velocity);
  fill(in, m.imu_linear_acceleration);
  fill(in, m.pelvis_pose.position);
  fill(in, m.pelvis_pose.orientation);
  fill(in, m.pelvis_linear_velocity);
  fill(in, m.pelvis_angular_velocity);
  m.foot_wrench.resize(awkwardSize(in, model::kNumLegs));
  for (auto& w : m.foot_wrench) fill(in, w.force), fill(in, w.torque);
  m.foot_position.resize(awkwardSize(in, model::kNumLegs));
  for (auto& p : m.foot_position) fill(in, p);
  fillDoubles(in, m.foot_touch, model::kNumLegs);
  fill(in, m.com_position);
  fill(in, m.com_velocity);
  fill(in, m.angular_momentum);
  m.on_gantry = in.ConsumeBool();
  m.done = in.ConsumeBool();
  m.done_reason = in.ConsumeIntegral<std::uint8_t>();
  m.done_message = in.ConsumeRandomLengthString(64);
}

inline void fillTarget(FuzzedDataProvider& in, PDTarget& m) {
  m.header.stamp.sec = in.ConsumeIntegral<std::uint32_t>();
  m.episode = in.ConsumeIntegral<std::uint64_t>();
  m.step = in.ConsumeIntegral<std::uint64_t>();
  fillDoubles(in, m.position, model::kNumMotors);
  fillDoubles(in, m.velocity, model::kNumMotors);
  fillDoubles(in, m.kp, model::kNumMotors);
  fillDoubles(in, m.kd, model::kNumMotors);
  fillDoubles(in, m.torque, model::kNumMotors);
  m.mode = in.ConsumeBool() ? in.ConsumeIntegralInRange<std::uint8_t>(0, 1) : in.ConsumeIntegral<std::uint8_t>();
}

}  // namespace cassie_irl::fuzz
