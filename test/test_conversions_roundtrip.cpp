// Every conversion of ros/conversions.h, one by one: a core value through create...Msg and back
// through read...Msg gives the same value (where both exist), and each field of a created message
// is the one its source names (no roscore; every value distinct, so a swapped field shows).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "cassie_irl/analysis/features.h"
#include "cassie_irl/analysis/gait_events.h"
#include "cassie_irl/analysis/integrated_gradients.h"
#include "cassie_irl/analysis/value_decomposition.h"
#include "cassie_irl/ros/conversions.h"

using namespace cassie_irl;
using namespace cassie_irl::graph;

namespace {

// a distinct value for each call
struct Values {
  double next() { return v += 0.125; }
  double v = 0.0;
};

sim::SensorSnapshot someSnapshot() {
  Values n;
  sim::SensorSnapshot s;
  s.step = 17;
  s.time = 0.51;
  for (double& x : s.q) x = n.next();
  for (double& x : s.qd) x = n.next();
  for (double& x : s.motor_torque) x = n.next();
  s.imu_orientation = {0.5, 0.5, -0.5, 0.5};
  for (double& x : s.imu_gyro) x = n.next();
  for (double& x : s.imu_accelerometer) x = n.next();
  for (double& x : s.pelvis_position) x = n.next();
  s.pelvis_orientation = {std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)};  // 90 degrees about z
  for (double& x : s.pelvis_linear_velocity) x = n.next();
  for (double& x : s.pelvis_angular_velocity) x = n.next();
  for (auto& w : s.foot_wrench) {
    for (double& x : w) x = n.next();
  }
  for (auto& p : s.foot_position) {
    for (double& x : p) x = n.next();
  }
  for (double& x : s.foot_touch) x = n.next();
  for (double& x : s.com_position) x = n.next();
  for (double& x : s.com_velocity) x = n.next();
  for (double& x : s.angular_momentum) x = n.next();
  s.on_gantry = true;
  return s;
}

StateMeta someMeta() {
  StateMeta m;
  m.stamp = ::ros::Time(12.25);
  m.episode = 3;
  m.step = 17;
  m.done = true;
  m.done_reason = CassieState::DONE_FELL;
  m.done_message = "pelvis below 0.4 m";
  return m;
}

CassieState someStateMsg() {
  CassieState msg;
  createStateMsg(someSnapshot(), someMeta(), msg);
  return msg;
}

void expectSameSnapshot(const sim::SensorSnapshot& a, const sim::SensorSnapshot& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.qd, b.qd);
  EXPECT_EQ(a.motor_torque, b.motor_torque);
  EXPECT_EQ(a.imu_orientation, b.imu_orientation);
  EXPECT_EQ(a.imu_gyro, b.imu_gyro);
  EXPECT_EQ(a.imu_accelerometer, b.imu_accelerometer);
  EXPECT_EQ(a.pelvis_position, b.pelvis_position);
  EXPECT_EQ(a.pelvis_orientation, b.pelvis_orientation);
  EXPECT_EQ(a.pelvis_linear_velocity, b.pelvis_linear_velocity);
  EXPECT_EQ(a.pelvis_angular_velocity, b.pelvis_angular_velocity);
  EXPECT_EQ(a.foot_wrench, b.foot_wrench);
  EXPECT_EQ(a.foot_position, b.foot_position);
  EXPECT_EQ(a.foot_touch, b.foot_touch);
  EXPECT_EQ(a.com_position, b.com_position);
  EXPECT_EQ(a.com_velocity, b.com_velocity);
  EXPECT_EQ(a.angular_momentum, b.angular_momentum);
  EXPECT_EQ(a.on_gantry, b.on_gantry);
}

}  // namespace

// ---- CassieState <-> SensorSnapshot

TEST(Conversions, StateRoundTripsBitIdenticalWithItsMeta) {
  const sim::SensorSnapshot s = someSnapshot();
  const StateMeta meta = someMeta();
  CassieState msg;
  createStateMsg(s, meta, msg);
  EXPECT_EQ(msg.header.stamp, meta.stamp);
  EXPECT_EQ(msg.header.frame_id, kWorldFrame);
  EXPECT_EQ(msg.episode, meta.episode);
  EXPECT_EQ(msg.step, meta.step);
  EXPECT_EQ(msg.done, meta.done);
  EXPECT_EQ(msg.done_reason, meta.done_reason);
  EXPECT_EQ(msg.done_message, meta.done_message);
  sim::SensorSnapshot back;
  std::string error;
  ASSERT_TRUE(readStateMsg(msg, back, &error)) << error;
  expectSameSnapshot(s, back);
  // again on the same message: the arrays keep their sizes
  createStateMsg(s, meta, msg);
  EXPECT_EQ(msg.joint_position.size(), model::kNumJoints);
  EXPECT_EQ(msg.foot_wrench.size(), model::kNumLegs);
}

