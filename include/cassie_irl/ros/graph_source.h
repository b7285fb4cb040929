// The ROS graph as a sample source for the learner (rl/learner.h SampleSource): the imitation
// MDP played through a lockstep sim_bridge. The learner's actions go out as PD targets answering
// the bridge's states (gait::referenceCommand on the reference the bridge started the episode
// on, clamped to the joint limits as ImitationEnv does); the next state gives the observation,
// r_I (env::ImitationStreamView) and the reward: the env config's weighted sum of reward terms
// (env/rewards.h: r_I alone for stage one, r_h, r_theta, r_v for the adaptation stage; the
// bridge then runs on the terrain and map of the in-process env's, a static map). Episodes end as in ImitationEnv: a
// fall (the bridge's `done`, its fall_height set to the env's min_height), r_I below min_reward (the source asks the
// bridge for a new episode through reset_episode), or the time limit (the bridge's episode/max_steps set to
// episode_steps: truncation). With the bridge on the reference at reference_phase = start_phase, noise off, and an
// ImitationEnv with random_phase false, the two sources give the same transitions for the same actions (rostest
// graph_source.test).
//
// One bridge = one environment. step() blocks until the bridge answers (lockstep), so the
// learner's pace is the graph's.
//
// With local_acting the bridge's own policy node acts (an actor group: sim_bridge + policy with
// ~explore, sampling the actor the trainer publishes) and this source only listens: it takes each
// state and the PD target that answered it from the group's topics, and gives the transition with
// the action that target holds, (target - a-hat) / action_scale (actionsTaken(); the learner
// stores it in place of its own). A state answered by the damping command (the node has no weights
// yet, or lost the stream) gives an invalid transition (lastValid()). The group runs at its own
// pace: states not taken yet wait (up to max_queue, then the oldest are dropped and the stream is
// joined again at the newest, an invalid transition).
#pragma once

#include <cassie_irl/CassieState.h>
#include <cassie_irl/PDTarget.h>
#include <ros/ros.h>

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>

#include "cassie_irl/env/imitation.h"
#include "cassie_irl/rl/learner.h"
#include "cassie_irl/ros/wire_checked.h"

namespace cassie_irl::graph {

struct GraphSourceConfig {
  std::string ns = "/cassie";                        // the bridge's namespace: state, pd_target, reset_episode
  std::string env_config = "config/imitation.yaml";  // action_scale, min_reward, episode_steps, r_I
  int start_phase = 0;                               // the bridge's episode/reference_phase
  double state_timeout = 10.0;                       // s (wall) to wait for a state before failing
  bool local_acting = false;                         // the group's policy node acts; this source listens (above)
  double target_timeout = 1.0;   // local acting: s (wall) to wait for the target answering a state already followed
  std::size_t max_queue = 4000;  // local acting: states held before the oldest are dropped
};

class GraphSource : public rl::SampleSource {
 public:
  // subscribes and advertises on nh; needs a spinner running (AsyncSpinner) for the callbacks.
  // Throws ConfigError on a bad env config or trajectory.
  GraphSource(::ros::NodeHandle nh, const GraphSourceConfig& config);

  int numEnvs() const override { return 1; }
  int obsDim() const override { return env::kObsDim; }
  int actDim() const override { return env::kActDim; }
  // waits for a state; starts a fresh episode unless the bridge is at step 0 of one. Throws
  // SimulationError when no state arrives within state_timeout (is sim_bridge running?)
  void reset() override;
  void step(const std::vector<double>& actions) override;  // send(actions) then receive()

  // the two halves of step(), so that several bridges step at once (graph::GroupsSource):
  // send answers the current state with actDim() actions in [-1, 1] (InvalidArgument when one
  // is not finite); receive blocks for the next state and fills the step's results (throws
  // SimulationError when none comes within state_timeout)
  void send(const double* actions);
  void receive();
  // a state is waiting to be taken (the bridge is up and stepping)
  bool stateWaiting();
  // after a drop (receive or reset threw): forget the states received so far, so that the bridge's
  // next one starts over (rejoin() then resumes from it)
  void forget();
  // joins the bridge again from the newest state waiting (a new episode unless it is at step 0);
  // false when no state is waiting. Throws SimulationError as reset() does
  bool rejoin();
  void setStateTimeout(double seconds) { config_.state_timeout = seconds; }
  // local acting: the action the group's policy took in the last step, and whether that step's
  // transition is real (false: answered by damping, no target seen, or a gap in the stream)
  const std::vector<double>* actionsTaken() const override { return config_.local_acting ? &taken_ : nullptr; }
  bool lastValid() const { return valid_[0] != 0; }
  const std::vector<char>* valid() const override { return config_.local_acting ? &valid_ : nullptr; }
  const std::string& ns() const { return config_.ns; }
  const std::vector<double>& obs() const override { return obs_; }
  const std::vector<double>& finalObs() const override { return final_obs_; }
  const std::vector<double>& rewards() const override { return rewards_; }
  const std::vector<char>& terminated() const override { return terminated_; }
  const std::vector<char>& truncated() const override { return truncated_; }

  const env::ImitationTerms& lastTerms() const { return terms_; }
  // every reward term of the last step and their weighted sum (the reward)
  const env::RewardBreakdown& lastRewards() const { return last_rewards_; }
  std::uint64_t episode() const { return current_.episode; }

 private:
  struct Received {
    sim::SensorSnapshot snapshot;
    std::uint64_t episode = 0, step = 0;
    bool done = false;
    std::uint8_t reason = 0;
    std_msgs::Header header;
  };
  struct Answer {
    std::uint64_t episode = 0, step = 0;
    bool damping = false;
    sim::MotorArray q{};
  };
  void onState(const wire::CheckedPtr<CassieState>& checked);
  void onTarget(const wire::CheckedPtr<PDTarget>& checked);  // local acting
  // the episode ends at the step before n, truncated with no reward (dropped states, or a reset the
  // source did not ask for), and goes on from n; valid: whether that cut transition is stored
  void cutShort(const Received& n, bool valid);
  // local acting: the target that answered (episode, step), waiting up to target_timeout
  bool takeAnswer(std::uint64_t episode, std::uint64_t step, Answer& out);
  Received next();  // the next state received (blocks)
  void answer(const Received& s, const sim::MotorCommand& t);
  // requests a new episode and returns its first state, answering any state met meanwhile
  Received restart(const Received& last);

  GraphSourceConfig config_;
  env::ImitationEnvConfig env_;
  std::unique_ptr<env::ImitationStreamView> view_;
  sim::MotorArray lower_{}, upper_{};
  ::ros::Publisher target_pub_;
  ::ros::Subscriber state_sub_, target_sub_;
  ::ros::ServiceClient reset_client_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Received> queue_;
  std::deque<Answer> answers_;  // local acting
  bool gap_ = false;            // local acting: states were dropped since the last receive
  Received current_;
  double applied_[env::kActDim] = {};  // the action the robot received, between send and receive
  std::vector<double> obs_, final_obs_, rewards_;
  std::vector<char> terminated_, truncated_, valid_;
  std::vector<double> taken_;
  env::ImitationTerms terms_;
  std::unique_ptr<env::RewardSum> sum_;
  env::RewardBreakdown last_rewards_;
};

}  // namespace cassie_irl::graph
