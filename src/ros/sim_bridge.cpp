#include "cassie_irl/ros/sim_bridge.h"

#include <rosgraph_msgs/Clock.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/ros/params.h"

namespace cassie_irl::graph {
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

timespec addNs(timespec t, long ns) {
  t.tv_nsec += ns;
  while (t.tv_nsec >= 1000000000L) {
    t.tv_nsec -= 1000000000L;
    t.tv_sec += 1;
  }
  return t;
}

double diffUs(const timespec& a, const timespec& b) {  // a - b
  return (static_cast<double>(a.tv_sec - b.tv_sec) * 1e9 + static_cast<double>(a.tv_nsec - b.tv_nsec)) * 1e-3;
}

}  // namespace

SimBridgeConfig loadSimBridgeConfig(const ::ros::NodeHandle& pnh) {
  ParamReader p(pnh);
  SimBridgeConfig c;
  std::string sim_config = "config/sim.yaml";
  p.read("sim_config", sim_config);
  std::ostringstream sim_log;
  c.sim = sim::loadSimConfig(sim::resolvePath(sim_config), &sim_log);
  p.read("mode", c.mode);
  if (c.mode != "lockstep" && c.mode != "realtime") {
    throw ConfigError("parameter " + pnh.resolveName("mode") + " is '" + c.mode +
                      "'; expected lockstep or realtime");
  }
  p.read("terrain", c.sim.terrain);
  sim::terrainFromName(c.sim.terrain);  // throws listing the valid names
  int seed = static_cast<int>(c.sim.terrain_seed);
  p.read("terrain_seed", seed);
  p.require(seed >= 0, "terrain_seed", ">= 0");
  c.sim.terrain_seed = static_cast<std::uint64_t>(seed);
  // held-out maps of the adaptation stage: terrain_seed is then the index of an evaluation map
  // (sim::evaluationMapSeed, the maps eval_adaptation reports on)
  bool evaluation_map = false;
  p.read("evaluation_map", evaluation_map);
  if (evaluation_map) c.sim.terrain_seed = sim::evaluationMapSeed(c.sim.terrain_seed);
  p.read("control_steps", c.sim.control_steps);
  p.require(c.sim.control_steps >= 1, "control_steps", ">= 1");
  p.read("noise/enabled", c.sim.noise.enabled);
  int noise_seed = static_cast<int>(c.sim.noise.seed);
  p.read("noise/seed", noise_seed);
  c.sim.noise.seed = static_cast<std::uint64_t>(std::max(0, noise_seed));
  p.read("start_on_gantry", c.sim.start_on_gantry);
  p.read("lockstep/target_timeout", c.target_timeout);
  p.require(c.target_timeout > 0.0, "lockstep/target_timeout", "> 0");
  p.read("lockstep/wait_for_subscribers", c.wait_for_subscribers);
  p.require(c.wait_for_subscribers >= 0, "lockstep/wait_for_subscribers", ">= 0");
  p.read("lockstep/realtime_factor", c.realtime_factor);
  p.require(c.realtime_factor >= 0.0, "lockstep/realtime_factor", ">= 0");
  p.read("realtime/physics_rate", c.physics_rate);
  p.require(c.physics_rate > 0.0 && c.physics_rate <= 20000.0, "realtime/physics_rate", "in (0, 20000]");
  p.read("realtime/command_timeout", c.command_timeout);
  p.require(c.command_timeout > 0.0, "realtime/command_timeout", "> 0");
  // the target intake: whose targets, and the bounds of their values
  p.read("accept_targets_from", c.accept_targets_from);
  std::string name_error;
  p.require(c.accept_targets_from.empty() || ::ros::names::validate(c.accept_targets_from, name_error),
            "accept_targets_from", "a node name (policy, /cassie/policy; relative to the topics' namespace) or empty");
  sim::MotorCommandLimits& l = c.target_limits;
  p.read("target_limits/position_margin", l.position_margin);
  p.require(std::isfinite(l.position_margin) && l.position_margin >= 0.0, "target_limits/position_margin",
            "finite and >= 0 (rad beyond each motor joint's range)");
  p.read("target_limits/max_velocity", l.max_velocity);
  p.require(std::isfinite(l.max_velocity) && l.max_velocity > 0.0, "target_limits/max_velocity", "finite and > 0 (rad/s)");
  p.read("target_limits/max_kp", l.max_kp);
  p.require(std::isfinite(l.max_kp) && l.max_kp > 0.0, "target_limits/max_kp", "finite and > 0 (N m/rad)");
  p.read("target_limits/max_kd", l.max_kd);
  p.require(std::isfinite(l.max_kd) && l.max_kd > 0.0, "target_limits/max_kd", "finite and > 0 (N m s/rad)");
  p.read("target_limits/max_torque_scale", c.max_torque_scale);
  p.require(std::isfinite(c.max_torque_scale) && c.max_torque_scale > 0.0, "target_limits/max_torque_scale",
            "finite and > 0 (a multiple of each motor's output torque limit)");
  int max_steps = 0;
  p.read("episode/max_steps", max_steps);
  c.max_episode_steps = static_cast<std::uint64_t>(std::max(0, max_steps));
  p.read("episode/fall_height", c.fall_height);
  p.read("episode/auto_reset", c.auto_reset);
  p.read("episode/release_after", c.release_after);
  p.read("episode/reference_trajectory", c.reference_trajectory);
  p.read("episode/reference_phase", c.reference_phase);
  int max_control = 0;
  p.read("max_control_steps", max_control);
  c.max_control_steps = static_cast<std::uint64_t>(std::max(0, max_control));
  p.read("publish_clock", c.publish_clock);
  p.read("publish_ecosystem", c.publish_ecosystem);
  p.read("ecosystem_decimation", c.ecosystem_decimation);
  p.require(c.ecosystem_decimation >= 1, "ecosystem_decimation", ">= 1");
  p.read("terrain_marker_stride", c.terrain_marker_stride);
  ROS_INFO_STREAM("sim_bridge parameters (" << pnh.getNamespace() << "):\n" << p.log()
                  << "CassieSim config " << sim_config << ":\n" << sim_log.str());
  return c;
}

