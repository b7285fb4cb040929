// ipmd_trainer: stage two in the graph. Reads the expert's demonstrations from a bag
// (~demonstrations, recorded by launch/demonstrations.launch), trains IPMD with in-process
// environments (rl/imitation_irl.h, config ~config), and at every checkpoint publishes the
// reward and policy weights, versioned and latched, as NetworkWeights on ~reward_topic and
// ~policy_topic; reward_net switches to each new reward version. Checkpoints and resume as
// train_sac (out_dir); Ctrl-C ends the run with a checkpoint.
//
// Parameters: config (config/ipmd_cassie.yaml), demonstrations (bag, required), out_dir and
// steps (override the config's learner.out_dir / total_steps when set), resume (true; a folder
// holding a run is resumed, never overwritten), restart (false; true removes the run first),
// reward_topic (/ipmd/reward_weights), policy_topic (/ipmd/policy_weights), and the reader's
// trajectory / start_phase (the reference the expert tracked; action_scale from the env config),
// source: inprocess (default, the fast path) | graph (the agent acts through a lockstep
// sim_bridge at bridge_ns, graph::GraphSource; launch it as launch/sac_trainer.launch does; or
// through actor groups on any hosts: groups, discover_wait, min_groups, drop_after, as
// sac_trainer, graph::makeGraphSource; acting: central (the trainer acts for the groups) | local (each
// group's policy node samples the actor published on actor_topic, /ipmd/actor_weights, every
// weights_every samples, as sac_trainer's).
#include <memory>
#include <sstream>

#include "cassie_irl/common/provenance.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/rl/imitation_irl.h"
#include "cassie_irl/ros/demonstrations.h"
#include "cassie_irl/ros/trainer_node.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;

int main(int argc, char** argv) {
  return graph::runTrainerNode(argc, argv, "ipmd_trainer", [&](ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    graph::ParamReader p(pnh);
    graph::TrainerParams tp;
    tp.config = "config/ipmd_cassie.yaml";
    std::string bag, reward_topic = "/ipmd/reward_weights", policy_topic = "/ipmd/policy_weights";
    std::string source_kind = "inprocess";
    graph::GraphSourceConfig gc;
    graph::DemonstrationReaderConfig reader;
    graph::readTrainerParams(p, tp);
    p.read("demonstrations", bag);
    p.read("reward_topic", reward_topic);
    p.read("policy_topic", policy_topic);
    env::StreamViewFiles files = graph::streamViewFiles(reader);  // action_scale: the env config's, below
    graph::readStreamViewParams(p, files, false);
    reader.trajectory = files.trajectory;
    reader.start_phase = files.start_phase;
    p.read("source", source_kind);
    p.require(source_kind == "inprocess" || source_kind == "graph", "source", "inprocess or graph");
    p.require(!bag.empty(), "demonstrations",
              "a bag of expert episodes (record one with launch/demonstrations.launch)");

    rl::ImitationIrlConfig c = rl::loadImitationIrlConfig(sim::resolvePath(tp.config));
    graph::applyTrainerParams(tp, c.learner, "results/ipmd_graph");
    reader.action_scale = env::loadImitationEnvConfig(sim::resolvePath(c.env_config)).action_scale;

    graph::DemonstrationStats stats;
    const rl::ReplayBuffer demos = graph::readDemonstrations(bag, reader, &stats);
    ROS_INFO_STREAM("ipmd_trainer: " << stats.transitions << " expert transitions from " << stats.episodes
                                     << " episodes of " << bag);

    graph::WeightsPublisher reward_pub(nh, reward_topic, "reward", "ipmd_trainer");
    graph::WeightsPublisher policy_pub(nh, policy_topic, "policy", "ipmd_trainer");
    ros::AsyncSpinner spinner(1);
    spinner.start();
    auto publish = [&](const rl::IrlCheckpoint& k) {
      reward_pub.publish(k.version, static_cast<std::uint64_t>(k.steps), k.reward_file);
      policy_pub.publish(k.version, static_cast<std::uint64_t>(k.steps), k.policy_file);
    };
    std::unique_ptr<rl::SampleSource> graph_source;
    if (source_kind == "graph") {
      gc.env_config = c.env_config;
      gc.start_phase = reader.start_phase;
      graph::readActing(p, gc);
      if (gc.local_acting) {
        std::ostringstream scale;
        scale << reader.action_scale;
        graph::publishActorForGroups(nh, graph::readActorPublication(p, "/ipmd/actor_weights"), "ipmd_trainer",
                                     scale.str(), "ipmd_trainer " + tp.config + " (commit " + gitCommit() + ")",
                                     c.learner);
      }
      graph_source = graph::makeGraphSource(nh, p, gc, "ipmd_trainer");
    }
    ROS_INFO_STREAM("ipmd_trainer parameters:\n" << p.log());
    const rl::ImitationIrlResult r =
        rl::trainImitationIrl(c, demos, commandLine(argc, argv), publish, graph_source.get());
    ROS_INFO_STREAM("ipmd_trainer: done, " << r.train.steps << " samples; IRL agent on the true r_I: return "
                                           << r.final_eval.mean_return << ", length " << r.final_eval.mean_length);
    spinner.stop();
  });
}