TEST(Conversions, ReadingAStateRefusesWrongSizesAndNonFiniteValuesByField) {
  std::string error;
  sim::SensorSnapshot s;
  CassieState m = someStateMsg();
  m.joint_position.pop_back();
  EXPECT_FALSE(readStateMsg(m, s, &error));
  EXPECT_NE(error.find("joint_position"), std::string::npos) << error;
  m = someStateMsg();
  m.foot_wrench.resize(1);
  EXPECT_FALSE(readStateMsg(m, s, &error));
  EXPECT_NE(error.find("foot_wrench"), std::string::npos) << error;
  m = someStateMsg();
  m.pelvis_pose.position.z = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(readStateMsg(m, s, &error));
  EXPECT_NE(error.find("pelvis"), std::string::npos) << error;
}

// ---- PDTarget <-> MotorCommand

TEST(Conversions, PdTargetRoundTripsAndAnswersTheStateItNames) {
  Values n;
  sim::MotorCommand t;
  for (double& x : t.q) x = n.next();
  for (double& x : t.qd) x = n.next();
  for (double& x : t.kp) x = n.next();
  for (double& x : t.kd) x = n.next();
  for (double& x : t.tau_ff) x = n.next();
  std_msgs::Header answers;
  answers.stamp = ::ros::Time(4.5);
  answers.frame_id = kWorldFrame;
  PDTarget msg;
  createPdTargetMsg(t, answers, 2, 9, PDTarget::MODE_DAMPING, msg);
  EXPECT_EQ(msg.header.stamp, answers.stamp);
  EXPECT_EQ(msg.header.frame_id, "");
  EXPECT_EQ(msg.episode, 2u);
  EXPECT_EQ(msg.step, 9u);
  EXPECT_EQ(msg.mode, PDTarget::MODE_DAMPING);
  sim::MotorCommand back;
  std::string error;
  ASSERT_TRUE(readPdTargetMsg(msg, back, &error)) << error;
  EXPECT_EQ(back.q, t.q);
  EXPECT_EQ(back.qd, t.qd);
  EXPECT_EQ(back.kp, t.kp);
  EXPECT_EQ(back.kd, t.kd);
  EXPECT_EQ(back.tau_ff, t.tau_ff);

  PDTarget bad = msg;
  bad.kd[3] = -1.0;
  EXPECT_FALSE(readPdTargetMsg(bad, back, &error));
  EXPECT_NE(error.find("negative gain"), std::string::npos) << error;
  bad = msg;
  bad.mode = 7;
  EXPECT_FALSE(readPdTargetMsg(bad, back, &error));
  EXPECT_NE(error.find("mode"), std::string::npos) << error;
}

// ---- ResetEpisode