SimBridge::SimBridge(::ros::NodeHandle nh, ::ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), config_(loadSimBridgeConfig(pnh)) {
  sim_ = std::make_unique<sim::CassieSim>(config_.sim);
  // the joint ranges from the model, the scalar bounds from the parameters
  {
    sim::MotorCommandLimits l = sim::MotorCommandLimits::fromModel(sim_->model(), sim_->index(), config_.max_torque_scale);
    l.position_margin = config_.target_limits.position_margin;
    l.max_velocity = config_.target_limits.max_velocity;
    l.max_kp = config_.target_limits.max_kp;
    l.max_kd = config_.target_limits.max_kd;
    l.validate();
    config_.target_limits = l;
  }
  latest_target_ = sim_->target();
  map_half_x_ = sim_->heightfield().half_x;
  map_half_y_ = sim_->heightfield().half_y;
  if (config_.accept_targets_from.empty()) {
    ROS_WARN_STREAM("sim_bridge: ~accept_targets_from is empty: PD targets from any node move the robot; "
                    "set it to the policy node's name (launch/graph.launch does)");
  } else {
    config_.accept_targets_from = ::ros::names::resolve(nh_.getNamespace(), config_.accept_targets_from, false);
    ROS_INFO_STREAM("sim_bridge: PD targets are accepted from " << config_.accept_targets_from << " only");
  }
  if (!config_.reference_trajectory.empty()) {
    reference_ = std::make_unique<gait::ReferenceTrajectory>(
        gait::ReferenceTrajectory::load(sim::resolvePath(config_.reference_trajectory)));
    if (reference_->nq != sim_->model()->nq || config_.reference_phase < 0 ||
        config_.reference_phase >= reference_->size()) {
      throw ConfigError("~episode/reference_trajectory '" + config_.reference_trajectory +
                        "' does not fit the model, or ~episode/reference_phase is outside [0, " +
                        std::to_string(reference_->size()) + ")");
    }
  }
  state_pub_ = nh_.advertise<CassieState>("state", 10);
  if (config_.mode == "lockstep" && config_.publish_clock) {
    clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  }
  stats_pub_ = pnh_.advertise<BridgeStats>("stats", 10);
  if (config_.publish_ecosystem) {
    joint_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_states", 10);
    imu_pub_ = nh_.advertise<sensor_msgs::Imu>("imu", 10);
    odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 10);
    wrench_pub_[0] = nh_.advertise<geometry_msgs::WrenchStamped>("left_foot_wrench", 10);
    wrench_pub_[1] = nh_.advertise<geometry_msgs::WrenchStamped>("right_foot_wrench", 10);
    com_pub_ = nh_.advertise<visualization_msgs::Marker>("com_marker", 10);
    terrain_pub_ = nh_.advertise<visualization_msgs::Marker>("terrain_marker", 1, true);
    tf_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  }
  target_sub_ = nh_.subscribe("pd_target", 100, &SimBridge::onTarget, this,
                              ::ros::TransportHints().tcpNoDelay());
  reset_srv_ = nh_.advertiseService("reset_episode", &SimBridge::onReset, this);
  terrain_srv_ = nh_.advertiseService("set_terrain", &SimBridge::onSetTerrain, this);
  gantry_srv_ = nh_.advertiseService("set_gantry", &SimBridge::onSetGantry, this);
  window_start_ = ::ros::WallTime::now();
  stats_timer_ = nh_.createWallTimer(::ros::WallDuration(1.0), [this](const ::ros::WallTimerEvent&) {
    publishStats();
  });
}

