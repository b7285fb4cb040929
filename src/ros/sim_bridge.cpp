#include "cassie_irl/ros/sim_bridge.h"

#include <rosgraph_msgs/Clock.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/gait/reference_start.h"
#include "cassie_irl/ros/node_priority.h"
#include "cassie_irl/ros/params.h"

namespace cassie_irl::graph {

SimBridgeConfig loadSimBridgeConfig(const ::ros::NodeHandle& pnh) {
  ParamReader p(pnh);
  SimBridgeConfig c;
  std::string sim_config = "config/sim.yaml";
  p.read("sim_config", sim_config);
  std::ostringstream sim_log;
  c.sim = sim::loadSimConfig(sim::resolvePath(sim_config), &sim_log);
  p.read("mode", c.mode);
  if (c.mode != "lockstep" && c.mode != "realtime") {
    throw ConfigError("parameter " + pnh.resolveName("mode") + " is '" + c.mode + "'; expected lockstep or realtime");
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
  p.read("realtime/priority", c.realtime_priority);
  readIoPriority(p, "realtime/io_priority", c.io_priority);
  c.robot.mode = c.mode;
  readRobotSideConfig(p, "realtime/command_timeout", c.robot);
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
  p.read("terrain_marker_stride", c.terrain_marker_stride);
  ROS_INFO_STREAM("sim_bridge parameters (" << pnh.getNamespace() << "):\n"
                                            << p.log() << "CassieSim config " << sim_config << ":\n"
                                            << sim_log.str());
  return c;
}

SimBridge::SimBridge(::ros::NodeHandle nh, ::ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), config_(loadSimBridgeConfig(pnh)) {
  sim_ = std::make_unique<sim::CassieSim>(config_.sim);
  latest_target_ = sim_->target();
  map_half_x_ = sim_->heightfield().half_x;
  map_half_y_ = sim_->heightfield().half_y;
  if (!config_.reference_trajectory.empty()) {
    reference_ = std::make_unique<gait::ReferenceTrajectory>(
        gait::ReferenceTrajectory::load(sim::resolvePath(config_.reference_trajectory)));
    // in the simulated model's qpos layout (remapped by joint name, or refused naming the joint)
    reference_->matchModel(sim_->model(), sim_->modelFile());
    if (config_.reference_phase < 0 || config_.reference_phase >= reference_->size()) {
      throw ConfigError("~episode/reference_phase " + std::to_string(config_.reference_phase) + " is outside [0, " +
                        std::to_string(reference_->size()) + "): the samples of ~episode/reference_trajectory '" +
                        config_.reference_trajectory + "'");
    }
  }
  // lockstep matches each target against the state it answers; realtime takes the newest
  RobotSide::TargetHandler handler;
  if (config_.mode == "lockstep") {
    handler = [this](const PDTarget& msg, const sim::MotorCommand& t, const ::ros::WallTime& received) {
      onLockstepTarget(msg, t, received);
    };
  }
  side_ = std::make_unique<RobotSide>(nh_, pnh_, config_.robot, sim_->model(), sim_->index(), "sim_bridge",
                                      std::move(handler));
  if (config_.mode == "lockstep" && config_.publish_clock) {
    clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  }
  if (config_.robot.publish_ecosystem) {
    terrain_pub_ = nh_.advertise<visualization_msgs::Marker>("terrain_marker", 1, true);
  }
  reset_srv_ = nh_.advertiseService("reset_episode", &SimBridge::onReset, this);
  terrain_srv_ = nh_.advertiseService("set_terrain", &SimBridge::onSetTerrain, this);
  gantry_srv_ = nh_.advertiseService("set_gantry", &SimBridge::onSetGantry, this);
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

void SimBridge::onLockstepTarget(const PDTarget& msg, const sim::MotorCommand& t, const ::ros::WallTime& received) {
  std::lock_guard<std::mutex> lock(target_mutex_);
  if (!target_fresh_ && msg.episode == expect_episode_ && msg.step == expect_step_) {
    latest_target_ = t;
    target_fresh_ = true;
    side_->addRoundTrip((received - state_sent_).toSec() * 1e6);
    target_cv_.notify_one();
  } else {
    side_->countStale();
  }
}

bool SimBridge::runOnSimThread(std::function<void()> work, double timeout_s) {
  std::promise<void> done;
  std::future<void> f = done.get_future();
  {
    std::lock_guard<std::mutex> lock(request_mutex_);
    requests_.push_back({std::move(work), &done});
    requests_waiting_ = true;
  }
  { std::lock_guard<std::mutex> lock(target_mutex_); }  // a waiter has either seen the flag or sleeps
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
    requests_waiting_ = false;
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
    createResetEpisodeResponse(false, "reset_episode refused: " + error, 0, res);
    ROS_WARN_STREAM("sim_bridge: " << res.message);
    return true;
  }
  const bool ran = runOnSimThread(
      [&] {
        try {
          startEpisode(options);
          createResetEpisodeResponse(
              true, "episode " + std::to_string(episode_) + " on " + sim::terrainName(sim_->terrain()), episode_, res);
        } catch (const std::exception& e) {
          createResetEpisodeResponse(false, e.what(), 0, res);
        }
      },
      10.0);
  if (!ran) createResetEpisodeResponse(false, "the simulation thread did not answer within 10 s", 0, res);
  return true;
}

bool SimBridge::onSetTerrain(SetTerrain::Request& req, SetTerrain::Response& res) {
  sim::ResetOptions options;  // the placement and gantry as configured
  options.terrain = req.terrain.empty() ? std::string("flat") : req.terrain;
  options.terrain_seed = req.seed;
  ResetEpisode::Request r;
  ResetEpisode::Response a;
  createResetEpisodeRequest(options, r);
  onReset(r, a);
  res.success = a.success;
  res.message = a.message;
  res.episode = a.episode;
  return true;
}

bool SimBridge::onSetGantry(SetGantry::Request& req, SetGantry::Response& res) {
  const bool ran = runOnSimThread(
      [&] {
        if (req.hold) {
          sim_->holdOnGantry();
        } else {
          sim_->releaseGantry();
          released_ = true;
        }
      },
      10.0);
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
    gait::placeOnReference(*sim_, s);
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
  if (!config_.robot.publish_ecosystem) return;
  visualization_msgs::Marker marker;
  createTerrainMarker(sim_->heightfield(), sim_->terrain() == sim::TerrainType::kFlat, config_.terrain_marker_stride,
                      stamp, marker);
  terrain_pub_.publish(marker);
}

void SimBridge::publishState(const ::ros::Time& stamp) {
  meta_.stamp = stamp;
  meta_.episode = episode_;
  meta_.step = step_;
  {
    std::lock_guard<std::mutex> lock(target_mutex_);
    expect_episode_ = episode_;
    expect_step_ = step_;
    target_fresh_ = false;
    state_sent_ = ::ros::WallTime::now();
  }
  if (clock_pub_) {
    rosgraph_msgs::Clock clock;
    clock.clock = stamp;
    clock_pub_.publish(clock);
  }
  // what the robot reports (delayed or noisy under the sim config's perturbation); the episode's
  // checks below judge the truth
  side_->publishState(sim_->observed(), meta_);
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
  } else if (!s.on_gantry &&
             s.pelvis_position[2] - sim_->heightfield().heightAt(s.pelvis_position[0], s.pelvis_position[1]) <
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
           (side_->statePublisher().getNumSubscribers() < static_cast<std::uint32_t>(config_.wait_for_subscribers) ||
            side_->targetSubscriber().getNumPublishers() == 0)) {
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
    bool request = false;
    {
      std::unique_lock<std::mutex> lock(target_mutex_);
      target_cv_.wait_for(lock, std::chrono::duration<double>(config_.target_timeout),
                          [this] { return target_fresh_ || !running_ || requests_waiting_; });
      if (target_fresh_) answer = latest_target_;
      request = !answer && requests_waiting_;
    }
    if (!running_) break;
    if (request) {
      // a service request (reset_episode, set_terrain) came while waiting: serve it now; a new
      // episode publishes its first state, anything else goes back to waiting for this step's target
      drainRequests();
      if (restarted_) {
        restarted_ = false;
        publishState(::ros::Time(sim_clock_));
      }
      continue;
    }
    if (answer) {
      sim_->setTargetSafe(*answer);
    } else {
      side_->countMissed();
      ROS_WARN_STREAM_THROTTLE(1.0, "sim_bridge: no PD target for step " << step_ << " within "
                                                                         << config_.target_timeout
                                                                         << " s; the last target applies");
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
    side_->countPhysics(static_cast<std::uint64_t>(sim_->config().control_steps));
    endOfStepChecks(status);
    publishState(::ros::Time(sim_clock_));
  }
}

void SimBridge::realtimeLoop() {
  startEpisode({});
  restarted_ = false;
  publishState(::ros::Time(::ros::WallTime::now().toSec()));
  raiseProcessPriority("sim_bridge", "the node's threads", config_.io_priority);
  raiseThreadPriority("sim_bridge", "the PD loop", config_.realtime_priority ? kLoopPriority : 0);
  hw::SimRobot robot(*sim_, config_.physics_rate);
  RobotSide::Hooks hooks;
  hooks.before_write = [&] {
    drainRequests();
    if (restarted_) {
      restarted_ = false;
      publishState(::ros::Time(::ros::WallTime::now().toSec()));
      return true;
    }
    // the simulation's time (its sensors are read once per control period)
    if (config_.release_after >= 0.0 && !released_ && sim_->onGantry() && sim_->data()->time >= config_.release_after) {
      sim_->releaseGantry();
      released_ = true;
    }
    return false;
  };
  hooks.end_period_now = [&] { return robot.lastStatus() == sim::StepStatus::kUnstable; };
  hooks.period_meta = [&](StateMeta& meta) {
    ++step_;
    sim_->refreshSensors();  // the period's reading, for the episode checks
    endOfStepChecks(robot.lastStatus());
    meta_.stamp = meta.stamp;
    meta_.episode = episode_;
    meta_.step = step_;
    meta = meta_;
  };
  hooks.after_publish = [&](const StateMeta& meta) {
    if (meta.done && config_.auto_reset) {
      startEpisode({});
      restarted_ = false;
      publishState(::ros::Time(::ros::WallTime::now().toSec()));
    }
  };
  side_->runRealtime(robot, running_, hooks);
}

}  // namespace cassie_irl::graph