TEST(Conversions, ResetOptionsRoundTripThroughTheRequest) {
  sim::ResetOptions o;
  o.terrain = "gravel";
  o.terrain_seed = 42;
  o.x = 1.5;
  o.y = -2.25;
  o.yaw = 0.75;
  o.on_gantry = true;
  for (const std::optional<bool> gantry :
       {std::optional<bool>(true), std::optional<bool>(false), std::optional<bool>()}) {
    o.on_gantry = gantry;
    ResetEpisode::Request req;
    createResetEpisodeRequest(o, req);
    EXPECT_EQ(req.terrain, "gravel");
    EXPECT_EQ(req.seed, 42);
    EXPECT_EQ(req.x, 1.5);
    EXPECT_EQ(req.y, -2.25);
    EXPECT_EQ(req.yaw, 0.75);
    EXPECT_EQ(req.gantry, !gantry
                              ? ResetEpisode::Request::GANTRY_DEFAULT
                              : (*gantry ? ResetEpisode::Request::GANTRY_HOLD : ResetEpisode::Request::GANTRY_FREE));
    sim::ResetOptions back;
    std::string error;
    ASSERT_TRUE(readResetEpisodeRequest(req, 10.0, 10.0, back, &error)) << error;
    EXPECT_EQ(back.terrain, o.terrain);
    EXPECT_EQ(back.terrain_seed, o.terrain_seed);
    EXPECT_EQ(back.x, o.x);
    EXPECT_EQ(back.y, o.y);
    EXPECT_EQ(back.yaw, o.yaw);
    EXPECT_EQ(back.on_gantry, o.on_gantry);
  }
  // nothing set: keep the terrain ("") and its seed (-1), as configured
  ResetEpisode::Request req;
  createResetEpisodeRequest(sim::ResetOptions{}, req);
  EXPECT_EQ(req.terrain, "");
  EXPECT_EQ(req.seed, -1);
  EXPECT_EQ(req.gantry, ResetEpisode::Request::GANTRY_DEFAULT);
  sim::ResetOptions back;
  std::string error;
  ASSERT_TRUE(readResetEpisodeRequest(req, 10.0, 10.0, back, &error)) << error;
  EXPECT_FALSE(back.terrain);
  EXPECT_FALSE(back.terrain_seed);
  EXPECT_FALSE(back.on_gantry);
}

TEST(Conversions, ReadingAResetRequestRefusesPlacementsOffTheMapByField) {
  ResetEpisode::Request req;
  sim::ResetOptions o;
  std::string error;
  req.x = 11.0;
  EXPECT_FALSE(readResetEpisodeRequest(req, 10.0, 10.0, o, &error));
  EXPECT_NE(error.find("x = 11"), std::string::npos) << error;
  req.x = 0.0;
  req.terrain = "lava";
  EXPECT_FALSE(readResetEpisodeRequest(req, 10.0, 10.0, o, &error));
  EXPECT_NE(error.find("terrain"), std::string::npos) << error;
  req.terrain = "";
  req.gantry = 9;
  EXPECT_FALSE(readResetEpisodeRequest(req, 10.0, 10.0, o, &error));
  EXPECT_NE(error.find("gantry"), std::string::npos) << error;
}

TEST(Conversions, ResetResponseCarriesTheOutcome) {
  ResetEpisode::Response res;
  createResetEpisodeResponse(true, "episode 4 on flat", 4, res);
  EXPECT_TRUE(res.success);
  EXPECT_EQ(res.message, "episode 4 on flat");
  EXPECT_EQ(res.episode, 4u);
  createResetEpisodeResponse(false, "refused", 0, res);
  EXPECT_FALSE(res.success);
  EXPECT_EQ(res.message, "refused");
  EXPECT_EQ(res.episode, 0u);
}

// ---- RewardTerms

TEST(Conversions, RewardTermsRoundTripFieldByField) {
  StepRewards r;
  r.stamp = ::ros::Time(7.5);
  r.episode = 5;
  r.step = 11;
  r.reward_version = 3;
  r.r_theta = -0.375;
  r.imitation.joint = 0.25;
  r.imitation.com = 0.125;
  r.imitation.orient = 0.0625;
  r.imitation.total = 0.4375;
  r.terms.imitation = r.imitation.total;
  r.terms.learned = r.r_theta;
  r.terms.hand = 1.5;
  r.terms.regulariser = -0.5;
  r.terms.total = 0.875;
  RewardTerms msg;
  createRewardTermsMsg(r, msg);
  EXPECT_EQ(msg.header.stamp, r.stamp);
  EXPECT_EQ(msg.header.frame_id, kWorldFrame);
  EXPECT_EQ(msg.episode, 5u);
  EXPECT_EQ(msg.step, 11u);
  EXPECT_EQ(msg.reward_version, 3u);
  EXPECT_EQ(msg.r_theta, -0.375);
  EXPECT_EQ(msg.r_imitation, 0.4375);
  EXPECT_EQ(msg.r_imitation_joint, 0.25);
  EXPECT_EQ(msg.r_imitation_com, 0.125);
  EXPECT_EQ(msg.r_imitation_orient, 0.0625);
  EXPECT_EQ(msg.r_hand, 1.5);
  EXPECT_EQ(msg.r_regulariser, -0.5);
  EXPECT_EQ(msg.r_total, 0.875);
  StepRewards back;
  readRewardTermsMsg(msg, back);
  EXPECT_EQ(back.stamp, r.stamp);
  EXPECT_EQ(back.episode, r.episode);
  EXPECT_EQ(back.step, r.step);
  EXPECT_EQ(back.reward_version, r.reward_version);
  EXPECT_EQ(back.r_theta, r.r_theta);
  EXPECT_EQ(back.imitation.total, r.imitation.total);
  EXPECT_EQ(back.imitation.joint, r.imitation.joint);
  EXPECT_EQ(back.imitation.com, r.imitation.com);
  EXPECT_EQ(back.imitation.orient, r.imitation.orient);
  EXPECT_EQ(back.terms.imitation, r.terms.imitation);
  EXPECT_EQ(back.terms.learned, r.terms.learned);
  EXPECT_EQ(back.terms.hand, r.terms.hand);
  EXPECT_EQ(back.terms.regulariser, r.terms.regulariser);
  EXPECT_EQ(back.terms.total, r.terms.total);
  // without a reward: NaN through and through
  StepRewards none;
  createRewardTermsMsg(none, msg);
  EXPECT_TRUE(std::isnan(msg.r_theta));
  EXPECT_EQ(msg.reward_version, 0u);
}

