#include "cassie_irl/ros/policy_node.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cassie_irl/control/controller_factory.h"
#include "cassie_irl/model/urdf_model.h"
#include "cassie_irl/ros/node_priority.h"
#include "cassie_irl/ros/params.h"

namespace cassie_irl::graph {

PolicyNodeConfig loadPolicyNodeConfig(const ::ros::NodeHandle& pnh) {
  ParamReader p(pnh);
  PolicyNodeConfig c;
  p.read("mode", c.mode);
  p.read("policy_file", c.policy_file);
  p.read("sim_config", c.sim_config);
  p.read("urdf", c.urdf);
  p.read("action_scale", c.action_scale);
  p.read("phase_period", c.phase_period);
  env::StreamViewFiles files;  // mode imitation: the reference and its start (action_scale above)
  files.trajectory = c.trajectory;
  files.start_phase = c.start_phase;
  readStreamViewParams(p, files, false);
  c.trajectory = files.trajectory;
  c.start_phase = files.start_phase;
  p.require(c.phase_period > 0.0, "phase_period", "> 0");
  p.read("stale_timeout", c.stale_timeout);
  p.require(c.stale_timeout > 0.0, "stale_timeout", "> 0");
  p.read("watchdog_rate", c.watchdog_rate);
  p.require(c.watchdog_rate > 0.0, "watchdog_rate", "> 0");
  p.read("damping_kd_scale", c.damping_kd_scale);
  p.read("weights_topic", c.weights_topic);
  p.require(c.weights_topic.empty() || c.mode == "imitation", "weights_topic", "empty unless mode is imitation");
  p.require(c.damping_kd_scale >= 0.0, "damping_kd_scale", ">= 0");
  p.read("explore", c.explore);
  p.read("explore_seed", c.explore_seed);
  p.require(!c.explore || c.mode == "imitation", "explore", "false unless mode is imitation");
  p.read("max_rate", c.max_rate);
  p.require(c.max_rate >= 0.0, "max_rate", ">= 0 Hz (0: off)");
  p.require(c.max_rate == 0.0 || c.explore, "max_rate",
            "0 unless explore is set: it delays answers, for actor groups in lockstep, never for a robot");
  p.read("realtime_priority", c.realtime_priority);
  p.require(c.realtime_priority >= 0 && c.realtime_priority <= 99, "realtime_priority",
            "0 (normal scheduling) or a SCHED_FIFO priority 1-99");
  p.require(c.mode != "imitation" || !c.policy_file.empty() || !c.weights_topic.empty(), "policy_file",
            "a policy file (mode imitation), or weights_topic set to wait for a trainer's weights");
  ROS_INFO_STREAM("policy parameters (" << pnh.getNamespace() << "):\n" << p.log());
  return c;
}

PolicyNode::PolicyNode(::ros::NodeHandle nh, ::ros::NodeHandle pnh) : config_(loadPolicyNodeConfig(pnh)) {
  raiseProcessPriority("policy", "every thread", config_.realtime_priority);
  control::ControllerSpec& spec = spec_;
  spec.mode = config_.mode;
  spec.policy_file = config_.policy_file.empty() ? "" : sim::resolvePath(config_.policy_file);
  spec.standing = sim::loadSimConfig(sim::resolvePath(config_.sim_config)).standing;
  spec.action_scale = config_.action_scale;
  spec.phase_period = config_.phase_period;
  spec.trajectory = config_.trajectory;
  spec.start_phase = config_.start_phase;
  spec.explore = config_.explore;
  spec.explore_seed = static_cast<std::uint64_t>(config_.explore_seed);
  if (spec.mode == "imitation" && spec.policy_file.empty()) {
    ROS_INFO_STREAM("policy: no policy_file; damping until the first weights arrive on " << config_.weights_topic);
  } else {
    controller_ = control::makeController(spec);
    controller_->reset();
  }

  // joint limits of the motor joints, from the robot description
  const model::UrdfModel urdf(sim::resolvePath(config_.urdf));
  for (std::size_t m = 0; m < model::kNumMotors; ++m) {
    const auto [lo, hi] = urdf.limits(std::string(model::kMotorNames[m]));
    lower_[m] = lo;
    upper_[m] = hi;
  }
  ROS_INFO_STREAM("policy: controller " << (controller_ ? controller_->name() : "none yet") << "; stale timeout "
                                        << config_.stale_timeout << " s" << (config_.explore ? "; exploring" : ""));

  target_pub_ = nh.advertise<PDTarget>("pd_target", 10);
  state_sub_ = nh.subscribe("state", 10, &PolicyNode::onState, this, ::ros::TransportHints().tcpNoDelay());
  if (!config_.weights_topic.empty()) {
    weights_sub_ = nh.subscribe(config_.weights_topic, 2, &PolicyNode::onWeights, this);
    ROS_INFO_STREAM("policy: picks up policy weights published on " << config_.weights_topic);
  }
  watchdog_ = nh.createWallTimer(::ros::WallDuration(1.0 / config_.watchdog_rate), &PolicyNode::onWatchdog, this);
}

void PolicyNode::onWeights(const NetworkWeights::ConstPtr& msg) {
  if (msg->kind != "policy") return;
  control::ControllerSpec spec = spec_;
  spec.policy_text = msg->yaml;
  // every version its own random stream, not the first one's again
  spec.explore_seed = static_cast<std::uint64_t>(config_.explore_seed) * 1000003ULL + msg->version;
  std::unique_ptr<control::Controller> next;
  try {
    next = control::makeController(spec);  // built outside the lock: the control loop never waits on parsing
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    ROS_WARN_STREAM("policy: refused policy weights version "
                    << msg->version << ": " << e.what() << " (keeping "
                    << (controller_ ? controller_->name() : "the damping command") << ")");
    return;
  }
  next->reset();
  std::lock_guard<std::mutex> lock(mutex_);
  controller_ = std::move(next);
  weights_version_ = msg->version;
  ROS_INFO_STREAM("policy: switched to policy weights version " << msg->version << " (" << msg->trained_steps
                                                                << " trained samples)");
}

void PolicyNode::sendDamping(const std_msgs::Header& header, std::uint64_t episode, std::uint64_t step) {
  auto out = boost::make_shared<PDTarget>();
  createPdTargetMsg(sim::MotorCommand::damping(config_.damping_kd_scale), header, episode, step, PDTarget::MODE_DAMPING,
                    *out);
  target_pub_.publish(out);
}

void PolicyNode::onState(const boost::shared_ptr<const wire::WireChecked<CassieState>>& checked) {
  if (!checked->problem.empty()) {  // not a CassieState: nothing to answer (the watchdog damps if states stop)
    ROS_WARN_STREAM_THROTTLE(1.0, "policy: refused a malformed state: " << checked->problem);
    return;
  }
  const CassieState* msg = &checked->msg;
  if (config_.max_rate > 0.0) {  // an actor group paced for its host (outside the lock: the watchdog goes on)
    const ::ros::WallTime due = last_answer_ + ::ros::WallDuration(1.0 / config_.max_rate);
    const ::ros::WallTime now = ::ros::WallTime::now();
    if (now < due) (due - now).sleep();
    last_answer_ = std::max(now, due);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  std::string error;
  if (!readStateMsg(*msg, snapshot_, &error)) {
    ++rejected_;
    ROS_WARN_STREAM_THROTTLE(1.0, "policy: rejected state (episode "
                                      << msg->episode << ", step " << msg->step << "): " << error
                                      << "; sending the damping command (" << rejected_ << " rejected so far)");
    sendDamping(msg->header, msg->episode, msg->step);
    return;
  }
  last_state_ = ::ros::WallTime::now();
  last_header_ = msg->header;
  last_episode_ = msg->episode;
  last_step_ = msg->step;
  seen_state_ = true;
  if (stale_) {
    ROS_INFO("policy: states are back; controller output resumes");
    stale_ = false;
  }
  if (!controller_) {  // no policy yet (waiting for a trainer's weights)
    ROS_INFO_STREAM_THROTTLE(5.0, "policy: waiting for policy weights on " << config_.weights_topic << "; damping");
    sendDamping(msg->header, msg->episode, msg->step);
    return;
  }
  if (msg->step == 0) controller_->reset();
  sim::MotorCommand t = controller_->act(snapshot_);
  // safety: joint limits, and nothing non-finite leaves the node
  bool finite = true;
  for (std::size_t m = 0; m < model::kNumMotors; ++m) {
    t.q[m] = std::clamp(t.q[m], lower_[m], upper_[m]);
    finite = finite && std::isfinite(t.q[m]) && std::isfinite(t.qd[m]) && std::isfinite(t.kp[m]) &&
             std::isfinite(t.kd[m]) && std::isfinite(t.tau_ff[m]) && t.kp[m] >= 0 && t.kd[m] >= 0;
  }
  if (!finite) {
    ROS_WARN_THROTTLE(1.0, "policy: the controller produced a non-finite or negative-gain target; damping");
    sendDamping(msg->header, msg->episode, msg->step);
    return;
  }
  auto out = boost::make_shared<PDTarget>();
  createPdTargetMsg(t, msg->header, msg->episode, msg->step, PDTarget::MODE_CONTROL, *out);
  target_pub_.publish(out);
}

void PolicyNode::onWatchdog(const ::ros::WallTimerEvent&) {
  std::lock_guard<std::mutex> lock(mutex_);
  // before the first state there is nothing to answer; the driver's own watchdog holds the robot
  if (!seen_state_) return;
  if ((::ros::WallTime::now() - last_state_).toSec() < config_.stale_timeout) return;
  if (!stale_) {
    ROS_WARN_STREAM("policy: no state for " << config_.stale_timeout
                                            << " s; sending the damping command until states return");
    stale_ = true;
  }
  sendDamping(last_header_, last_episode_, last_step_);
}

}  // namespace cassie_irl::graph