SimBridge::~SimBridge() { stop(); }

void SimBridge::start() {
  if (running_) return;
  running_ = true;
  thread_ = std::thread([this] {
    try {
      if (config_.mode == "lockstep") {
        lockstepLoop();
      } else {
        realtimeLoop();
      }
    } catch (const std::exception& e) {
      ROS_FATAL_STREAM("sim_bridge: the simulation loop stopped: " << e.what());
      running_ = false;
      ::ros::requestShutdown();
    }
  });
}

void SimBridge::stop() {
  running_ = false;
  target_cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void SimBridge::onTarget(const ::ros::MessageEvent<PDTarget const>& event) {
  const ::ros::WallTime now = ::ros::WallTime::now();
  const std::string& publisher = event.getPublisherName();
  if (!config_.accept_targets_from.empty() && publisher != config_.accept_targets_from) {
    {
      std::lock_guard<std::mutex> s(stats_mutex_);
      ++foreign_;
    }
    ROS_WARN_STREAM_THROTTLE(1.0, "sim_bridge: dropped a PD target from " << publisher << ": only "
                                      << config_.accept_targets_from
                                      << "'s are applied (~accept_targets_from); stop that node or change the parameter");
    return;
  }
  const PDTarget& msg = *event.getConstMessage();
  sim::MotorCommand t;
  std::string error;
  if (!readPdTargetMsg(msg, t, &error) || !sim::checkMotorCommand(t, config_.target_limits, &error)) {
    {
      std::lock_guard<std::mutex> s(stats_mutex_);
      ++rejected_;
    }
    ROS_WARN_STREAM_THROTTLE(1.0, "sim_bridge: refused a PD target from " << publisher << " (episode " << msg.episode
                                      << ", step " << msg.step << "): " << error
                                      << "; the last valid target stays (~target_limits)");
    return;
  }
  std::lock_guard<std::mutex> lock(target_mutex_);
  if (config_.mode == "realtime") {
    latest_target_ = t;
    target_fresh_ = true;
    return;
  }
  if (!target_fresh_ && msg.episode == expect_episode_ && msg.step == expect_step_) {
    latest_target_ = t;
    target_fresh_ = true;
    {
      std::lock_guard<std::mutex> s(stats_mutex_);
      window_rtt_us_.push_back((now - state_sent_).toSec() * 1e6);
    }
    target_cv_.notify_one();
  } else {
    std::lock_guard<std::mutex> s(stats_mutex_);
    ++stale_;
  }
}

bool SimBridge::runOnSimThread(std::function<void()> work, double timeout_s) {
  std::promise<void> done;
  std::future<void> f = done.get_future();
  {
    std::lock_guard<std::mutex> lock(request_mutex_);
    requests_.push_back({std::move(work), &done});
  }
  target_cv_.notify_all();
  if (f.wait_for(std::chrono::duration<double>(timeout_s)) == std::future_status::ready) return true;
  // the sim thread is gone or stuck: take the request back so nobody touches the promise
  std::lock_guard<std::mutex> lock(request_mutex_);
  for (auto it = requests_.begin(); it != requests_.end(); ++it) {
    if (it->done == &done) {
      requests_.erase(it);
      return false;
    }
  }
  f.wait();  // already taken: it is running now
  return true;
}

void SimBridge::drainRequests() {
  std::deque<Request> todo;
  {
    std::lock_guard<std::mutex> lock(request_mutex_);
    todo.swap(requests_);
  }
  for (Request& r : todo) {
    r.work();
    r.done->set_value();
  }
}

bool SimBridge::onReset(ResetEpisode::Request& req, ResetEpisode::Response& res) {
  sim::ResetOptions options;
  std::string error;
  if (!readResetEpisodeRequest(req, map_half_x_, map_half_y_, options, &error)) {
    res.success = false;
    res.message = "reset_episode refused: " + error;
    ROS_WARN_STREAM("sim_bridge: " << res.message);
    return true;
  }
  const bool ran = runOnSimThread([&] {
    try {
      startEpisode(options);
      res.success = true;
      res.message = "episode " + std::to_string(episode_) + " on " + sim::terrainName(sim_->terrain());
      res.episode = episode_;
    } catch (const std::exception& e) {
      res.success = false;
      res.message = e.what();
    }
  }, 10.0);
  if (!ran) {
    res.success = false;
    res.message = "the simulation thread did not answer within 10 s";
  }
  return true;
}

bool SimBridge::onSetTerrain(SetTerrain::Request& req, SetTerrain::Response& res) {
  ResetEpisode::Request r;
  ResetEpisode::Response a;
  r.terrain = req.terrain.empty() ? std::string("flat") : req.terrain;
  r.seed = static_cast<std::int64_t>(req.seed);
  onReset(r, a);
  res.success = a.success;
  res.message = a.message;
  res.episode = a.episode;
  return true;
}

bool SimBridge::onSetGantry(SetGantry::Request& req, SetGantry::Response& res) {
  const bool ran = runOnSimThread([&] {
    if (req.hold) {
      sim_->holdOnGantry();
    } else {
      sim_->releaseGantry();
      released_ = true;
    }
  }, 10.0);
  res.success = ran;
  res.message = ran ? (req.hold ? "held" : "released") : "the simulation thread did not answer";
  return true;
}

void SimBridge::startEpisode(const sim::ResetOptions& options) {
  const bool first = !sim_started_;
  const auto terrain_before = std::make_pair(sim_->terrain(), terrain_seed_);
  sim_->reset(options);
  if (reference_) {
    // on the reference, as the imitation MDP starts its episodes
    const gait::ReferenceSample& s = reference_->samples[config_.reference_phase];
    sim_->resetToState(std::vector<double>(s.qpos.data(), s.qpos.data() + s.qpos.size()),
                       std::vector<double>(s.qvel.data(), s.qvel.data() + s.qvel.size()),
                       gait::referenceCommand(s));
  }
  if (options.terrain_seed) terrain_seed_ = *options.terrain_seed;
  if (!first) {
    ++episode_;
    sim_clock_ += sim_->physicsTimestep() * sim_->config().control_steps;
  }
  step_ = 0;
  released_ = false;
  meta_ = StateMeta{};
  restarted_ = true;
  if (first || terrain_before != std::make_pair(sim_->terrain(), terrain_seed_)) {
    publishTerrain(::ros::Time(sim_clock_));
  }
  sim_started_ = true;
}

void SimBridge::publishTerrain(const ::ros::Time& stamp) {
  if (!config_.publish_ecosystem) return;
  visualization_msgs::Marker marker;
  createTerrainMarker(sim_->heightfield(), sim_->terrain() == sim::TerrainType::kFlat,
                      config_.terrain_marker_stride, stamp, marker);
  terrain_pub_.publish(marker);
}

void SimBridge::publishState(const ::ros::Time& stamp) {
  meta_.stamp = stamp;
  meta_.episode = episode_;
  meta_.step = step_;
  auto msg = boost::make_shared<CassieState>();
  createStateMsg(sim_->sensors(), meta_, *msg);
  {
    std::lock_guard<std::mutex> lock(target_mutex_);
    expect_episode_ = episode_;
    expect_step_ = step_;
    if (config_.mode == "lockstep") target_fresh_ = false;
    state_sent_ = ::ros::WallTime::now();
  }
  if (clock_pub_) {
    rosgraph_msgs::Clock clock;
    clock.clock = stamp;
    clock_pub_.publish(clock);
  }
  state_pub_.publish(msg);
  {
    std::lock_guard<std::mutex> s(stats_mutex_);
    ++control_steps_;
    ++window_controls_;
  }
  if (config_.publish_ecosystem && (step_ % static_cast<std::uint64_t>(config_.ecosystem_decimation)) == 0) {
    publishEcosystem(*msg);
  }
}

void SimBridge::publishEcosystem(const CassieState& state) {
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
}

void SimBridge::endOfStepChecks(sim::StepStatus status) {
  const sim::SensorSnapshot& s = sim_->sensors();
  meta_.done = false;
  meta_.done_reason = CassieState::DONE_NONE;
  meta_.done_message.clear();
  if (status == sim::StepStatus::kUnstable) {
    meta_.done = true;
    meta_.done_reason = CassieState::DONE_UNSTABLE;
    meta_.done_message = sim_->lastError();
  } else if (!s.on_gantry && s.pelvis_position[2] - sim_->heightfield().heightAt(s.pelvis_position[0],
                                                                               s.pelvis_position[1]) <
                                 config_.fall_height) {
    meta_.done = true;
    meta_.done_reason = CassieState::DONE_FELL;
    meta_.done_message = "pelvis below " + std::to_string(config_.fall_height) + " m";
  } else if (config_.max_episode_steps > 0 && step_ >= config_.max_episode_steps) {
    meta_.done = true;
    meta_.done_reason = CassieState::DONE_TIME_LIMIT;
    meta_.done_message = "time limit of " + std::to_string(config_.max_episode_steps) + " steps";
  }
}

void SimBridge::lockstepLoop() {
  startEpisode({});
  if (config_.wait_for_subscribers > 0) {
    ROS_INFO_STREAM("sim_bridge (lockstep): waiting for " << config_.wait_for_subscribers
                    << " state subscriber(s) and a pd_target publisher");
    while (running_ && ::ros::ok() &&
           (state_pub_.getNumSubscribers() < static_cast<std::uint32_t>(config_.wait_for_subscribers) ||
            target_sub_.getNumPublishers() == 0)) {
      drainRequests();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    // let the other side finish its handshake before the first state goes out
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  ROS_INFO("sim_bridge (lockstep): stepping");
  const double period = sim_->physicsTimestep() * sim_->config().control_steps;
  restarted_ = false;
  const ::ros::WallTime paced_start = ::ros::WallTime::now();
  publishState(::ros::Time(sim_clock_));
  while (running_ && ::ros::ok()) {
    // the answer to the state just published, or the last target on timeout
    // (checked by onTarget: a refused answer never arrives here, the step then misses)
    std::optional<sim::MotorCommand> answer;
    {
      std::unique_lock<std::mutex> lock(target_mutex_);
      target_cv_.wait_for(lock, std::chrono::duration<double>(config_.target_timeout),
                          [this] { return target_fresh_ || !running_; });
      if (target_fresh_) answer = latest_target_;
    }
    if (!running_) break;
    if (answer) {
      sim_->setTargetSafe(*answer);
    } else {
      std::lock_guard<std::mutex> s(stats_mutex_);
      ++missed_;
      ROS_WARN_STREAM_THROTTLE(1.0, "sim_bridge: no PD target for step " << step_ << " within "
                               << config_.target_timeout << " s; the last target applies");
    }
    drainRequests();
    if (restarted_) {
      restarted_ = false;
      publishState(::ros::Time(sim_clock_));
      continue;
    }
    if (meta_.done && config_.auto_reset) {
      startEpisode({});
      restarted_ = false;
      publishState(::ros::Time(sim_clock_));
      continue;
    }
    if (config_.max_control_steps > 0 && stepped_ >= config_.max_control_steps) {
      // hold still (services still answered) until shutdown
      while (running_ && ::ros::ok() && !restarted_) {
        drainRequests();
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      if (restarted_) {
        restarted_ = false;
        publishState(::ros::Time(sim_clock_));
      }
      continue;
    }
    if (config_.release_after >= 0.0 && !released_ && sim_->onGantry() &&
        sim_->sensors().time >= config_.release_after) {
      sim_->releaseGantry();
      released_ = true;
    }
    if (config_.realtime_factor > 0.0) {
      // paced: simulated time runs at realtime_factor x wall time
      const ::ros::WallTime due = paced_start + ::ros::WallDuration(stepped_ * period / config_.realtime_factor);
      const ::ros::WallDuration wait = due - ::ros::WallTime::now();
      if (wait > ::ros::WallDuration(0)) wait.sleep();
    }
    const sim::StepStatus status = sim_->stepControl();
    ++step_;
    ++stepped_;
    sim_clock_ += period;
    {
      std::lock_guard<std::mutex> s(stats_mutex_);
      physics_steps_ += static_cast<std::uint64_t>(sim_->config().control_steps);
      window_physics_ += static_cast<std::uint64_t>(sim_->config().control_steps);
    }
    endOfStepChecks(status);
    publishState(::ros::Time(sim_clock_));
  }
}

void SimBridge::realtimeLoop() {
  startEpisode({});
  restarted_ = false;
  publishState(::ros::Time(::ros::WallTime::now().toSec()));
  const long period_ns = static_cast<long>(std::llround(1e9 / config_.physics_rate));
  const int control_steps = sim_->config().control_steps;
  timespec next, now, last;
  clock_gettime(CLOCK_MONOTONIC, &next);
  last = next;
  int tick_in_period = 0;
  std::vector<double> ticks;
  ticks.reserve(4096);
  // watchdog: the last tick a valid target was applied (an episode start counts as one)
  timespec last_valid = next;
  bool damping = false;
  ROS_INFO_STREAM("sim_bridge (realtime): PD loop at " << config_.physics_rate << " Hz, damping after "
                                                      << config_.command_timeout << " s without a valid PD target");
  while (running_ && ::ros::ok()) {
    next = addNs(next, period_ns);
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
    clock_gettime(CLOCK_MONOTONIC, &now);
    const double late_us = diffUs(now, next);
    const double tick_us = diffUs(now, last);
    last = now;
    // the newest accepted target, as a driver would (onTarget checked it: refused ones never
    // replace it, so they neither move the robot nor force damping)
    std::optional<sim::MotorCommand> target;
    {
      std::lock_guard<std::mutex> lock(target_mutex_);
      if (target_fresh_) {
        target = latest_target_;
        target_fresh_ = false;
      }
    }
    if (target && sim_->setTargetSafe(*target)) {
      last_valid = now;
      if (damping) ROS_INFO_STREAM("sim_bridge: PD targets are back; damping ends");
      damping = false;
    }
    if (!damping && diffUs(now, last_valid) > config_.command_timeout * 1e6) {
      // the command stream went stale (the policy died or stalled): never hold an old target
      sim_->setTargetSafe(sim::MotorCommand::damping());
      damping = true;
      {
        std::lock_guard<std::mutex> s(stats_mutex_);
        ++watchdog_trips_;
      }
      ROS_WARN_STREAM_THROTTLE(1.0, "sim_bridge: no valid PD target for " << config_.command_timeout
                                                                          << " s; damping until targets return");
    }
    drainRequests();
    if (restarted_) {
      restarted_ = false;
      tick_in_period = 0;
      last_valid = now;  // a new episode starts on its own target
      publishState(::ros::Time(::ros::WallTime::now().toSec()));
      continue;
    }
    if (config_.release_after >= 0.0 && !released_ && sim_->onGantry() &&
        sim_->sensors().time >= config_.release_after) {
      sim_->releaseGantry();
      released_ = true;
    }
    const sim::StepStatus status = sim_->stepPhysics(1);
    {
      std::lock_guard<std::mutex> s(stats_mutex_);
      ++physics_steps_;
      ++window_physics_;
      window_tick_us_.push_back(tick_us);
      window_late_max_us_ = std::max(window_late_max_us_, late_us);
    }
    if (status == sim::StepStatus::kUnstable || ++tick_in_period >= control_steps) {
      tick_in_period = 0;
      ++step_;
      endOfStepChecks(status);
      publishState(::ros::Time(::ros::WallTime::now().toSec()));
      if (meta_.done && config_.auto_reset) {
        startEpisode({});
        restarted_ = false;
        publishState(::ros::Time(::ros::WallTime::now().toSec()));
      }
    }
    // far behind (a stall of 20 periods): resynchronise instead of bursting
    if (late_us > 20.0 * period_ns * 1e-3) clock_gettime(CLOCK_MONOTONIC, &next);
  }
}

void SimBridge::publishStats() {
  BridgeStats msg;
  const ::ros::WallTime now = ::ros::WallTime::now();
  {
    std::lock_guard<std::mutex> s(stats_mutex_);
    msg.window_s = (now - window_start_).toSec();
    msg.control_rate_hz = window_controls_ / std::max(1e-9, msg.window_s);
    msg.physics_rate_hz = window_physics_ / std::max(1e-9, msg.window_s);
    msg.tick_jitter_us = stddev(window_tick_us_);
    msg.tick_late_max_us = window_late_max_us_;
    msg.round_trip_median_us = percentile(window_rtt_us_, 0.5);
    msg.round_trip_p99_us = percentile(window_rtt_us_, 0.99);
    msg.round_trip_samples = window_rtt_us_.size();
    msg.control_steps = control_steps_;
    msg.missed_steps = missed_;
    msg.stale_targets = stale_;
    msg.watchdog_trips = watchdog_trips_;
    msg.rejected_targets = rejected_;
    msg.foreign_targets = foreign_;
    msg.physics_steps = physics_steps_;
    window_controls_ = window_physics_ = 0;
    window_rtt_us_.clear();
    window_tick_us_.clear();
    window_late_max_us_ = 0.0;
    window_start_ = now;
  }
  msg.header.stamp = ::ros::Time(now.toSec());
  msg.mode = config_.mode;
  msg.episode = episode_;
  stats_pub_.publish(msg);
}

}  // namespace cassie_irl::graph
