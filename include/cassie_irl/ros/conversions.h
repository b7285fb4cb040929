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
#include <cassie_irl/FeatureAttribution.h>
#include <cassie_irl/NetworkWeights.h>
#include <cassie_irl/PDTarget.h>
#include <cassie_irl/ResetEpisode.h>
#include <cassie_irl/RewardTerms.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <visualization_msgs/Marker.h>

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "cassie_irl/env/imitation.h"
#include "cassie_irl/env/rewards.h"
#include "cassie_irl/hw/robot_interface.h"
#include "cassie_irl/sim/cassie_sim.h"

// the analysis types FeatureAttribution carries (analysis/; only their declarations here)
namespace cassie_irl::analysis {
struct Attributions;
struct Decomposition;
class FeatureSet;
struct GaitEvent;
}  // namespace cassie_irl::analysis

namespace cassie_irl::graph {

constexpr const char* kWorldFrame = "world";
constexpr const char* kPelvisFrame = "pelvis";
constexpr std::array<const char*, model::kNumLegs> kFootContactFrames = {"left_foot_contact", "right_foot_contact"};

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
void createPdTargetMsg(const sim::MotorCommand& t, const std_msgs::Header& answers, std::uint64_t episode,
                       std::uint64_t step, std::uint8_t mode, PDTarget& msg);
// false (with *error naming the field and motor) on a wrong size, non-finite value, negative gain
// or a mode other than MODE_CONTROL / MODE_DAMPING; the bounds of the values are
// sim::checkMotorCommand's (sim/motor_command_limits.h)
bool readPdTargetMsg(const PDTarget& msg, sim::MotorCommand& t, std::string* error);

// ---- ResetEpisode request -> ResetOptions
// false (with *error naming the field, the value and the valid range) on an unknown terrain, a
// placement off the terrain map (|x| <= half_x, |y| <= half_y, m: the heightfield's half extents,
// flat ground included), a yaw that is not finite or beyond +-2 pi, or a gantry value other than
// GANTRY_DEFAULT / GANTRY_HOLD / GANTRY_FREE
bool readResetEpisodeRequest(const ResetEpisode::Request& req, double half_x, double half_y, sim::ResetOptions& options,
                             std::string* error);

// ---- ResetEpisode request <- ResetOptions (the inverse of readResetEpisodeRequest): an unset
// terrain is "", an unset seed -1, an unset gantry GANTRY_DEFAULT
void createResetEpisodeRequest(const sim::ResetOptions& options, ResetEpisode::Request& req);
// ---- ResetEpisode response
void createResetEpisodeResponse(bool success, const std::string& message, std::uint64_t episode,
                                ResetEpisode::Response& res);

// ---- RewardTerms <-> the rewards of one step k (state k, the target answering it, state k + 1)
struct StepRewards {
  ::ros::Time stamp;  // of state k + 1
  std::uint64_t episode = 0;
  std::uint64_t step = 0;            // k
  std::uint32_t reward_version = 0;  // of the r_theta weights (0: the file given at start, or none)
  double r_theta = std::numeric_limits<double>::quiet_NaN();  // NaN while no reward is loaded
  env::ImitationTerms imitation;                              // r_I of state k + 1 and its three terms
  env::RewardBreakdown terms;                                 // the env config's reward_terms: hand, regulariser, total
};
void createRewardTermsMsg(const StepRewards& r, RewardTerms& msg);
// the message's fields back (terms.imitation and terms.learned from r_imitation and r_theta;
// the regulariser's parts are not in the message)
void readRewardTermsMsg(const RewardTerms& msg, StepRewards& r);

// ---- NetworkWeights <- a trainer's published network (kind "reward" | "policy", the
// cassie_irl_mlp_v1 text)
void createNetworkWeightsMsg(const std::string& kind, std::uint32_t version, std::uint64_t trained_steps,
                             const std::string& yaml, const ::ros::Time& stamp, NetworkWeights& msg);

// ---- FeatureAttribution <- one step's attribution (analysis/)
// the fields constant over a run: the frame, the reward and model sources, the method, and the
// feature and group layout of the feature set
void createFeatureAttributionLayout(const analysis::FeatureSet& features, const std::string& reward_source,
                                    std::uint32_t reward_version, const std::string& vdn_source,
                                    const std::string& attribution_method, FeatureAttribution& msg);
struct AttributionStep {
  ::ros::Time stamp;  // of state k + 1
  std::uint64_t episode = 0, step = 0;
  double r_theta = std::numeric_limits<double>::quiet_NaN();
  double compute_seconds = 0.0;
  std::array<bool, model::kNumLegs> contact{};  // the gait detector's contact state after the step
};
// one step's fields over msg (a copy of the layout): x the feature vector, a and d of that one
// sample, events the gait events confirmed at this step (the last one of a leg wins)
void createFeatureAttributionMsg(const AttributionStep& s, const std::vector<double>& x,
                                 const analysis::Attributions& a, const analysis::Decomposition& d,
                                 const std::vector<analysis::GaitEvent>& events, FeatureAttribution& msg);

// ---- BridgeStats and /diagnostics <- the robot side's figures of one window
struct RobotSideFigures {
  ::ros::Time stamp;
  std::string mode;         // lockstep | realtime | hardware
  std::string robot;        // RobotInterface::describe() ("" without a robot)
  std::string status_name;  // the diagnostic status' name ("<node namespace>: robot")
  std::uint64_t episode = 0;
  // counts since the start
  std::uint64_t control_steps = 0, missed_steps = 0, stale_targets = 0, watchdog_trips = 0, states_unanswered = 0,
                rejected_targets = 0, foreign_targets = 0, physics_steps = 0, robot_silent = 0, faulty_readings = 0,
                motors_disabled_ticks = 0;
  // the window: its length, the control periods and PD ticks in it, the samples of its figures (us)
  double window_s = 0.0;
  std::uint64_t window_controls = 0, window_physics = 0;
  std::vector<double> tick_us, work_us, round_trip_us;
  double tick_late_max_us = 0.0;
  hw::RobotInterface::LinkFigures link;
  // the state now: the robot silent, its motors enabled, the damping command applied
  bool silent = false, motors_enabled = true, damping = false;
  std::vector<std::pair<std::string, std::string>> robot_values;  // RobotInterface::diagnostics
};
// rates per second of the window, the tick period's std, medians and 99th percentiles
void createBridgeStatsMsg(const RobotSideFigures& f, BridgeStats& msg);
// one status: ERROR when silent or the motors are disabled, WARN on damping, else OK; the main
// figures of stats (createBridgeStatsMsg of f) and the robot's own values
void createDiagnosticsMsg(const RobotSideFigures& f, const BridgeStats& stats, diagnostic_msgs::DiagnosticArray& msg);

// ---- standard messages for the ecosystem (from a state message, so a bag or a hardware
// driver's stream gives the same)
void createJointStateMsg(const CassieState& state, sensor_msgs::JointState& msg);
void createImuMsg(const CassieState& state, sensor_msgs::Imu& msg);
void createOdometryMsg(const CassieState& state, nav_msgs::Odometry& msg);
void createFootWrenchMsg(const CassieState& state, std::size_t leg, geometry_msgs::WrenchStamped& msg);
// world -> pelvis, and world -> <leg>_foot_contact (world-aligned, at the foot point)
void createPelvisTransform(const CassieState& state, geometry_msgs::TransformStamped& msg);
void createFootContactTransform(const CassieState& state, std::size_t leg, geometry_msgs::TransformStamped& msg);
void createComMarker(const CassieState& state, visualization_msgs::Marker& msg);
// the terrain as a triangle mesh in world (every stride-th grid point); flat: a 20 m square
void createTerrainMarker(const sim::Heightfield& field, bool flat, int stride, const ::ros::Time& stamp,
                         visualization_msgs::Marker& msg);

}  // namespace cassie_irl::graph
