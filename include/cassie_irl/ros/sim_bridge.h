// sim_bridge: owns CassieSim and serves it on the robot's topics, as a hardware driver would: the
// state publishing, target intake, watchdog and figures are the robot side's (robot_side.h), the
// same code the UDP driver (udp_driver.h) runs for a real Cassie.
//
//   lockstep  publish a state, wait for the PD target stamped with that step (timeout: apply the
//             last target, count a miss), integrate one control period, publish /clock
//   realtime  the robot side's realtime loop on hw::SimRobot: the PD loop at wall-clock rate
//             (2 kHz), the newest target applied at the next tick, a state every control period
//
// Topics (relative to the node's namespace): state (CassieState), pd_target (PDTarget, in),
// joint_states, imu, odom, left_foot_wrench, right_foot_wrench, com_marker, terrain_marker
// (latched), /tf, /clock (lockstep), ~stats (BridgeStats, 1 Hz). Services: reset_episode,
// set_terrain, set_gantry. Parameters: config/sim_bridge.yaml.
//
// Target intake (both modes, in the subscriber callback, so nothing unchecked reaches a loop):
//   1. the publisher (the message's caller id) must be ~accept_targets_from (a node name,
//      relative names resolved in the topics' namespace; empty: anyone, warned at start);
//      others' targets are dropped and counted (BridgeStats foreign_targets)
//   2. sizes, finiteness and mode (readPdTargetMsg), then every value within
//      ~target_limits (sim::checkMotorCommand: the model's joint ranges + margin, velocity, gain and
//      feed-forward bounds); a refused target is counted (rejected_targets) and never applied:
//      the last valid target stays, and in realtime mode the command watchdog damps only when no
//      valid target came for command_timeout, however many invalid ones arrive
// reset_episode refuses (success false, the field, value and valid range in the message) an
// unknown terrain, a placement off the terrain map, a yaw beyond +-2 pi and an unknown gantry value.
#pragma once

#include <ros/ros.h>

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <thread>

#include <cassie_irl/ResetEpisode.h>
#include <cassie_irl/SetGantry.h>
#include <cassie_irl/SetTerrain.h>
#include "cassie_irl/gait/reference_trajectory.h"
#include "cassie_irl/hw/sim_robot.h"
#include "cassie_irl/ros/conversions.h"
#include "cassie_irl/ros/robot_side.h"
#include "cassie_irl/sim/motor_command_limits.h"

namespace cassie_irl::graph {

struct SimBridgeConfig {
  std::string mode = "lockstep";  // lockstep | realtime
  sim::SimConfig sim;
  // the robot side (robot_side.h): target intake and its limits, the realtime command watchdog
  // (realtime/command_timeout: s without a valid PD target -> damping), the ecosystem topics
  RobotSideConfig robot;
  double target_timeout = 0.1;          // lockstep: s (wall) to wait for the matching PD target
  int wait_for_subscribers = 1;         // lockstep: start once state has this many subscribers and
                                        // pd_target a publisher (0: start at once)
  double realtime_factor = 0.0;         // lockstep: pace simulated time at this x wall time (0: flat out)
  double physics_rate = 2000.0;         // realtime: PD-loop ticks per second (wall clock)
  bool realtime_priority = false;       // realtime: the loop under SCHED_FIFO 80 (needs CAP_SYS_NICE)
  int io_priority = 0;                  // realtime: 1-79, the node's other threads (roscpp's target
                                        // intake, timers) under SCHED_FIFO at this priority (0: off)
  std::uint64_t max_episode_steps = 0;  // 0: no time limit
  double fall_height = 0.55;            // m: pelvis this low above the terrain under it ends the episode
                                        // (not on the gantry)
  bool auto_reset = true;               // start a new episode after a done state
  double release_after = -1.0;          // s of episode time after which the gantry lets go (< 0: never)
  std::string reference_trajectory;     // non-empty: episodes start on this reference (imitation
                                        // policies and their demonstrations), off the gantry
  int reference_phase = 0;              // the sample of the reference an episode starts on
  std::uint64_t max_control_steps = 0;  // lockstep: stop stepping after this many control
                                        // periods in all (0: run until shutdown)
  bool publish_clock = true;            // lockstep: /clock from simulated time
  int terrain_marker_stride = 2;
};

// reads the node's private parameters: ~sim_config (a CassieSim YAML file, package-relative) then
// the overrides in config/sim_bridge.yaml; throws ConfigError naming the parameter
SimBridgeConfig loadSimBridgeConfig(const ::ros::NodeHandle& pnh);

class SimBridge {
 public:
  // nh: the topics' namespace; pnh: private parameters. Throws ConfigError / ModelError.
  SimBridge(::ros::NodeHandle nh, ::ros::NodeHandle pnh);
  ~SimBridge();
  // starts the simulation thread
  void start();
  void stop();

 private:
  struct Request {
    std::function<void()> work;
    std::promise<void>* done;
  };

  void lockstepLoop();
  void realtimeLoop();
  // lockstep: a checked target from the robot side's intake, matched against the state it answers
  void onLockstepTarget(const PDTarget& msg, const sim::MotorCommand& t, const ::ros::WallTime& received);
  bool onReset(ResetEpisode::Request& req, ResetEpisode::Response& res);
  bool onSetTerrain(SetTerrain::Request& req, SetTerrain::Response& res);
  bool onSetGantry(SetGantry::Request& req, SetGantry::Response& res);
  // runs work on the simulation thread between steps; false on timeout
  bool runOnSimThread(std::function<void()> work, double timeout_s);
  void drainRequests();

  void startEpisode(const sim::ResetOptions& options);
  void publishState(const ::ros::Time& stamp);
  void publishTerrain(const ::ros::Time& stamp);
  void endOfStepChecks(sim::StepStatus status);

  ::ros::NodeHandle nh_, pnh_;
  SimBridgeConfig config_;
  std::unique_ptr<sim::CassieSim> sim_;
  std::unique_ptr<gait::ReferenceTrajectory> reference_;
  std::unique_ptr<RobotSide> side_;

  ::ros::Publisher clock_pub_, terrain_pub_;
  ::ros::ServiceServer reset_srv_, terrain_srv_, gantry_srv_;

  std::thread thread_;
  std::atomic<bool> running_{false};

  // episode bookkeeping (sim thread)
  std::atomic<std::uint64_t> episode_{0};
  std::uint64_t step_ = 0;
  std::uint64_t stepped_ = 0;  // control periods integrated since start (all episodes)
  bool sim_started_ = false;
  bool restarted_ = false;  // a new episode began: its first state is due
  std::uint64_t terrain_seed_ = 0;
  StateMeta meta_;
  double sim_clock_ = 0.0;  // s of simulated time since start, monotonic across episodes
  bool released_ = false;

  // lockstep: the answer to the state just published
  std::mutex target_mutex_;
  std::condition_variable target_cv_;
  sim::MotorCommand latest_target_;
  bool target_fresh_ = false;
  // the terrain map's half extents (m), which reset_episode placements must lie within
  double map_half_x_ = 0.0, map_half_y_ = 0.0;
  std::uint64_t expect_episode_ = 0, expect_step_ = 0;
  ::ros::WallTime state_sent_;

  std::mutex request_mutex_;
  std::deque<Request> requests_;
  // a service request waits for the sim thread: it wakes the lockstep wait for a target, so that
  // reset_episode is answered while the bridge waits for a learner that asks for it
  std::atomic<bool> requests_waiting_{false};
};

}  // namespace cassie_irl::graph