// ---- NetworkWeights

TEST(Conversions, NetworkWeightsCarryKindVersionStepsAndText) {
  NetworkWeights msg;
  createNetworkWeightsMsg("reward", 6, 440000, "format: cassie_irl_mlp_v1\n", ::ros::Time(3.0), msg);
  EXPECT_EQ(msg.header.stamp, ::ros::Time(3.0));
  EXPECT_EQ(msg.kind, "reward");
  EXPECT_EQ(msg.version, 6u);
  EXPECT_EQ(msg.trained_steps, 440000u);
  EXPECT_EQ(msg.yaml, "format: cassie_irl_mlp_v1\n");
}

// ---- FeatureAttribution

TEST(Conversions, FeatureAttributionLayoutIsTheFeatureSetsAndTheSources) {
  const analysis::FeatureSet features;
  FeatureAttribution msg;
  createFeatureAttributionLayout(features, "reward.yaml", 4, "vdn.pt",
                                 "integrated_gradients gausslegendre 50 steps, zero baseline", msg);
  EXPECT_EQ(msg.header.frame_id, kWorldFrame);
  EXPECT_EQ(msg.reward_source, "reward.yaml");
  EXPECT_EQ(msg.reward_version, 4u);
  EXPECT_EQ(msg.vdn_source, "vdn.pt");
  EXPECT_EQ(msg.attribution_method, "integrated_gradients gausslegendre 50 steps, zero baseline");
  EXPECT_EQ(msg.feature_names, features.dimensionNames());
  EXPECT_EQ(msg.feature_units, features.dimensionUnits());
  ASSERT_EQ(msg.group_names.size(), features.groups().size());
  ASSERT_EQ(msg.group_offset.size(), features.groups().size());
  ASSERT_EQ(msg.group_dim.size(), features.groups().size());
  for (std::size_t g = 0; g < features.groups().size(); ++g) {
    EXPECT_EQ(msg.group_names[g], features.groups()[g].name);
    EXPECT_EQ(msg.group_offset[g], static_cast<std::uint32_t>(features.groups()[g].offset));
    EXPECT_EQ(msg.group_dim[g], static_cast<std::uint32_t>(features.groups()[g].dim));
  }
  // again on the same message: the layout is replaced, not appended to
  createFeatureAttributionLayout(features, "", 0, "vdn.pt", "m", msg);
  EXPECT_EQ(msg.group_names.size(), features.groups().size());
}

