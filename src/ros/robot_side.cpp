#include "cassie_irl/ros/robot_side.h"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "cassie_irl/common/errors.h"

namespace cassie_irl::graph {
namespace {

double monotonicUs() {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

}  // namespace

void readRobotSideConfig(ParamReader& p, const std::string& command_timeout_key, RobotSideConfig& c) {
  p.read(command_timeout_key, c.command_timeout);
  p.require(std::isfinite(c.command_timeout) && c.command_timeout > 0.0, command_timeout_key, "> 0 (s)");
  p.read("accept_targets_from", c.accept_targets_from);
  std::string name_error;
  p.require(c.accept_targets_from.empty() || ::ros::names::validate(c.accept_targets_from, name_error),
            "accept_targets_from", "a node name (policy, /cassie/policy; relative to the topics' namespace) or empty");
  sim::MotorCommandLimits& l = c.target_limits;
  p.read("target_limits/position_margin", l.position_margin);
  p.require(std::isfinite(l.position_margin) && l.position_margin >= 0.0, "target_limits/position_margin",
            "finite and >= 0 (rad beyond each motor joint's range)");
  p.read("target_limits/max_velocity", l.max_velocity);
  p.require(std::isfinite(l.max_velocity) && l.max_velocity > 0.0, "target_limits/max_velocity",
            "finite and > 0 (rad/s)");
  p.read("target_limits/max_kp", l.max_kp);
  p.require(std::isfinite(l.max_kp) && l.max_kp > 0.0, "target_limits/max_kp", "finite and > 0 (N m/rad)");
  p.read("target_limits/max_kd", l.max_kd);
  p.require(std::isfinite(l.max_kd) && l.max_kd > 0.0, "target_limits/max_kd", "finite and > 0 (N m s/rad)");
  p.read("target_limits/max_torque_scale", c.max_torque_scale);
  p.require(std::isfinite(c.max_torque_scale) && c.max_torque_scale > 0.0, "target_limits/max_torque_scale",
            "finite and > 0 (a multiple of each motor's output torque limit)");
  p.read("publish_ecosystem", c.publish_ecosystem);
  p.read("ecosystem_decimation", c.ecosystem_decimation);
  p.require(c.ecosystem_decimation >= 1, "ecosystem_decimation", ">= 1");
}

RobotSide::RobotSide(::ros::NodeHandle nh, ::ros::NodeHandle pnh, RobotSideConfig config, const mjModel* model,
                     const model::CassieIndex& index, std::string who, TargetHandler handler)
    : nh_(nh), pnh_(pnh), config_(std::move(config)), who_(std::move(who)), handler_(std::move(handler)) {
  // the joint ranges from the model, the scalar bounds from the parameters
  {
    sim::MotorCommandLimits l = sim::MotorCommandLimits::fromModel(model, index, config_.max_torque_scale);
    l.position_margin = config_.target_limits.position_margin;
    l.max_velocity = config_.target_limits.max_velocity;
    l.max_kp = config_.target_limits.max_kp;
    l.max_kd = config_.target_limits.max_kd;
    l.validate();
    config_.target_limits = l;
  }
  if (config_.accept_targets_from.empty()) {
    ROS_WARN_STREAM(who_ << ": ~accept_targets_from is empty: PD targets from any node move the robot; "
                         << "set it to the policy node's name (launch/graph.launch does)");
  } else {
    config_.accept_targets_from = ::ros::names::resolve(nh_.getNamespace(), config_.accept_targets_from, false);
    ROS_INFO_STREAM(who_ << ": PD targets are accepted from " << config_.accept_targets_from << " only");
  }
  state_pub_ = nh_.advertise<CassieState>("state", 10);
  stats_pub_ = pnh_.advertise<BridgeStats>("stats", 10);
  diag_pub_ = nh_.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
  if (config_.publish_ecosystem) {
    joint_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_states", 10);
    imu_pub_ = nh_.advertise<sensor_msgs::Imu>("imu", 10);
    odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 10);
    wrench_pub_[0] = nh_.advertise<geometry_msgs::WrenchStamped>("left_foot_wrench", 10);
    wrench_pub_[1] = nh_.advertise<geometry_msgs::WrenchStamped>("right_foot_wrench", 10);
    com_pub_ = nh_.advertise<visualization_msgs::Marker>("com_marker", 10);
    tf_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  }
  latest_target_ = sim::MotorCommand::damping();
  target_sub_ = nh_.subscribe("pd_target", 100, &RobotSide::onTarget, this, ::ros::TransportHints().tcpNoDelay());
  window_start_ = ::ros::WallTime::now();
  stats_timer_ =
      nh_.createWallTimer(::ros::WallDuration(1.0), [this](const ::ros::WallTimerEvent&) { publishFigures(); });
}

RobotSide::~RobotSide() {
  stats_timer_.stop();
  target_sub_.shutdown();
}

void RobotSide::setRobot(hw::RobotInterface* robot) {
  std::lock_guard<std::mutex> s(stats_mutex_);
  robot_ = robot;
}

void RobotSide::onTarget(const ::ros::MessageEvent<wire::WireChecked<PDTarget> const>& event) {
  const ::ros::WallTime now = ::ros::WallTime::now();
  const std::string& publisher = event.getPublisherName();
  const wire::WireChecked<PDTarget>& checked = *event.getConstMessage();
  if (!checked.problem.empty()) {  // bytes that are no PDTarget: nothing was allocated for them
    {
      std::lock_guard<std::mutex> s(stats_mutex_);
      ++rejected_;
    }
    ROS_WARN_STREAM_THROTTLE(1.0, who_ << ": refused a malformed PD target from " << publisher << ": "
                                       << checked.problem << "; the last valid target stays");
    return;
  }
  if (!config_.accept_targets_from.empty() && publisher != config_.accept_targets_from) {
    {
      std::lock_guard<std::mutex> s(stats_mutex_);
      ++foreign_;
    }
    ROS_WARN_STREAM_THROTTLE(
        1.0, who_ << ": dropped a PD target from " << publisher << ": only " << config_.accept_targets_from
                  << "'s are applied (~accept_targets_from); stop that node or change the parameter");
    return;
  }
  const PDTarget& msg = checked.msg;
  sim::MotorCommand t;
  std::string error;
  if (!readPdTargetMsg(msg, t, &error) || !sim::checkMotorCommand(t, config_.target_limits, &error)) {
    {
      std::lock_guard<std::mutex> s(stats_mutex_);
      ++rejected_;
    }
    ROS_WARN_STREAM_THROTTLE(1.0, who_ << ": refused a PD target from " << publisher << " (episode " << msg.episode
                                       << ", step " << msg.step << "): " << error
                                       << "; the last valid target stays (~target_limits)");
    return;
  }
  if (handler_) {
    handler_(msg, t, now);
    return;
  }
  std::lock_guard<std::mutex> lock(target_mutex_);
  latest_target_ = t;
  target_fresh_ = true;
  if (!answered_ && msg.episode == sent_episode_ && msg.step == sent_step_) {
    answered_ = true;
    ever_answered_ = true;
    std::lock_guard<std::mutex> s(stats_mutex_);
    window_rtt_us_.push_back((now - sent_at_).toSec() * 1e6);
  }
}

bool RobotSide::takeTarget(sim::MotorCommand& out) {
  std::lock_guard<std::mutex> lock(target_mutex_);
  if (!target_fresh_) return false;
  out = latest_target_;
  target_fresh_ = false;
  return true;
}

const CassieState& RobotSide::publishState(const sim::SensorSnapshot& s, const StateMeta& meta) {
  // a new message each time: a subscriber in the same process (nodelets) may still hold the last
  state_msg_ = boost::make_shared<CassieState>();
  createStateMsg(s, meta, *state_msg_);
  {
    std::lock_guard<std::mutex> lock(target_mutex_);
    if (ever_answered_ && !answered_ && !sent_done_) {  // the last state's answer did not come in time
      std::lock_guard<std::mutex> st(stats_mutex_);
      ++unanswered_;
    }
    sent_episode_ = meta.episode;
    sent_step_ = meta.step;
    sent_done_ = meta.done;
    sent_at_ = ::ros::WallTime::now();
    answered_ = false;
  }
  state_pub_.publish(state_msg_);
  {
    std::lock_guard<std::mutex> st(stats_mutex_);
    ++control_steps_;
    ++window_controls_;
    episode_ = meta.episode;
  }
  const CassieState& state = *state_msg_;
  if (!config_.publish_ecosystem || (meta.step % static_cast<std::uint64_t>(config_.ecosystem_decimation)) != 0) {
    return state;
  }
  if (joint_pub_.getNumSubscribers() > 0) {
    sensor_msgs::JointState js;
    createJointStateMsg(state, js);
    joint_pub_.publish(js);
  }
  if (imu_pub_.getNumSubscribers() > 0) {
    sensor_msgs::Imu imu;
    createImuMsg(state, imu);
    imu_pub_.publish(imu);
  }
  if (odom_pub_.getNumSubscribers() > 0) {
    nav_msgs::Odometry odom;
    createOdometryMsg(state, odom);
    odom_pub_.publish(odom);
  }
  for (std::size_t l = 0; l < model::kNumLegs; ++l) {
    if (wrench_pub_[l].getNumSubscribers() == 0) continue;
    geometry_msgs::WrenchStamped w;
    createFootWrenchMsg(state, l, w);
    wrench_pub_[l].publish(w);
  }
  if (com_pub_.getNumSubscribers() > 0) {
    visualization_msgs::Marker com;
    createComMarker(state, com);
    com_pub_.publish(com);
  }
  std::vector<geometry_msgs::TransformStamped> tfs(1 + model::kNumLegs);
  createPelvisTransform(state, tfs[0]);
  for (std::size_t l = 0; l < model::kNumLegs; ++l) createFootContactTransform(state, l, tfs[1 + l]);
  tf_->sendTransform(tfs);
  return state;
}

void RobotSide::countMissed() {
  std::lock_guard<std::mutex> s(stats_mutex_);
  ++missed_;
}

void RobotSide::countStale() {
  std::lock_guard<std::mutex> s(stats_mutex_);
  ++stale_;
}

void RobotSide::countPhysics(std::uint64_t ticks) {
  std::lock_guard<std::mutex> s(stats_mutex_);
  physics_steps_ += ticks;
  window_physics_ += ticks;
}

void RobotSide::addRoundTrip(double us) {
  std::lock_guard<std::mutex> s(stats_mutex_);
  window_rtt_us_.push_back(us);
}

void RobotSide::runRealtime(hw::RobotInterface& robot, const std::atomic<bool>& running, Hooks hooks) {
  setRobot(&robot);
  const int period_ticks = std::max(1, robot.ticksPerControlPeriod());
  const double tick_us = robot.tickPeriod() * 1e6;
  // a robot that sends nothing for 20 ticks (10 ms at 2 kHz: the robot's own heartbeat limit) is
  // silent; the loop then sends nothing, so the robot's heartbeat zeroes the torque
  const double read_timeout = std::max(0.002, 20.0 * robot.tickPeriod());
  std::uint64_t step = 0, episode = 0;
  bool first_reading = true, new_episode = false;
  double silent_since = -1.0;  // us: when the current silence began (< 0: not silent)
  int tick_in_period = 0;
  double last_tick = -1.0;
  double last_valid = monotonicUs();  // the watchdog: when a valid target was last taken
  bool damping = false;
  bool ever_valid = false;  // before the first target there is no stream to lose: damping, not a trip
  ROS_INFO_STREAM(who_ << ": PD loop of " << robot.describe() << " at " << 1e6 / tick_us << " Hz, a state every "
                       << period_ticks << " ticks, damping after " << config_.command_timeout
                       << " s without a valid PD target");
  sim::MotorCommand target;
  while (running && ::ros::ok()) {
    const hw::ReadStatus status = robot.read(read_timeout);
    const double now = monotonicUs();
    if (status == hw::ReadStatus::kSilent) {
      if (silent_since < 0.0) silent_since = now;
      bool first = false;
      {
        std::lock_guard<std::mutex> s(stats_mutex_);
        first = !silent_now_;
        if (first) ++silent_;
        silent_now_ = true;
      }
      if (first) {
        ROS_ERROR_STREAM(who_ << ": " << robot.describe() << " sent nothing for " << read_timeout * 1e3
                              << " ms: no torque is sent until it answers (check the robot is on and the addresses)");
      }
      last_tick = -1.0;
      continue;
    }
    bool back = false;
    {
      std::lock_guard<std::mutex> s(stats_mutex_);
      back = silent_now_;
      silent_now_ = false;
      if (status == hw::ReadStatus::kFault) ++faulty_;
      motors_enabled_ = robot.motorsEnabled();
      if (!motors_enabled_) ++disabled_ticks_;
    }
    if (back) ROS_INFO_STREAM(who_ << ": " << robot.describe() << " answers again");
    if (back) new_episode = !first_reading && now - silent_since >= hooks.restart_silence * 1e6;
    silent_since = -1.0;
    if (hooks.publish_first_reading && status == hw::ReadStatus::kOk && (new_episode || first_reading)) {
      // a new episode from this reading on (the robot started or was restarted)
      if (new_episode) ++episode;
      first_reading = new_episode = false;
      step = 0;
      tick_in_period = 0;
      StateMeta meta;
      meta.episode = episode;
      meta.step = 0;
      meta.stamp = ::ros::Time(::ros::WallTime::now().toSec());
      publishState(robot.sensors(), meta);
    }
    if (status == hw::ReadStatus::kFault) {
      ROS_WARN_STREAM_THROTTLE(1.0, who_ << ": a reading of " << robot.describe()
                                         << " holds non-finite or out-of-range values: damping this tick");
    }
    if (takeTarget(target)) {
      robot.command(target);
      last_valid = now;
      if (damping) ROS_INFO_STREAM(who_ << ": PD targets " << (ever_valid ? "are back" : "arrive") << "; damping ends");
      damping = false;
      ever_valid = true;
    }
    if (!damping && now - last_valid > config_.command_timeout * 1e6) {
      // the command stream went stale (the policy died or stalled): never hold an old target
      robot.command(sim::MotorCommand::damping());
      damping = true;
      if (ever_valid) {
        {
          std::lock_guard<std::mutex> s(stats_mutex_);
          ++watchdog_trips_;
        }
        ROS_WARN_STREAM_THROTTLE(
            1.0, who_ << ": no valid PD target for " << config_.command_timeout << " s; damping until targets return");
      } else {
        ROS_INFO_STREAM(who_ << ": no PD target yet; damping until the first arrives");
      }
    }
    damping_ = damping;
    if (hooks.before_write && hooks.before_write()) {
      tick_in_period = 0;
      step = 0;
      last_valid = now;  // a new episode starts on its own target
      damping = false;
      last_tick = -1.0;
      continue;
    }
    robot.write();
    const double work = monotonicUs() - now;
    {
      std::lock_guard<std::mutex> s(stats_mutex_);
      ++physics_steps_;
      ++window_physics_;
      window_work_us_.push_back(work);
      if (last_tick >= 0.0) {
        const double interval = now - last_tick;
        window_tick_us_.push_back(interval);
        window_late_max_us_ = std::max(window_late_max_us_, interval - tick_us);
      }
    }
    last_tick = now;
    const bool end_now = hooks.end_period_now && hooks.end_period_now();
    if (end_now || ++tick_in_period >= period_ticks) {
      tick_in_period = 0;
      StateMeta meta;
      meta.episode = episode;
      meta.step = ++step;
      meta.stamp = ::ros::Time(::ros::WallTime::now().toSec());
      if (hooks.period_meta) hooks.period_meta(meta);
      publishState(robot.sensors(), meta);
      if (hooks.after_publish) hooks.after_publish(meta);
    }
  }
  setRobot(nullptr);
}

void RobotSide::publishFigures() {
  RobotSideFigures f;
  const ::ros::WallTime now = ::ros::WallTime::now();
  {
    std::lock_guard<std::mutex> s(stats_mutex_);
    if (robot_) {
      robot_->takeLinkFigures(f.link);
      robot_->diagnostics(f.robot_values);
      f.robot = robot_->describe();
    }
    f.window_s = (now - window_start_).toSec();
    f.window_controls = window_controls_;
    f.window_physics = window_physics_;
    f.tick_us = window_tick_us_;  // copies: the windows keep their capacity for the loop
    f.work_us = window_work_us_;
    f.round_trip_us = window_rtt_us_;
    f.tick_late_max_us = window_late_max_us_;
    f.control_steps = control_steps_;
    f.missed_steps = missed_;
    f.stale_targets = stale_;
    f.watchdog_trips = watchdog_trips_;
    f.states_unanswered = unanswered_;
    f.rejected_targets = rejected_;
    f.foreign_targets = foreign_;
    f.physics_steps = physics_steps_;
    f.robot_silent = silent_;
    f.faulty_readings = faulty_;
    f.motors_disabled_ticks = disabled_ticks_;
    f.episode = episode_;
    f.silent = silent_now_;
    f.motors_enabled = motors_enabled_;
    window_controls_ = window_physics_ = 0;
    window_rtt_us_.clear();
    window_tick_us_.clear();
    window_work_us_.clear();
    window_late_max_us_ = 0.0;
    window_start_ = now;
  }
  f.stamp = ::ros::Time(now.toSec());
  f.mode = config_.mode;
  f.status_name = pnh_.getNamespace() + ": robot";
  BridgeStats msg;
  createBridgeStatsMsg(f, msg);
  stats_pub_.publish(msg);

  f.damping = damping_;
  diagnostic_msgs::DiagnosticArray diag;
  createDiagnosticsMsg(f, msg, diag);
  diag_pub_.publish(diag);
}

}  // namespace cassie_irl::graph
