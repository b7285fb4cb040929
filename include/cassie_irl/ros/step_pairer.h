// Pairs a stream of states and PD targets into control steps, for the nodes that score or
// explain what the policy did (reward_net, feature_attribution): step k is complete once state k,
// the PD target answering it and state k + 1 have arrived, in any order; each complete step is
// handed to the callback once. Damping targets (the safety fallback) are no policy action and are
// skipped; a malformed state or target is dropped with a throttled warning. A bounded number of
// unmatched entries is kept, so a lost message costs one step, not memory.
#pragma once

#include <cassie_irl/CassieState.h>
#include <cassie_irl/PDTarget.h>
#include <ros/ros.h>

#include <functional>
#include <map>
#include <string>
#include <utility>

#include "cassie_irl/sim/cassie_sim.h"

namespace cassie_irl::graph {

class StepPairer {
 public:
  struct Step {
    std::uint64_t episode = 0, step = 0;  // k
    const sim::SensorSnapshot& state;     // state k
    const sim::MotorArray& target;        // the PD target positions answering it
    const sim::SensorSnapshot& next;      // state k + 1
    ::ros::Time next_stamp;               // header stamp of state k + 1
  };
  // `who` names the node in warnings
  StepPairer(std::string who, std::function<void(const Step&)> on_step);

  void onState(const CassieState::ConstPtr& msg);
  void onTarget(const PDTarget::ConstPtr& msg);
  std::uint64_t rejected() const { return rejected_; }

 private:
  void completeIfReady(std::uint64_t episode, std::uint64_t step);

  using Key = std::pair<std::uint64_t, std::uint64_t>;  // (episode, step)
  std::string who_;
  std::function<void(const Step&)> on_step_;
  std::map<Key, std::pair<sim::SensorSnapshot, ::ros::Time>> states_;
  std::map<Key, sim::MotorArray> targets_;
  std::uint64_t rejected_ = 0;
};

}  // namespace cassie_irl::graph