TEST(Conversions, FeatureAttributionStepKeepsTheLayoutAndFillsEveryStepField) {
  const analysis::FeatureSet features;
  FeatureAttribution layout;
  createFeatureAttributionLayout(features, "reward.yaml", 4, "vdn.pt", "method", layout);
  const std::size_t d = features.dim(), g = features.groups().size();
  Values n;
  std::vector<double> x(d);
  for (double& v : x) v = n.next();
  analysis::Attributions a;
  a.samples = 1;
  a.dim = static_cast<int>(d);
  a.groups = static_cast<int>(g);
  a.features.resize(d);
  for (double& v : a.features) v = n.next();
  a.group.resize(g);
  for (double& v : a.group) v = n.next();
  a.output = {n.next()};
  a.baseline_output = {n.next()};
  a.delta = {n.next()};
  analysis::Decomposition dec;
  dec.utilities.resize(g);
  for (double& v : dec.utilities) v = n.next();
  dec.mixer_weights.resize(g);
  for (double& v : dec.mixer_weights) v = n.next();
  dec.output = {a.output[0]};
  AttributionStep s;
  s.stamp = ::ros::Time(9.0);
  s.episode = 2;
  s.step = 30;
  s.r_theta = 0.3125;
  s.compute_seconds = 0.002;
  s.contact = {true, false};
  // a touchdown of the left foot and a lift-off of the right one, confirmed at this step
  analysis::GaitEvent left, right;
  left.leg = 0;
  left.type = analysis::GaitEventType::kTouchdown;
  right.leg = 1;
  right.type = analysis::GaitEventType::kLiftoff;

  for (const bool with_events : {true, false}) {
    FeatureAttribution msg = layout;
    createFeatureAttributionMsg(
        s, x, a, dec, with_events ? std::vector<analysis::GaitEvent>{left, right} : std::vector<analysis::GaitEvent>{},
        msg);
    EXPECT_EQ(msg.header.stamp, s.stamp);
    EXPECT_EQ(msg.header.frame_id, kWorldFrame);
    EXPECT_EQ(msg.episode, 2u);
    EXPECT_EQ(msg.step, 30u);
    EXPECT_EQ(msg.reward_source, "reward.yaml");
    EXPECT_EQ(msg.reward_version, 4u);
    EXPECT_EQ(msg.vdn_source, "vdn.pt");
    EXPECT_EQ(msg.attribution_method, "method");
    EXPECT_EQ(msg.feature_names, layout.feature_names);
    EXPECT_EQ(msg.group_dim, layout.group_dim);
    EXPECT_EQ(msg.r_theta, s.r_theta);
    EXPECT_EQ(msg.vdn_output, a.output[0]);
    EXPECT_EQ(msg.baseline_output, a.baseline_output[0]);
    EXPECT_EQ(msg.delta, a.delta[0]);
    EXPECT_EQ(msg.compute_seconds, s.compute_seconds);
    EXPECT_EQ(msg.feature_values, x);
    EXPECT_EQ(msg.attributions, a.features);
    EXPECT_EQ(msg.group_attributions, a.group);
    EXPECT_EQ(msg.group_utilities, dec.utilities);
    EXPECT_EQ(msg.group_mixer_weights, dec.mixer_weights);
    EXPECT_TRUE(msg.left_contact);
    EXPECT_FALSE(msg.right_contact);
    EXPECT_EQ(msg.left_event, with_events ? FeatureAttribution::EVENT_TOUCHDOWN : FeatureAttribution::EVENT_NONE);
    EXPECT_EQ(msg.right_event, with_events ? FeatureAttribution::EVENT_LIFTOFF : FeatureAttribution::EVENT_NONE);
  }
}

// ---- BridgeStats and /diagnostics

