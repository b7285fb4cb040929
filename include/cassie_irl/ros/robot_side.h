// The robot side of the graph, written once for every robot behind it: sim_bridge's simulation and
// the UDP driver's Cassie differ only in their hw::RobotInterface (include/cassie_irl/hw/
// robot_interface.h), as ros_control's fake and real robots differ only in their RobotHW.
//
//   state publishing  CassieState on state, and from it joint_states, imu, odom, the foot
//                     wrenches, /tf and the CoM marker (conversions.h), every n-th state
//   target intake     pd_target (PDTarget): only from ~accept_targets_from (others dropped and
//                     counted: foreign_targets), every value checked (readPdTargetMsg, then
//                     sim::checkMotorCommand against ~target_limits; refused ones counted:
//                     rejected_targets, never applied, the last valid one stays)
//   the realtime loop runRealtime(): per tick of the robot's PD loop read(), the newest accepted
//                     target, the command watchdog (no valid target for command_timeout -> the
//                     damping command until targets return), write(); a state every control
//                     period. A silent robot is sent nothing; a faulty reading gets damping.
//   figures           ~stats (BridgeStats, 1 Hz) and /diagnostics (diagnostic_msgs, 1 Hz, the
//                     robot's own key-values beside the loop's)
//
// Parameters (private, read by readRobotSideConfig): accept_targets_from, target_limits/*,
// <command timeout key>, publish_ecosystem, ecosystem_decimation.
#pragma once

#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "cassie_irl/hw/robot_interface.h"
#include "cassie_irl/ros/conversions.h"
#include "cassie_irl/ros/params.h"
#include "cassie_irl/ros/wire_checked.h"
#include "cassie_irl/sim/motor_command_limits.h"

namespace cassie_irl::graph {

struct RobotSideConfig {
  std::string mode = "realtime";    // reported in ~stats: lockstep | realtime | hardware
  double command_timeout = 0.05;    // s (wall) without a valid PD target -> damping (realtime loop)
  std::string accept_targets_from;  // resolved node name whose targets are applied (empty: any)
  // the scalar bounds of sim::MotorCommandLimits (the joint ranges come from the model) and the
  // feed-forward bound as a multiple of each motor's output torque limit
  sim::MotorCommandLimits target_limits;
  double max_torque_scale = 3.0;
  bool publish_ecosystem = true;  // joint_states, imu, odom, wrenches, tf, CoM marker
  int ecosystem_decimation = 1;   // publish those every n-th state
};

// reads the robot side's parameters into c (keeping c's values as defaults); command_timeout_key
// names the watchdog's parameter (sim_bridge: realtime/command_timeout); throws ConfigError
void readRobotSideConfig(ParamReader& p, const std::string& command_timeout_key, RobotSideConfig& c);

class RobotSide {
 public:
  // what happens to a target that passed the intake (lockstep: sim_bridge's step matching); the
  // default puts it in the realtime loop's mailbox. Runs on a subscriber thread.
  using TargetHandler =
      std::function<void(const PDTarget& msg, const sim::MotorCommand& target, const ::ros::WallTime& received)>;

  // nh: the topics' namespace; pnh: the node's private one (~stats). The model gives the joint
  // ranges of the target limits. who: the node's name in log lines. Throws ConfigError.
  RobotSide(::ros::NodeHandle nh, ::ros::NodeHandle pnh, RobotSideConfig config, const mjModel* model,
            const model::CassieIndex& index, std::string who, TargetHandler handler = {});
  ~RobotSide();
  RobotSide(const RobotSide&) = delete;
  RobotSide& operator=(const RobotSide&) = delete;

  const RobotSideConfig& config() const { return config_; }
  ::ros::Subscriber& targetSubscriber() { return target_sub_; }
  ::ros::Publisher& statePublisher() { return state_pub_; }

