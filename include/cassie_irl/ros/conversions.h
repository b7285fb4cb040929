// (namespace cassie_irl::graph, not ::ros: generated message code in namespace cassie_irl names
// ros::message_operations, which a cassie_irl::ros namespace would shadow)
//
// Every conversion between ROS messages and the core's types, in paired functions:
// create...Msg (core -> message) and read...Msg (message -> core, validating).
//
// Frames: "world" (fixed, z up), "pelvis" (the robot base, URDF root), and per foot a
// world-aligned frame at the foot point ("left_foot_contact", "right_foot_contact") in which
// the foot wrenches are expressed.
#pragma once

#include <cassie_irl/BridgeStats.h>
#include <cassie_irl/CassieState.h>
#include <cassie_irl/PDTarget.h>
#include <cassie_irl/ResetEpisode.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <visualization_msgs/Marker.h>

#include <string>

#include "cassie_irl/sim/cassie_sim.h"

namespace cassie_irl::graph {

constexpr const char* kWorldFrame = "world";
constexpr const char* kPelvisFrame = "pelvis";
constexpr std::array<const char*, model::kNumLegs> kFootContactFrames = {"left_foot_contact",
                                                                        "right_foot_contact"};

// episode bookkeeping the core snapshot does not carry
struct StateMeta {
  ::ros::Time stamp;
  std::uint64_t episode = 0;
  std::uint64_t step = 0;  // overrides snapshot.step (realtime mode counts its own)
  bool done = false;
  std::uint8_t done_reason = CassieState::DONE_NONE;
  std::string done_message;
};

// ---- CassieState <-> SensorSnapshot
// fills msg (resizing its arrays once; no allocation when called again on the same msg)
void createStateMsg(const sim::SensorSnapshot& s, const StateMeta& meta, CassieState& msg);
// false (with *error saying which field) when an array has the wrong size or a value is not
// finite; s.step and s.time are taken from msg.step and msg.episode_time
bool readStateMsg(const CassieState& msg, sim::SensorSnapshot& s, std::string* error);

// ---- PDTarget <-> MotorCommand
void createPdTargetMsg(const sim::MotorCommand& t, const std_msgs::Header& answers,
                       std::uint64_t episode, std::uint64_t step, std::uint8_t mode,
                       PDTarget& msg);
// false (with *error naming the field and motor) on a wrong size, non-finite value, negative gain
// or a mode other than MODE_CONTROL / MODE_DAMPING; the bounds of the values are
// sim::checkMotorCommand's (sim/motor_command_limits.h)
bool readPdTargetMsg(const PDTarget& msg, sim::MotorCommand& t, std::string* error);

// ---- ResetEpisode request -> ResetOptions
// false (with *error naming the field, the value and the valid range) on an unknown terrain, a
// placement off the terrain map (|x| <= half_x, |y| <= half_y, m: the heightfield's half extents,
// flat ground included), a yaw that is not finite or beyond +-2 pi, or a gantry value other than
// GANTRY_DEFAULT / GANTRY_HOLD / GANTRY_FREE
bool readResetEpisodeRequest(const ResetEpisode::Request& req, double half_x, double half_y,
                             sim::ResetOptions& options, std::string* error);

// ---- standard messages for the ecosystem (from a state message, so a bag or a hardware
// driver's stream gives the same)
void createJointStateMsg(const CassieState& state, sensor_msgs::JointState& msg);
void createImuMsg(const CassieState& state, sensor_msgs::Imu& msg);
void createOdometryMsg(const CassieState& state, nav_msgs::Odometry& msg);
void createFootWrenchMsg(const CassieState& state, std::size_t leg, geometry_msgs::WrenchStamped& msg);
// world -> pelvis, and world -> <leg>_foot_contact (world-aligned, at the foot point)
void createPelvisTransform(const CassieState& state, geometry_msgs::TransformStamped& msg);
void createFootContactTransform(const CassieState& state, std::size_t leg,
                                geometry_msgs::TransformStamped& msg);
void createComMarker(const CassieState& state, visualization_msgs::Marker& msg);
// the terrain as a triangle mesh in world (every stride-th grid point); flat: a 20 m square
void createTerrainMarker(const sim::Heightfield& field, bool flat, int stride,
                         const ::ros::Time& stamp, visualization_msgs::Marker& msg);

}  // namespace cassie_irl::graph