TEST(Conversions, BridgeStatsAreTheWindowsRatesAndPercentilesAndTheCounts) {
  RobotSideFigures f;
  f.stamp = ::ros::Time(100.0);
  f.mode = "realtime";
  f.robot = "CassieSim urdf/scene.xml";
  f.episode = 3;
  f.control_steps = 1000;
  f.missed_steps = 1;
  f.stale_targets = 2;
  f.watchdog_trips = 3;
  f.states_unanswered = 12;
  f.rejected_targets = 4;
  f.foreign_targets = 5;
  f.physics_steps = 60000;
  f.robot_silent = 6;
  f.faulty_readings = 7;
  f.motors_disabled_ticks = 8;
  f.window_s = 2.0;
  f.window_controls = 66;
  f.window_physics = 4000;
  f.tick_us = {500.0, 502.0, 498.0};  // std 2
  f.work_us = {10.0, 30.0, 20.0, 40.0, 50.0};
  f.round_trip_us = {300.0, 100.0, 200.0};
  f.tick_late_max_us = 12.5;
  f.link.packets_in = 9;
  f.link.packets_out = 10;
  f.link.packets_dropped = 11;
  f.link.round_trip_us = {800.0, 600.0, 700.0};
  BridgeStats msg;
  createBridgeStatsMsg(f, msg);
  EXPECT_EQ(msg.header.stamp, f.stamp);
  EXPECT_EQ(msg.mode, "realtime");
  EXPECT_EQ(msg.robot, f.robot);
  EXPECT_EQ(msg.episode, 3u);
  EXPECT_EQ(msg.control_steps, 1000u);
  EXPECT_EQ(msg.missed_steps, 1u);
  EXPECT_EQ(msg.stale_targets, 2u);
  EXPECT_EQ(msg.watchdog_trips, 3u);
  EXPECT_EQ(msg.states_unanswered, 12u);
  EXPECT_EQ(msg.rejected_targets, 4u);
  EXPECT_EQ(msg.foreign_targets, 5u);
  EXPECT_EQ(msg.physics_steps, 60000u);
  EXPECT_EQ(msg.robot_silent, 6u);
  EXPECT_EQ(msg.faulty_readings, 7u);
  EXPECT_EQ(msg.motors_disabled_ticks, 8u);
  EXPECT_EQ(msg.window_s, 2.0);
  EXPECT_EQ(msg.control_rate_hz, 33.0);
  EXPECT_EQ(msg.physics_rate_hz, 2000.0);
  EXPECT_DOUBLE_EQ(msg.tick_jitter_us, 2.0);
  EXPECT_EQ(msg.tick_late_max_us, 12.5);
  EXPECT_EQ(msg.tick_work_p99_us, 50.0);
  EXPECT_EQ(msg.tick_work_max_us, 50.0);
  EXPECT_EQ(msg.round_trip_median_us, 200.0);
  EXPECT_EQ(msg.round_trip_p99_us, 300.0);
  EXPECT_EQ(msg.round_trip_samples, 3u);
  EXPECT_EQ(msg.link_packets_in, 9u);
  EXPECT_EQ(msg.link_packets_out, 10u);
  EXPECT_EQ(msg.link_packets_dropped, 11u);
  EXPECT_EQ(msg.link_round_trip_median_us, 700.0);
  EXPECT_EQ(msg.link_round_trip_p99_us, 800.0);

  // an empty window: zeros, not a division by zero
  RobotSideFigures empty;
  createBridgeStatsMsg(empty, msg);
  EXPECT_EQ(msg.control_rate_hz, 0.0);
  EXPECT_EQ(msg.tick_jitter_us, 0.0);
  EXPECT_EQ(msg.tick_work_max_us, 0.0);
  EXPECT_EQ(msg.round_trip_median_us, 0.0);
  EXPECT_EQ(msg.round_trip_samples, 0u);
}

TEST(Conversions, DiagnosticsSayWhatIsWrongFirstAndCarryTheFigures) {
  RobotSideFigures f;
  f.stamp = ::ros::Time(5.0);
  f.mode = "hardware";
  f.robot = "Cassie at 10.10.10.3:25000";
  f.status_name = "/cassie/cassie_udp_driver: robot";
  f.window_s = 1.0;
  f.window_controls = 33;
  f.watchdog_trips = 2;
  f.states_unanswered = 1;
  f.robot_values = {{"estimator", "ok"}, {"battery_v", "48.5"}};
  BridgeStats stats;
  createBridgeStatsMsg(f, stats);

  struct Case {
    bool silent, enabled, damping;
    std::uint8_t level;
    std::string message;
  };
  for (const Case& c :
       {Case{true, false, true, diagnostic_msgs::DiagnosticStatus::ERROR, "the robot is silent: no torque sent"},
        Case{false, false, true, diagnostic_msgs::DiagnosticStatus::ERROR,
             "motors disabled (radio SA switch / STO): zero torque"},
        Case{false, true, true, diagnostic_msgs::DiagnosticStatus::WARN, "no valid PD target: damping"},
        Case{false, true, false, diagnostic_msgs::DiagnosticStatus::OK, "hardware"}}) {
    f.silent = c.silent;
    f.motors_enabled = c.enabled;
    f.damping = c.damping;
    diagnostic_msgs::DiagnosticArray msg;
    createDiagnosticsMsg(f, stats, msg);
    EXPECT_EQ(msg.header.stamp, stats.header.stamp);
    ASSERT_EQ(msg.status.size(), 1u);
    const diagnostic_msgs::DiagnosticStatus& st = msg.status[0];
    EXPECT_EQ(st.name, f.status_name);
    EXPECT_EQ(st.hardware_id, f.robot);
    EXPECT_EQ(st.level, c.level) << c.message;
    EXPECT_EQ(st.message, c.message);
    const std::vector<std::pair<std::string, std::string>> want = {
        {"control_rate_hz", "33"}, {"physics_rate_hz", "0"},       {"tick_jitter_us", "0"},
        {"tick_work_p99_us", "0"}, {"watchdog_trips", "2"},        {"states_unanswered", "1"},
        {"rejected_targets", "0"}, {"foreign_targets", "0"},       {"robot_silent", "0"},
        {"faulty_readings", "0"},  {"motors_disabled_ticks", "0"}, {"estimator", "ok"},
        {"battery_v", "48.5"}};
    ASSERT_EQ(st.values.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) {
      EXPECT_EQ(st.values[i].key, want[i].first);
      EXPECT_EQ(st.values[i].value, want[i].second) << want[i].first;
    }
  }
  // without a robot the hardware id is the mode
  f.robot.clear();
  diagnostic_msgs::DiagnosticArray msg;
  createDiagnosticsMsg(f, stats, msg);
  EXPECT_EQ(msg.status[0].hardware_id, "hardware");
}

