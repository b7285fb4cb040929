// What the trainer nodes (sac_trainer, ipmd_trainer) share: their main (signals that end the run
// with a checkpoint, a fatal error logged by name), the parameter block that chooses the learner
// run, and the WeightsPublisher that puts each exported network on its topic, versioned and
// latched, for the policy and reward_net nodes to switch to.
#pragma once

#include <ros/ros.h>

#include <cstdint>
#include <functional>
#include <iostream>
#include <memory>
#include <string>

#include "cassie_irl/rl/learner.h"
#include "cassie_irl/ros/groups_source.h"
#include "cassie_irl/ros/params.h"

namespace cassie_irl::graph {

// ~config, ~out_dir, ~steps, ~resume, ~restart
struct TrainerParams {
  std::string config;    // the training file (package-relative paths resolved)
  std::string out_dir;   // "" keeps the config's learner.out_dir
  int steps = 0;         // > 0 replaces the config's learner.total_steps
  bool resume = true;    // a folder holding a run is resumed, never overwritten
  bool restart = false;  // removes that run first
};

// reads the block into t (its values are the defaults); throws ConfigError naming a bad parameter
void readTrainerParams(ParamReader& p, TrainerParams& t);

// lays the parameters over the config's learner section: out_dir (resolved; default_out when
// neither names one), total_steps, resume, restart, and a stop requested by SIGINT / SIGTERM or
// a ROS shutdown
void applyTrainerParams(const TrainerParams& t, rl::LearnerConfig& lc, const std::string& default_out);

// The graph as the trainer's sample source (~source: graph): one lockstep sim_bridge at
// ~bridge_ns (GraphSource), or, when ~groups is set, actor groups (GroupsSource): ~groups a list
// of namespaces separated by commas or spaces ("/g0,/g1,/g2"), or "auto" (the namespaces with a
// CassieState `state` topic, looked up for ~discover_wait s until ~min_groups are seen);
// ~drop_after (5 s) without a group's next state drops it until it steps again. gc holds the
// env config and start phase; throws ConfigError naming a bad parameter
//
// ~acting: central (the default: the learner acts for every group, its actions go out as PD
// targets) | local (each group's policy node acts with the actor the trainer publishes; the
// trainer listens: GraphSourceConfig::local_acting). readActing reads it into gc.
void readActing(ParamReader& p, GraphSourceConfig& gc);
std::unique_ptr<rl::SampleSource> makeGraphSource(ros::NodeHandle& nh, ParamReader& p, const GraphSourceConfig& gc,
                                                  const std::string& node);
// true once SIGINT or SIGTERM reached a node run by runTrainerNode, or ROS is shutting down
bool trainerStopRequested();

// acting local: the learner's actor, stochastic (Sac::exportPolicyMlp(..., true), `output:
// squashed_gaussian`, written to lc.out_dir/actor_mlp.yaml), published versioned and latched on
// where.topic before the first sample and every where.every samples, for the groups' exploring policy nodes
// (LearnerConfig::on_publish, the updates paused). Versions go on from the run's actor_mlp.yaml.
// Defined at the end of this header: it calls into the learning library, which only the trainer
// nodes link (cassie_irl_ros does not).

// main() of a trainer node: ros::init without roscpp's SIGINT handler; SIGINT and SIGTERM
// (roslaunch's escalation) end the run with a checkpoint; a file-size limit is an error, not a
// kill; an exception from body is logged as fatal with the node's name and gives exit status 1
int runTrainerNode(int argc, char** argv, const std::string& name,
                   const std::function<void(ros::NodeHandle& nh, ros::NodeHandle& pnh)>& body);

// NetworkWeights of one kind ("policy" | "reward") on one topic, latched: publish() sends an
// exported network file with its version and the samples it was trained on
class WeightsPublisher {
 public:
  WeightsPublisher(ros::NodeHandle& nh, const std::string& topic, std::string kind, std::string node);
  // false (logged, nothing sent) when the file cannot be read: training goes on
  bool publish(std::uint32_t version, std::uint64_t trained_steps, const std::string& file);
  const std::string& topic() const { return topic_; }

 private:
  ros::Publisher pub_;
  std::string topic_, kind_, node_;
};

// ~actor_topic (default_topic) and ~weights_every (1000, > 0): where and how often
// publishActorForGroups publishes; throws ConfigError naming a bad parameter
struct ActorPublication {
  std::string topic;
  int every = 1000;
};
inline ActorPublication readActorPublication(ParamReader& p, const std::string& default_topic) {
  ActorPublication a{default_topic};
  p.read("actor_topic", a.topic);
  p.read("weights_every", a.every);
  p.require(a.every > 0, "weights_every", "> 0 samples");
  return a;
}

inline void publishActorForGroups(ros::NodeHandle& nh, const ActorPublication& where, const std::string& node,
                                  const std::string& action_scale, const std::string& trained_by,
                                  rl::LearnerConfig& lc) {
  const std::string& topic = where.topic;
  const long every = where.every;
  struct State {
    WeightsPublisher pub;
    std::uint32_t version = 0;
  };
  auto state = std::make_shared<State>(State{WeightsPublisher(nh, topic, "policy", node)});
  const std::string file = lc.out_dir + "/actor_mlp.yaml";
  state->version = lc.resume && !lc.restart ? rl::exportedVersion(file, &std::cerr) : 0;
  lc.publish_every = every;
  lc.on_publish = [state, file, action_scale, trained_by](const rl::Sac& sac, long trained) {
    ++state->version;
    sac.exportPolicyMlp(file,
                        {{"observation", "cassie_irl_imitation_v1 (env/imitation.h)"},
                         {"action_scale", action_scale},
                         {"version", std::to_string(state->version)},
                         {"trained_steps", std::to_string(trained)},
                         {"trained_by", trained_by}},
                        /*stochastic=*/true);
    state->pub.publish(state->version, static_cast<std::uint64_t>(trained), file);
  };
  ROS_INFO_STREAM(node << ": acting local: the actor goes out on " << topic << " every " << every << " samples");
}

}  // namespace cassie_irl::graph
