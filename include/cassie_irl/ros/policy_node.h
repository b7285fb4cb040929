// policy: turns the state stream into PD targets through a control::Controller (a built-in mode
// or a network file), and owns the safety of the command it sends:
//   - every target is clamped to the URDF joint limits of the motor joints;
//   - a state with a non-finite value or wrong array sizes is rejected (throttled warning) and
//     answered with the damping command;
//   - when no state arrives for ~stale_timeout (wall clock), the damping command is sent at
//     ~watchdog_rate until states return.
// Topics: state (CassieState, in), pd_target (PDTarget). Parameters: config/policy.yaml.
// With ~weights_topic set (mode imitation), NetworkWeights of kind `policy` arriving there (a
// trainer's, latched) replace the network between two control steps; weights that do not parse
// or have other sizes are refused with a warning and the running network is kept. Without a
// policy_file it waits for the first weights, answering every state with the damping command.
// With ~explore (an actor group's policy node, launch/actor_group.launch acting:=local) it samples
// the stochastic actor the trainer publishes (output: squashed_gaussian) with seed ~explore_seed,
// so that the trainer learns from the transitions it collects. ~max_rate (Hz, 0: off; only with
// ~explore) holds each answer until 1/max_rate after the previous one: a lockstep actor group then
// steps no faster than that, and leaves the cores of its host to the learner.
// ~realtime_priority (1-99, 0: off) puts every thread of the node - roscpp's receive and spinner
// threads too - under SCHED_FIFO, so that a training job or a build on the same machine cannot
// delay an answer (as nodelets, the whole manager's); warned and ignored when the system refuses.
#pragma once

#include <ros/ros.h>

#include <atomic>
#include <memory>
#include <mutex>

#include <cassie_irl/NetworkWeights.h>

#include "cassie_irl/control/controller.h"
#include "cassie_irl/control/controller_factory.h"
#include "cassie_irl/ros/conversions.h"
#include "cassie_irl/ros/wire_checked.h"

namespace cassie_irl::graph {

struct PolicyNodeConfig {
  std::string mode = "stand";                  // control::controllerModes()
  std::string policy_file;                     // mode policy
  std::string sim_config = "config/sim.yaml";  // the standing posture
  std::string urdf = "urdf/cassie.urdf";       // joint limits
  double action_scale = 0.1;
  double phase_period = 0.8;
  std::string trajectory = "config/gait/walk.traj";  // mode imitation: the reference
  int start_phase = 0;          // mode imitation: the reference sample episodes start on (sim_bridge's reference_phase)
  double stale_timeout = 0.05;  // s wall clock without a state -> damping
  double watchdog_rate = 200.0;  // Hz: how often staleness is checked / damping re-sent
  double damping_kd_scale = 1.0;
  std::string weights_topic;  // mode imitation: NetworkWeights (kind policy) to pick up; empty: off
  bool explore = false;       // mode imitation: sample the stochastic actor (an actor group's policy)
  int explore_seed = 0;       // its random stream (each weights version draws its own from it)
  double max_rate = 0.0;      // Hz, answers at most this often (0: off; actor groups only, needs explore)
  int realtime_priority = 0;  // 1-99: every thread of the node under SCHED_FIFO at this priority (0: off)
};

PolicyNodeConfig loadPolicyNodeConfig(const ::ros::NodeHandle& pnh);

class PolicyNode {
 public:
  PolicyNode(::ros::NodeHandle nh, ::ros::NodeHandle pnh);

 private:
  // through the wire-layout check (ros/wire_checked.h): a garbled state is refused unallocated
  void onState(const boost::shared_ptr<const wire::WireChecked<CassieState>>& checked);
  void onWatchdog(const ::ros::WallTimerEvent&);
  void onWeights(const NetworkWeights::ConstPtr& msg);
  void sendDamping(const std_msgs::Header& header, std::uint64_t episode, std::uint64_t step);

  PolicyNodeConfig config_;
  std::unique_ptr<control::Controller> controller_;
  sim::MotorArray lower_{}, upper_{};
  ::ros::Subscriber state_sub_, weights_sub_;
  control::ControllerSpec spec_;
  std::uint32_t weights_version_ = 0;
  ::ros::Publisher target_pub_;
  ::ros::WallTimer watchdog_;

  std::mutex mutex_;
  sim::SensorSnapshot snapshot_;
  ::ros::WallTime last_state_;
  bool seen_state_ = false;
  bool stale_ = false;
  std::uint64_t last_episode_ = 0, last_step_ = 0;
  std_msgs::Header last_header_;
  std::uint64_t rejected_ = 0;
  ::ros::WallTime last_answer_;  // max_rate
};

}  // namespace cassie_irl::graph
