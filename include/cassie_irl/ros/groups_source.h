// Actor groups as one sample source: N lockstep sim_bridges, each in its own namespace (on this
// host or another; launch/actor_groups*.launch), stepped at once by the learner, which acts for
// all of them in one batch (central acting: every transition comes from the current stochastic
// policy, as in process, and each group's stream is the one graph::GraphSource gives alone).
//
// Each step answers every active group's state, then takes every group's next state. A group
// whose bridge does not answer within drop_after seconds (it died, stalled or its host went away)
// is dropped with a warning: its slot's transitions are marked invalid (rl::SampleSource::valid)
// and the others go on. A dropped group rejoins, with a warning, as soon as states come from its
// namespace again (a respawned sim_bridge): from its newest state, in a fresh episode. When no
// group is up, step() waits up to a second and returns with nothing valid, so that the learner
// can still be stopped.
//
// Each group's terrain, seeds and physics are its bridge's own parameters; the rewards are the
// env config's (GraphSource). Per-group counts go out as diagnostic_msgs on /diagnostics.
//
// With graph.local_acting each group's own policy node acts instead (sampling the actor the
// trainer publishes; GraphSource above): the groups step at their own pace, each step takes every
// group's next transition with the action its policy took (actionsTaken()), and a transition the
// policy did not answer (damping before the first weights, a gap) is invalid.
#pragma once

#include <ros/ros.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cassie_irl/ros/graph_source.h"

namespace cassie_irl::graph {

struct GroupsSourceConfig {
  std::vector<std::string> namespaces = {"/cassie"};  // one per group, each a lockstep sim_bridge
  GraphSourceConfig graph;           // env_config, start_phase and the first state's timeout; ns is set per group
  double drop_after = 5.0;           // s (wall) without the next state before a group is dropped
  std::string node = "sac_trainer";  // the diagnostics' name prefix
};

// the namespaces under which a cassie_irl/CassieState topic named `state` is advertised now
// (sorted): the groups a trainer started with `groups: auto` finds
std::vector<std::string> discoverGroups();

struct GroupStatus {
  std::string ns;
  bool active = false;
  std::uint64_t transitions = 0;  // valid transitions taken from this group
  std::uint64_t unanswered = 0;   // local acting: transitions without the policy's action (damping, gaps)
  std::uint64_t drops = 0, rejoins = 0;
};

class GroupsSource : public rl::SampleSource {
 public:
  // subscribes for every group on nh (needs a spinner, as GraphSource). Throws ConfigError on a
  // bad env config, an empty or repeated namespace list
  GroupsSource(::ros::NodeHandle nh, const GroupsSourceConfig& config);

  int numEnvs() const override { return static_cast<int>(groups_.size()); }
  int obsDim() const override { return env::kObsDim; }
  int actDim() const override { return env::kActDim; }
  // waits for every group's first state (config.graph.state_timeout each); the groups that do not
  // come are dropped and may join later. Throws SimulationError when none comes
  void reset() override;
  void step(const std::vector<double>& actions) override;
  const std::vector<double>& obs() const override { return obs_; }
  const std::vector<double>& finalObs() const override { return final_obs_; }
  const std::vector<double>& rewards() const override { return rewards_; }
  const std::vector<char>& terminated() const override { return terminated_; }
  const std::vector<char>& truncated() const override { return truncated_; }
  const std::vector<char>* valid() const override { return &valid_; }
  const std::vector<double>* actionsTaken() const override { return config_.graph.local_acting ? &taken_ : nullptr; }

  std::vector<GroupStatus> status() const { return status_; }

 private:
  void drop(std::size_t g, const std::string& why);
  void tryRejoin(std::size_t g);
  void copyOut(std::size_t g, bool with_step);
  void publishDiagnostics(bool force);

  GroupsSourceConfig config_;
  std::vector<std::unique_ptr<GraphSource>> groups_;
  std::vector<GroupStatus> status_;
  std::vector<double> obs_, final_obs_, rewards_, taken_;
  std::vector<char> terminated_, truncated_, valid_;
  ::ros::Publisher diagnostics_;
  ::ros::WallTime last_diagnostics_;
};

}  // namespace cassie_irl::graph