  // publishes the state (and the ecosystem every ecosystem_decimation-th state); the robot's loop
  // thread. Returns the message sent.
  const CassieState& publishState(const sim::SensorSnapshot& s, const StateMeta& meta);

  // the realtime loop's mailbox: the newest accepted target since the last call
  bool takeTarget(sim::MotorCommand& out);

  // hooks of the realtime loop, all on the loop thread and all optional
  struct Hooks {
    // before each tick's command (sim_bridge: services' requests, the gantry's release); true when
    // an episode restarted there: its first state was published by the hook, the control period
    // restarts and the watchdog counts it as a valid target
    std::function<bool()> before_write;
    // after each write: true when the control period must end now (the physics diverged)
    std::function<bool()> end_period_now;
    // the meta of a state at the end of a control period (meta.step already advanced; episode,
    // done fields are the hook's)
    std::function<void(StateMeta&)> period_meta;
    // after the state of a control period went out
    std::function<void(const StateMeta&)> after_publish;
    // a robot that begins (or comes back after a silence of restart_silence s or more: it was
    // restarted) starts a new episode: its first reading goes out at once as step 0 of it (the
    // driver; sim_bridge publishes its own). A shorter silence continues the episode.
    bool publish_first_reading = false;
    double restart_silence = 0.5;
  };
  // runs the robot's PD loop until running turns false or ROS shuts down; never throws from a tick
  void runRealtime(hw::RobotInterface& robot, const std::atomic<bool>& running, Hooks hooks);

  // figures of loops that are not runRealtime (sim_bridge's lockstep)
  void countMissed();
  void countStale();
  void countPhysics(std::uint64_t ticks);
  void addRoundTrip(double us);

  // the robot whose link figures and diagnostics go out with the figures (nullptr: none)
  void setRobot(hw::RobotInterface* robot);

 private:
  // through the wire-layout check (ros/wire_checked.h): a garbled length prefix is refused before
  // roscpp would allocate for it
  void onTarget(const ::ros::MessageEvent<wire::WireChecked<PDTarget> const>& event);
  void publishFigures();

  ::ros::NodeHandle nh_, pnh_;
  RobotSideConfig config_;
  std::string who_;
  TargetHandler handler_;

  ::ros::Publisher state_pub_, stats_pub_, diag_pub_, joint_pub_, imu_pub_, odom_pub_;
  ::ros::Publisher wrench_pub_[model::kNumLegs], com_pub_;
  ::ros::Subscriber target_sub_;
  ::ros::WallTimer stats_timer_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_;
  boost::shared_ptr<CassieState> state_msg_;

  // the mailbox
  std::mutex target_mutex_;
  sim::MotorCommand latest_target_;
  bool target_fresh_ = false;
  // the state the graph round trip is measured against (realtime: a target answering it)
  std::uint64_t sent_episode_ = 0, sent_step_ = 0;
  ::ros::WallTime sent_at_;
  bool answered_ = true;
  bool sent_done_ = false;      // the state sent last ends its episode (the next one follows at once)
  bool ever_answered_ = false;  // a state has been answered: from then on an unanswered one counts

  hw::RobotInterface* robot_ = nullptr;
  std::atomic<bool> damping_{false};

  // figures
  std::mutex stats_mutex_;
  std::uint64_t control_steps_ = 0, missed_ = 0, stale_ = 0, physics_steps_ = 0, watchdog_trips_ = 0;
  std::uint64_t rejected_ = 0, foreign_ = 0, silent_ = 0, faulty_ = 0, disabled_ticks_ = 0, unanswered_ = 0;
  std::uint64_t window_controls_ = 0, window_physics_ = 0;
  std::vector<double> window_rtt_us_, window_tick_us_, window_work_us_;
  double window_late_max_us_ = 0.0;
  ::ros::WallTime window_start_;
  std::uint64_t episode_ = 0;
  bool silent_now_ = false, motors_enabled_ = true;
};

}  // namespace cassie_irl::graph