// ---- standard messages, from a state message

TEST(Conversions, JointStateNamesEveryJointAndPutsMotorTorqueOnItsJoint) {
  const CassieState state = someStateMsg();
  sensor_msgs::JointState msg;
  createJointStateMsg(state, msg);
  EXPECT_EQ(msg.header.stamp, state.header.stamp);
  ASSERT_EQ(msg.name.size(), model::kNumJoints);
  for (std::size_t j = 0; j < model::kNumJoints; ++j) EXPECT_EQ(msg.name[j], model::kJointNames[j]);
  EXPECT_EQ(msg.position, state.joint_position);
  EXPECT_EQ(msg.velocity, state.joint_velocity);
  ASSERT_EQ(msg.effort.size(), model::kNumJoints);
  std::vector<double> want(model::kNumJoints, 0.0);
  for (std::size_t m = 0; m < model::kNumMotors; ++m) want[model::kMotorToJoint[m]] = state.motor_torque[m];
  EXPECT_EQ(msg.effort, want);
}

TEST(Conversions, ImuIsThePelvisFramesReading) {
  const CassieState state = someStateMsg();
  sensor_msgs::Imu msg;
  createImuMsg(state, msg);
  EXPECT_EQ(msg.header.stamp, state.header.stamp);
  EXPECT_EQ(msg.header.frame_id, kPelvisFrame);
  EXPECT_EQ(msg.orientation, state.imu_orientation);
  EXPECT_EQ(msg.angular_velocity, state.imu_angular_velocity);
  EXPECT_EQ(msg.linear_acceleration, state.imu_linear_acceleration);
  for (double c : msg.orientation_covariance) EXPECT_EQ(c, 0.0);
}

TEST(Conversions, OdometryHasTheTwistInThePelvisFrame) {
  const CassieState state = someStateMsg();
  nav_msgs::Odometry msg;
  createOdometryMsg(state, msg);
  EXPECT_EQ(msg.header.stamp, state.header.stamp);
  EXPECT_EQ(msg.header.frame_id, kWorldFrame);
  EXPECT_EQ(msg.child_frame_id, kPelvisFrame);
  EXPECT_EQ(msg.pose.pose, state.pelvis_pose);
  // the pelvis is turned 90 degrees about z: world (vx, vy, vz) is (vy, -vx, vz) in the pelvis frame
  const geometry_msgs::Vector3& v = state.pelvis_linear_velocity;
  EXPECT_NEAR(msg.twist.twist.linear.x, v.y, 1e-12);
  EXPECT_NEAR(msg.twist.twist.linear.y, -v.x, 1e-12);
  EXPECT_NEAR(msg.twist.twist.linear.z, v.z, 1e-12);
  EXPECT_EQ(msg.twist.twist.angular, state.pelvis_angular_velocity);
}

