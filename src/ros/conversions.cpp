#include "cassie_irl/ros/conversions.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cassie_irl/analysis/features.h"
#include "cassie_irl/analysis/gait_events.h"
#include "cassie_irl/analysis/integrated_gradients.h"
#include "cassie_irl/analysis/value_decomposition.h"

namespace cassie_irl::graph {
namespace {

template <typename Array>
void toVector(const Array& a, std::vector<double>& v) {
  v.resize(a.size());
  std::copy(a.begin(), a.end(), v.begin());
}

bool finite3(const geometry_msgs::Vector3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite3(const geometry_msgs::Point& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite4(const geometry_msgs::Quaternion& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

void setVec(geometry_msgs::Vector3& v, const sim::Vec3& a) {
  v.x = a[0];
  v.y = a[1];
  v.z = a[2];
}
void setPoint(geometry_msgs::Point& v, const sim::Vec3& a) {
  v.x = a[0];
  v.y = a[1];
  v.z = a[2];
}
void setQuat(geometry_msgs::Quaternion& q, const sim::Quat& a) {
  q.w = a[0];
  q.x = a[1];
  q.y = a[2];
  q.z = a[3];
}
sim::Vec3 vec(const geometry_msgs::Vector3& v) { return {v.x, v.y, v.z}; }
sim::Vec3 vec(const geometry_msgs::Point& v) { return {v.x, v.y, v.z}; }
sim::Quat quat(const geometry_msgs::Quaternion& q) { return {q.w, q.x, q.y, q.z}; }

template <std::size_t N>
bool readArray(const std::vector<double>& v, std::array<double, N>& out, const char* field, std::string* error) {
  if (v.size() != N) {
    if (error)
      *error = std::string(field) + " has " + std::to_string(v.size()) + " entries, expected " + std::to_string(N);
    return false;
  }
  for (std::size_t i = 0; i < N; ++i) {
    if (!std::isfinite(v[i])) {
      if (error) *error = std::string(field) + "[" + std::to_string(i) + "] is not finite";
      return false;
    }
    out[i] = v[i];
  }
  return true;
}

bool fail(std::string* error, const std::string& what) {
  if (error) *error = what;
  return false;
}

// rotates v by unit quaternion q (w, x, y, z) inverse: q^-1 v q
void rotateInverse(const geometry_msgs::Quaternion& q, const geometry_msgs::Vector3& v, geometry_msgs::Vector3& out) {
  // t = 2 (u x v), v' = v + w t + u x t with u = -(x, y, z)
  const double ux = -q.x, uy = -q.y, uz = -q.z, w = q.w;
  const double tx = 2 * (uy * v.z - uz * v.y), ty = 2 * (uz * v.x - ux * v.z), tz = 2 * (ux * v.y - uy * v.x);
  out.x = v.x + w * tx + (uy * tz - uz * ty);
  out.y = v.y + w * ty + (uz * tx - ux * tz);
  out.z = v.z + w * tz + (ux * ty - uy * tx);
}

}  // namespace

void createStateMsg(const sim::SensorSnapshot& s, const StateMeta& meta, CassieState& msg) {
  msg.header.stamp = meta.stamp;
  msg.header.frame_id = kWorldFrame;
  msg.episode = meta.episode;
  msg.step = meta.step;
  msg.episode_time = s.time;
  toVector(s.q, msg.joint_position);
  toVector(s.qd, msg.joint_velocity);
  toVector(s.motor_torque, msg.motor_torque);
  setQuat(msg.imu_orientation, s.imu_orientation);
  setVec(msg.imu_angular_velocity, s.imu_gyro);
  setVec(msg.imu_linear_acceleration, s.imu_accelerometer);
  setPoint(msg.pelvis_pose.position, s.pelvis_position);
  setQuat(msg.pelvis_pose.orientation, s.pelvis_orientation);
  setVec(msg.pelvis_linear_velocity, s.pelvis_linear_velocity);
  setVec(msg.pelvis_angular_velocity, s.pelvis_angular_velocity);
  msg.foot_wrench.resize(model::kNumLegs);
  msg.foot_position.resize(model::kNumLegs);
  toVector(s.foot_touch, msg.foot_touch);
  for (std::size_t l = 0; l < model::kNumLegs; ++l) {
    const auto& w = s.foot_wrench[l];
    msg.foot_wrench[l].force.x = w[0];
    msg.foot_wrench[l].force.y = w[1];
    msg.foot_wrench[l].force.z = w[2];
    msg.foot_wrench[l].torque.x = w[3];
    msg.foot_wrench[l].torque.y = w[4];
    msg.foot_wrench[l].torque.z = w[5];
    setPoint(msg.foot_position[l], s.foot_position[l]);
  }
  setPoint(msg.com_position, s.com_position);
  setVec(msg.com_velocity, s.com_velocity);
  setVec(msg.angular_momentum, s.angular_momentum);
  msg.on_gantry = s.on_gantry;
  msg.done = meta.done;
  msg.done_reason = meta.done_reason;
  msg.done_message = meta.done_message;
}

bool readStateMsg(const CassieState& msg, sim::SensorSnapshot& s, std::string* error) {
  if (!readArray(msg.joint_position, s.q, "joint_position", error)) return false;
  if (!readArray(msg.joint_velocity, s.qd, "joint_velocity", error)) return false;
  if (!readArray(msg.motor_torque, s.motor_torque, "motor_torque", error)) return false;
  if (!readArray(msg.foot_touch, s.foot_touch, "foot_touch", error)) return false;
  if (msg.foot_wrench.size() != model::kNumLegs) {
    return fail(error, "foot_wrench has " + std::to_string(msg.foot_wrench.size()) + " entries, expected 2");
  }
  if (msg.foot_position.size() != model::kNumLegs) {
    return fail(error, "foot_position has " + std::to_string(msg.foot_position.size()) + " entries, expected 2");
  }
  if (!finite4(msg.imu_orientation) || !finite3(msg.imu_angular_velocity) || !finite3(msg.imu_linear_acceleration)) {
    return fail(error, "the IMU fields hold a non-finite value");
  }
  if (!finite3(msg.pelvis_pose.position) || !finite4(msg.pelvis_pose.orientation) ||
      !finite3(msg.pelvis_linear_velocity) || !finite3(msg.pelvis_angular_velocity)) {
    return fail(error, "the pelvis pose/twist holds a non-finite value");
  }
  if (!finite3(msg.com_position) || !finite3(msg.com_velocity) || !finite3(msg.angular_momentum) ||
      !std::isfinite(msg.episode_time)) {
    return fail(error, "the CoM fields or episode_time hold a non-finite value");
  }
  for (std::size_t l = 0; l < model::kNumLegs; ++l) {
    const auto& w = msg.foot_wrench[l];
    if (!finite3(w.force) || !finite3(w.torque) || !finite3(msg.foot_position[l])) {
      return fail(error, "foot " + std::to_string(l) + " wrench/position holds a non-finite value");
    }
    s.foot_wrench[l] = {w.force.x, w.force.y, w.force.z, w.torque.x, w.torque.y, w.torque.z};
    s.foot_position[l] = vec(msg.foot_position[l]);
  }
  s.step = msg.step;
  s.time = msg.episode_time;
  s.imu_orientation = quat(msg.imu_orientation);
  s.imu_gyro = vec(msg.imu_angular_velocity);
  s.imu_accelerometer = vec(msg.imu_linear_acceleration);
  s.pelvis_position = vec(msg.pelvis_pose.position);
  s.pelvis_orientation = quat(msg.pelvis_pose.orientation);
  s.pelvis_linear_velocity = vec(msg.pelvis_linear_velocity);
  s.pelvis_angular_velocity = vec(msg.pelvis_angular_velocity);
  s.com_position = vec(msg.com_position);
  s.com_velocity = vec(msg.com_velocity);
  s.angular_momentum = vec(msg.angular_momentum);
  s.on_gantry = msg.on_gantry;
  return true;
}

void createPdTargetMsg(const sim::MotorCommand& t, const std_msgs::Header& answers, std::uint64_t episode,
                       std::uint64_t step, std::uint8_t mode, PDTarget& msg) {
  msg.header.stamp = answers.stamp;
  msg.header.frame_id = "";
  msg.episode = episode;
  msg.step = step;
  toVector(t.q, msg.position);
  toVector(t.qd, msg.velocity);
  toVector(t.kp, msg.kp);
  toVector(t.kd, msg.kd);
  toVector(t.tau_ff, msg.torque);
  msg.mode = mode;
}

bool readPdTargetMsg(const PDTarget& msg, sim::MotorCommand& t, std::string* error) {
  sim::MotorCommand out;
  if (!readArray(msg.position, out.q, "position", error)) return false;
  if (!readArray(msg.velocity, out.qd, "velocity", error)) return false;
  if (!readArray(msg.kp, out.kp, "kp", error)) return false;
  if (!readArray(msg.kd, out.kd, "kd", error)) return false;
  if (!readArray(msg.torque, out.tau_ff, "torque", error)) return false;
  for (std::size_t m = 0; m < model::kNumMotors; ++m) {
    if (out.kp[m] < 0.0 || out.kd[m] < 0.0) {
      return fail(error, "negative gain for motor " + std::string(model::kMotorNames[m]));
    }
  }
  if (msg.mode != PDTarget::MODE_CONTROL && msg.mode != PDTarget::MODE_DAMPING) {
    return fail(error, "mode is " + std::to_string(msg.mode) + "; expected 0 (MODE_CONTROL) or 1 (MODE_DAMPING)");
  }
  t = out;
  return true;
}

bool readResetEpisodeRequest(const ResetEpisode::Request& req, double half_x, double half_y, sim::ResetOptions& options,
                             std::string* error) {
  const auto range = [](const char* field, double value, double lo, double hi, const char* unit) {
    std::ostringstream s;
    s << field << " = " << value << " " << unit << " is outside [" << lo << ", " << hi << "]";
    return s.str();
  };
  sim::ResetOptions out;
  if (!req.terrain.empty()) {
    try {
      sim::terrainFromName(req.terrain);
    } catch (const std::exception& e) {
      return fail(error, std::string("terrain: ") + e.what());
    }
    out.terrain = req.terrain;
  }
  if (req.seed >= 0) out.terrain_seed = static_cast<std::uint64_t>(req.seed);
  if (!(std::isfinite(req.x) && std::abs(req.x) <= half_x)) {
    return fail(error, range("x", req.x, -half_x, half_x, "m") + " (the terrain map's half length)");
  }
  if (!(std::isfinite(req.y) && std::abs(req.y) <= half_y)) {
    return fail(error, range("y", req.y, -half_y, half_y, "m") + " (the terrain map's half width)");
  }
  if (!(std::isfinite(req.yaw) && std::abs(req.yaw) <= 2.0 * M_PI)) {
    return fail(error, range("yaw", req.yaw, -2.0 * M_PI, 2.0 * M_PI, "rad"));
  }
  out.x = req.x;
  out.y = req.y;
  out.yaw = req.yaw;
  switch (req.gantry) {
    case ResetEpisode::Request::GANTRY_DEFAULT:
      break;
    case ResetEpisode::Request::GANTRY_HOLD:
      out.on_gantry = true;
      break;
    case ResetEpisode::Request::GANTRY_FREE:
      out.on_gantry = false;
      break;
    default:
      return fail(error, "gantry = " + std::to_string(req.gantry) + " is not one of 0 (default), 1 (hold), 2 (free)");
  }
  options = out;
  return true;
}

void createJointStateMsg(const CassieState& state, sensor_msgs::JointState& msg) {
  msg.header.stamp = state.header.stamp;
  msg.header.frame_id = "";
  if (msg.name.size() != model::kNumJoints) {
    msg.name.assign(model::kJointNames.begin(), model::kJointNames.end());
  }
  msg.position = state.joint_position;
  msg.velocity = state.joint_velocity;
  // joint-side effort: motor torque on the actuated joints, 0 on the passive ones
  msg.effort.assign(model::kNumJoints, 0.0);
  for (std::size_t m = 0; m < model::kNumMotors && m < state.motor_torque.size(); ++m) {
    msg.effort[model::kMotorToJoint[m]] = state.motor_torque[m];
  }
}

void createImuMsg(const CassieState& state, sensor_msgs::Imu& msg) {
  msg.header.stamp = state.header.stamp;
  msg.header.frame_id = kPelvisFrame;
  msg.orientation = state.imu_orientation;
  msg.angular_velocity = state.imu_angular_velocity;
  msg.linear_acceleration = state.imu_linear_acceleration;
  msg.orientation_covariance.fill(0.0);
  msg.angular_velocity_covariance.fill(0.0);
  msg.linear_acceleration_covariance.fill(0.0);
}

void createOdometryMsg(const CassieState& state, nav_msgs::Odometry& msg) {
  msg.header.stamp = state.header.stamp;
  msg.header.frame_id = kWorldFrame;
  msg.child_frame_id = kPelvisFrame;
  msg.pose.pose = state.pelvis_pose;
  // nav_msgs convention: the twist in the child frame
  rotateInverse(state.pelvis_pose.orientation, state.pelvis_linear_velocity, msg.twist.twist.linear);
  msg.twist.twist.angular = state.pelvis_angular_velocity;
}

void createFootWrenchMsg(const CassieState& state, std::size_t leg, geometry_msgs::WrenchStamped& msg) {
  msg.header.stamp = state.header.stamp;
  msg.header.frame_id = kFootContactFrames[leg];
  if (leg < state.foot_wrench.size()) msg.wrench = state.foot_wrench[leg];
}

void createPelvisTransform(const CassieState& state, geometry_msgs::TransformStamped& msg) {
  msg.header.stamp = state.header.stamp;
  msg.header.frame_id = kWorldFrame;
  msg.child_frame_id = kPelvisFrame;
  msg.transform.translation.x = state.pelvis_pose.position.x;
  msg.transform.translation.y = state.pelvis_pose.position.y;
  msg.transform.translation.z = state.pelvis_pose.position.z;
  msg.transform.rotation = state.pelvis_pose.orientation;
}

void createFootContactTransform(const CassieState& state, std::size_t leg, geometry_msgs::TransformStamped& msg) {
  msg.header.stamp = state.header.stamp;
  msg.header.frame_id = kWorldFrame;
  msg.child_frame_id = kFootContactFrames[leg];
  if (leg < state.foot_position.size()) {
    msg.transform.translation.x = state.foot_position[leg].x;
    msg.transform.translation.y = state.foot_position[leg].y;
    msg.transform.translation.z = state.foot_position[leg].z;
  }
  msg.transform.rotation.w = 1.0;
  msg.transform.rotation.x = msg.transform.rotation.y = msg.transform.rotation.z = 0.0;
}

void createComMarker(const CassieState& state, visualization_msgs::Marker& msg) {
  msg.header.stamp = state.header.stamp;
  msg.header.frame_id = kWorldFrame;
  msg.ns = "com";
  msg.id = 0;
  msg.type = visualization_msgs::Marker::SPHERE;
  msg.action = visualization_msgs::Marker::ADD;
  msg.pose.position = state.com_position;
  msg.pose.orientation.w = 1.0;
  msg.scale.x = msg.scale.y = msg.scale.z = 0.06;
  msg.color.r = 1.0f;
  msg.color.g = 0.2f;
  msg.color.b = 0.1f;
  msg.color.a = 1.0f;
}

void createTerrainMarker(const sim::Heightfield& field, bool flat, int stride, const ::ros::Time& stamp,
                         visualization_msgs::Marker& msg) {
  msg.header.stamp = stamp;
  msg.header.frame_id = kWorldFrame;
  msg.ns = "terrain";
  msg.id = 0;
  msg.type = visualization_msgs::Marker::TRIANGLE_LIST;
  msg.action = visualization_msgs::Marker::ADD;
  msg.pose.orientation.w = 1.0;
  msg.scale.x = msg.scale.y = msg.scale.z = 1.0;
  msg.color.r = 0.55f;
  msg.color.g = 0.5f;
  msg.color.b = 0.45f;
  msg.color.a = 1.0f;
  msg.points.clear();
  auto point = [](double x, double y, double z) {
    geometry_msgs::Point p;
    p.x = x;
    p.y = y;
    p.z = z;
    return p;
  };
  if (flat || field.nrow < 2 || field.ncol < 2) {
    const double h = field.half_x > 0 ? field.half_x : 10.0;
    const double k = field.half_y > 0 ? field.half_y : 10.0;
    for (auto [x, y] : {std::pair{-h, -k}, {h, -k}, {h, k}, {-h, -k}, {h, k}, {-h, k}}) {
      msg.points.push_back(point(x, y, 0.0));
    }
    return;
  }
  stride = std::max(1, stride);
  for (int r = 0; r + stride < field.nrow; r += stride) {
    for (int c = 0; c + stride < field.ncol; c += stride) {
      const int r1 = r + stride, c1 = c + stride;
      const auto p00 = point(field.x(c), field.y(r), field.at(r, c));
      const auto p10 = point(field.x(c1), field.y(r), field.at(r, c1));
      const auto p01 = point(field.x(c), field.y(r1), field.at(r1, c));
      const auto p11 = point(field.x(c1), field.y(r1), field.at(r1, c1));
      msg.points.insert(msg.points.end(), {p00, p10, p11, p00, p11, p01});
    }
  }
}

// ---- ResetEpisode
void createResetEpisodeRequest(const sim::ResetOptions& options, ResetEpisode::Request& req) {
  req.terrain = options.terrain.value_or("");
  req.seed = options.terrain_seed ? static_cast<std::int64_t>(*options.terrain_seed) : -1;
  req.x = options.x;
  req.y = options.y;
  req.yaw = options.yaw;
  req.gantry = !options.on_gantry
                   ? ResetEpisode::Request::GANTRY_DEFAULT
                   : (*options.on_gantry ? ResetEpisode::Request::GANTRY_HOLD : ResetEpisode::Request::GANTRY_FREE);
}

void createResetEpisodeResponse(bool success, const std::string& message, std::uint64_t episode,
                                ResetEpisode::Response& res) {
  res.success = success;
  res.message = message;
  res.episode = episode;
}

// ---- RewardTerms
void createRewardTermsMsg(const StepRewards& r, RewardTerms& msg) {
  msg.header.stamp = r.stamp;
  msg.header.frame_id = kWorldFrame;
  msg.episode = r.episode;
  msg.step = r.step;
  msg.reward_version = r.reward_version;
  msg.r_theta = r.r_theta;
  msg.r_imitation = r.imitation.total;
  msg.r_imitation_joint = r.imitation.joint;
  msg.r_imitation_com = r.imitation.com;
  msg.r_imitation_orient = r.imitation.orient;
  msg.r_hand = r.terms.hand;
  msg.r_regulariser = r.terms.regulariser;
  msg.r_total = r.terms.total;
}

void readRewardTermsMsg(const RewardTerms& msg, StepRewards& r) {
  r.stamp = msg.header.stamp;
  r.episode = msg.episode;
  r.step = msg.step;
  r.reward_version = msg.reward_version;
  r.r_theta = msg.r_theta;
  r.imitation.total = msg.r_imitation;
  r.imitation.joint = msg.r_imitation_joint;
  r.imitation.com = msg.r_imitation_com;
  r.imitation.orient = msg.r_imitation_orient;
  r.terms = env::RewardBreakdown{};
  r.terms.imitation = msg.r_imitation;
  r.terms.learned = msg.r_theta;
  r.terms.hand = msg.r_hand;
  r.terms.regulariser = msg.r_regulariser;
  r.terms.total = msg.r_total;
}

// ---- NetworkWeights
void createNetworkWeightsMsg(const std::string& kind, std::uint32_t version, std::uint64_t trained_steps,
                             const std::string& yaml, const ::ros::Time& stamp, NetworkWeights& msg) {
  msg.header.stamp = stamp;
  msg.kind = kind;
  msg.version = version;
  msg.trained_steps = trained_steps;
  msg.yaml = yaml;
}

// ---- FeatureAttribution
void createFeatureAttributionLayout(const analysis::FeatureSet& features, const std::string& reward_source,
                                    std::uint32_t reward_version, const std::string& vdn_source,
                                    const std::string& attribution_method, FeatureAttribution& msg) {
  msg.header.frame_id = kWorldFrame;
  msg.reward_source = reward_source;
  msg.reward_version = reward_version;
  msg.vdn_source = vdn_source;
  msg.attribution_method = attribution_method;
  msg.feature_names = features.dimensionNames();
  msg.feature_units = features.dimensionUnits();
  msg.group_names.clear();
  msg.group_offset.clear();
  msg.group_dim.clear();
  for (const analysis::FeatureGroup& g : features.groups()) {
    msg.group_names.push_back(g.name);
    msg.group_offset.push_back(static_cast<std::uint32_t>(g.offset));
    msg.group_dim.push_back(static_cast<std::uint32_t>(g.dim));
  }
}

void createFeatureAttributionMsg(const AttributionStep& s, const std::vector<double>& x,
                                 const analysis::Attributions& a, const analysis::Decomposition& d,
                                 const std::vector<analysis::GaitEvent>& events, FeatureAttribution& msg) {
  msg.header.stamp = s.stamp;
  msg.episode = s.episode;
  msg.step = s.step;
  msg.r_theta = s.r_theta;
  msg.vdn_output = a.output[0];
  msg.baseline_output = a.baseline_output[0];
  msg.delta = a.delta[0];
  msg.feature_values = x;
  msg.attributions = a.features;
  msg.group_attributions = a.group;
  msg.group_utilities = d.utilities;
  msg.group_mixer_weights = d.mixer_weights;
  msg.left_contact = s.contact[0];
  msg.right_contact = s.contact[1];
  msg.left_event = msg.right_event = FeatureAttribution::EVENT_NONE;
  for (const analysis::GaitEvent& e : events) {
    (e.leg == 0 ? msg.left_event : msg.right_event) = e.type == analysis::GaitEventType::kTouchdown
                                                          ? FeatureAttribution::EVENT_TOUCHDOWN
                                                          : FeatureAttribution::EVENT_LIFTOFF;
  }
  msg.compute_seconds = s.compute_seconds;
}

// ---- BridgeStats and /diagnostics
namespace {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

double stddev(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  double mean = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double s = 0.0;
  for (double x : v) s += (x - mean) * (x - mean);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

diagnostic_msgs::KeyValue keyValue(const std::string& key, const std::string& value) {
  diagnostic_msgs::KeyValue kv;
  kv.key = key;
  kv.value = value;
  return kv;
}

std::string number(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

void createBridgeStatsMsg(const RobotSideFigures& f, BridgeStats& msg) {
  msg.header.stamp = f.stamp;
  msg.mode = f.mode;
  msg.robot = f.robot;
  msg.episode = f.episode;
  msg.window_s = f.window_s;
  msg.control_rate_hz = f.window_controls / std::max(1e-9, f.window_s);
  msg.physics_rate_hz = f.window_physics / std::max(1e-9, f.window_s);
  msg.tick_jitter_us = stddev(f.tick_us);
  msg.tick_late_max_us = f.tick_late_max_us;
  msg.tick_work_p99_us = percentile(f.work_us, 0.99);
  msg.tick_work_max_us = f.work_us.empty() ? 0.0 : *std::max_element(f.work_us.begin(), f.work_us.end());
  msg.round_trip_median_us = percentile(f.round_trip_us, 0.5);
  msg.round_trip_p99_us = percentile(f.round_trip_us, 0.99);
  msg.round_trip_samples = f.round_trip_us.size();
  msg.control_steps = f.control_steps;
  msg.missed_steps = f.missed_steps;
  msg.stale_targets = f.stale_targets;
  msg.watchdog_trips = f.watchdog_trips;
  msg.states_unanswered = f.states_unanswered;
  msg.rejected_targets = f.rejected_targets;
  msg.foreign_targets = f.foreign_targets;
  msg.physics_steps = f.physics_steps;
  msg.robot_silent = f.robot_silent;
  msg.faulty_readings = f.faulty_readings;
  msg.motors_disabled_ticks = f.motors_disabled_ticks;
  msg.link_packets_in = f.link.packets_in;
  msg.link_packets_out = f.link.packets_out;
  msg.link_packets_dropped = f.link.packets_dropped;
  msg.link_round_trip_median_us = percentile(f.link.round_trip_us, 0.5);
  msg.link_round_trip_p99_us = percentile(f.link.round_trip_us, 0.99);
}

void createDiagnosticsMsg(const RobotSideFigures& f, const BridgeStats& stats, diagnostic_msgs::DiagnosticArray& msg) {
  msg.header.stamp = stats.header.stamp;
  diagnostic_msgs::DiagnosticStatus st;
  st.name = f.status_name;
  st.hardware_id = f.robot.empty() ? f.mode : f.robot;
  if (f.silent) {
    st.level = diagnostic_msgs::DiagnosticStatus::ERROR;
    st.message = "the robot is silent: no torque sent";
  } else if (!f.motors_enabled) {
    st.level = diagnostic_msgs::DiagnosticStatus::ERROR;
    st.message = "motors disabled (radio SA switch / STO): zero torque";
  } else if (f.damping) {
    st.level = diagnostic_msgs::DiagnosticStatus::WARN;
    st.message = "no valid PD target: damping";
  } else {
    st.level = diagnostic_msgs::DiagnosticStatus::OK;
    st.message = f.mode;
  }
  st.values.push_back(keyValue("control_rate_hz", number(stats.control_rate_hz)));
  st.values.push_back(keyValue("physics_rate_hz", number(stats.physics_rate_hz)));
  st.values.push_back(keyValue("tick_jitter_us", number(stats.tick_jitter_us)));
  st.values.push_back(keyValue("tick_work_p99_us", number(stats.tick_work_p99_us)));
  st.values.push_back(keyValue("watchdog_trips", std::to_string(stats.watchdog_trips)));
  st.values.push_back(keyValue("states_unanswered", std::to_string(stats.states_unanswered)));
  st.values.push_back(keyValue("rejected_targets", std::to_string(stats.rejected_targets)));
  st.values.push_back(keyValue("foreign_targets", std::to_string(stats.foreign_targets)));
  st.values.push_back(keyValue("robot_silent", std::to_string(stats.robot_silent)));
  st.values.push_back(keyValue("faulty_readings", std::to_string(stats.faulty_readings)));
  st.values.push_back(keyValue("motors_disabled_ticks", std::to_string(stats.motors_disabled_ticks)));
  for (const auto& [k, v] : f.robot_values) st.values.push_back(keyValue(k, v));
  msg.status.clear();
  msg.status.push_back(st);
}

}  // namespace cassie_irl::graph
