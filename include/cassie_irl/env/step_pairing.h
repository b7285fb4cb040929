// Control steps from a stream of states and PD targets: the one pairer of the project, used by
// the nodes that score or explain what the policy did (reward_net, feature_attribution, through
// ros/step_pairer.h) and by the demonstration bag reader (ros/demonstrations.h). ROS-free.
//
// Step k of episode e is (state (e, k), the PD target answering it, state (e, k + 1)). The pairer
// takes states and targets in arrival order (the two topics interleave in any order) and hands
// each step to the callback once, as soon as its three parts are held. The rules:
//  - pairing is by (episode, step): a state of another episode or a step further on never
//    completes step k (an episode ended mid-way by a reset leaves its last step incomplete);
//  - a state marked done is its episode's last: no step starts from it (a target answering it
//    is dropped, counted in answered_done; the done state is held until pruned to recognise it);
//  - duplicates: a second message for a held key replaces the first (the last wins); a state or
//    target of a step already handed on is dropped (counted in duplicates), so no step is handed
//    on twice;
//  - restart: a state of step 0 that arrives after a newer state ((episode, step) order) means
//    the source started over (a respawned bridge numbering episodes from 0 again, a bag played
//    again): everything held and the record of steps handed on are dropped (counted in restarts);
//  - bounded memory: at most `keep` states, `keep` targets and `keep` handed-on keys are held;
//    beyond that the oldest ((episode, step) order) go, so a lost message costs one step, not
//    memory (keep = 0: unbounded, for a bag read to its end).
// Damping targets (the safety fallback) and malformed messages are the callers' to filter: the
// pairer sees policy actions and well-formed states only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "cassie_irl/sim/cassie_sim.h"
#include "cassie_irl/sim/motor_model.h"

namespace cassie_irl::env {

// one state of the stream (a CassieState)
struct StreamState {
  std::uint64_t episode = 0, step = 0;
  sim::SensorSnapshot snapshot;
  bool done = false;             // the last state of its episode
  std::uint8_t done_reason = 0;  // why (CassieState::DONE_*)
  std::uint64_t stamp_ns = 0;    // header stamp (ns)
};

// one PD target of the stream (a PDTarget in control mode), answering state (episode, step)
struct StreamTarget {
  std::uint64_t episode = 0, step = 0;
  sim::MotorCommand command;
};

// one control step: state k, the PD target answering it, state k + 1
struct ControlStep {
  std::uint64_t episode = 0, step = 0;  // k
  sim::SensorSnapshot state, next_state;
  sim::MotorCommand target;
  std::uint64_t stamp_ns = 0;       // header stamp of state k (ns)
  std::uint64_t next_stamp_ns = 0;  // header stamp of state k + 1 (ns)
  bool next_done = false;           // state k + 1 ends the episode, and why (CassieState::DONE_*)
  std::uint8_t next_done_reason = 0;
};

struct StepPairingStats {
  std::uint64_t states = 0, targets = 0;  // taken (held or used), duplicates of held ones not counted twice
  std::uint64_t steps = 0;                // handed on
  std::uint64_t duplicates = 0;           // messages of a step already handed on, dropped
  std::uint64_t answered_done = 0;        // targets answering an episode's last state, dropped
  std::uint64_t restarts = 0;             // times the source started over
};

class StepPairer {
 public:
  using Key = std::pair<std::uint64_t, std::uint64_t>;  // (episode, step)
  using OnStep = std::function<void(const ControlStep&)>;
  static constexpr std::size_t kDefaultKeep = 64;

  // on_step is called from addState / addTarget for each step they complete
  explicit StepPairer(OnStep on_step, std::size_t keep = kDefaultKeep);

  void addState(const StreamState& s);
  void addTarget(const StreamTarget& t);

  // the held targets whose state has not arrived, in (episode, step) order (at the end of a
  // bag: targets answering no recorded state)
  std::vector<Key> targetsWithoutState() const;
  const StepPairingStats& stats() const { return stats_; }

 private:
  void completeIfReady(const Key& k);
  void startOver();
  template <typename Container>
  void prune(Container& c);

  OnStep on_step_;
  std::size_t keep_;
  std::map<Key, StreamState> states_;
  std::map<Key, sim::MotorCommand> targets_;
  std::set<Key> handed_on_;  // steps already given to on_step_
  bool any_state_ = false;
  Key newest_state_{0, 0};
  StepPairingStats stats_;
};

}  // namespace cassie_irl::env