TEST(Conversions, FootWrenchesAndContactFramesArePerLeg) {
  const CassieState state = someStateMsg();
  for (std::size_t leg = 0; leg < model::kNumLegs; ++leg) {
    geometry_msgs::WrenchStamped w;
    createFootWrenchMsg(state, leg, w);
    EXPECT_EQ(w.header.stamp, state.header.stamp);
    EXPECT_EQ(w.header.frame_id, kFootContactFrames[leg]);
    EXPECT_EQ(w.wrench, state.foot_wrench[leg]);
    geometry_msgs::TransformStamped t;
    createFootContactTransform(state, leg, t);
    EXPECT_EQ(t.header.stamp, state.header.stamp);
    EXPECT_EQ(t.header.frame_id, kWorldFrame);
    EXPECT_EQ(t.child_frame_id, kFootContactFrames[leg]);
    EXPECT_EQ(t.transform.translation.x, state.foot_position[leg].x);
    EXPECT_EQ(t.transform.translation.y, state.foot_position[leg].y);
    EXPECT_EQ(t.transform.translation.z, state.foot_position[leg].z);
    EXPECT_EQ(t.transform.rotation.w, 1.0);  // world-aligned
    EXPECT_EQ(t.transform.rotation.x, 0.0);
    EXPECT_EQ(t.transform.rotation.y, 0.0);
    EXPECT_EQ(t.transform.rotation.z, 0.0);
  }
}

TEST(Conversions, PelvisTransformIsThePelvisPose) {
  const CassieState state = someStateMsg();
  geometry_msgs::TransformStamped t;
  createPelvisTransform(state, t);
  EXPECT_EQ(t.header.stamp, state.header.stamp);
  EXPECT_EQ(t.header.frame_id, kWorldFrame);
  EXPECT_EQ(t.child_frame_id, kPelvisFrame);
  EXPECT_EQ(t.transform.translation.x, state.pelvis_pose.position.x);
  EXPECT_EQ(t.transform.translation.y, state.pelvis_pose.position.y);
  EXPECT_EQ(t.transform.translation.z, state.pelvis_pose.position.z);
  EXPECT_EQ(t.transform.rotation, state.pelvis_pose.orientation);
}

TEST(Conversions, ComMarkerSitsAtTheCom) {
  const CassieState state = someStateMsg();
  visualization_msgs::Marker m;
  createComMarker(state, m);
  EXPECT_EQ(m.header.stamp, state.header.stamp);
  EXPECT_EQ(m.header.frame_id, kWorldFrame);
  EXPECT_EQ(m.ns, "com");
  EXPECT_EQ(m.type, visualization_msgs::Marker::SPHERE);
  EXPECT_EQ(m.action, visualization_msgs::Marker::ADD);
  EXPECT_EQ(m.pose.position, state.com_position);
  EXPECT_EQ(m.pose.orientation.w, 1.0);
  EXPECT_EQ(m.scale.x, 0.06);
  EXPECT_EQ(m.color.a, 1.0f);
}

TEST(Conversions, TerrainMarkerIsTheHeightfieldAsTrianglesOrAFlatSquare) {
  sim::Heightfield field;
  field.nrow = 3;
  field.ncol = 3;
  field.half_x = 2.0;
  field.half_y = 1.0;
  field.height = {0.0f, 0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f, 0.7f, 0.8f};
  visualization_msgs::Marker m;
  createTerrainMarker(field, false, 1, ::ros::Time(2.0), m);
  EXPECT_EQ(m.header.stamp, ::ros::Time(2.0));
  EXPECT_EQ(m.header.frame_id, kWorldFrame);
  EXPECT_EQ(m.ns, "terrain");
  EXPECT_EQ(m.type, visualization_msgs::Marker::TRIANGLE_LIST);
  ASSERT_EQ(m.points.size(), 4u * 6u);  // 2 x 2 cells, two triangles each
  for (const geometry_msgs::Point& p : m.points) EXPECT_NEAR(p.z, field.heightAt(p.x, p.y), 1e-6);
  EXPECT_EQ(m.points[0].x, -2.0);
  EXPECT_EQ(m.points[0].y, -1.0);
  // stride 2: one cell
  createTerrainMarker(field, false, 2, ::ros::Time(2.0), m);
  EXPECT_EQ(m.points.size(), 6u);
  // flat: the map's square at height 0
  createTerrainMarker(field, true, 1, ::ros::Time(2.0), m);
  ASSERT_EQ(m.points.size(), 6u);
  for (const geometry_msgs::Point& p : m.points) {
    EXPECT_EQ(std::abs(p.x), 2.0);
    EXPECT_EQ(std::abs(p.y), 1.0);
    EXPECT_EQ(p.z, 0.0);
  }
}
