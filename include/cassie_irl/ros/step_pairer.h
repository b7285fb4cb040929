// The state and pd_target topics into the one pairer (env/step_pairing.h), for the nodes that
// score or explain what the policy did (reward_net, feature_attribution): each message is read
// into the core types and handed to env::StepPairer, whose rules decide the steps; each complete
// step (state k, the PD target answering it, state k + 1) goes to the callback once. Here, before
// the pairer: damping targets (the safety fallback) are no policy action and are skipped; a
// malformed state or target is dropped with a throttled warning.
#pragma once

#include <cassie_irl/CassieState.h>
#include <cassie_irl/PDTarget.h>
#include <ros/ros.h>

#include <functional>
#include <string>

#include "cassie_irl/env/step_pairing.h"
#include "cassie_irl/ros/wire_checked.h"

namespace cassie_irl::graph {

// a CassieState as the pairer takes it; false with *error when the message is malformed
bool readStreamState(const CassieState& msg, env::StreamState& s, std::string* error);
// a PDTarget as the pairer takes it (whatever its mode); false with *error when malformed
bool readStreamTarget(const PDTarget& msg, env::StreamTarget& t, std::string* error);
// a stamp of the pairer (ns) as a ROS time, exactly
inline ::ros::Time rosTime(std::uint64_t stamp_ns) { return ::ros::Time().fromNSec(stamp_ns); }

class StepStream {
 public:
  // `who` names the node in warnings
  StepStream(std::string who, std::function<void(const env::ControlStep&)> on_step);

  // bytes that are no message of the type (wire_checked.h) are dropped and counted as rejected
  void onState(const wire::CheckedPtr<CassieState>& checked);
  void onTarget(const wire::CheckedPtr<PDTarget>& checked);
  std::uint64_t rejected() const { return rejected_; }
  const env::StepPairingStats& stats() const { return pairer_.stats(); }

 private:
  std::string who_;
  env::StepPairer pairer_;
  std::uint64_t rejected_ = 0;
};

}  // namespace cassie_irl::graph
