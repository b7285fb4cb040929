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
// sim_bridge at bridge_ns, graph::GraphSource; launch it as launch/sac_trainer.launch does).
#include <cassie_irl/NetworkWeights.h>
#include <ros/ros.h>

#include <atomic>
#include <csignal>
#include <fstream>
#include <sstream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/files.h"
#include "cassie_irl/common/provenance.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/rl/imitation_irl.h"
#include "cassie_irl/ros/demonstrations.h"
#include "cassie_irl/ros/conversions.h"
#include "cassie_irl/ros/graph_source.h"
#include "cassie_irl/ros/params.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;

namespace {

std::atomic<bool> interrupted{false};

std::string readFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "ipmd_trainer", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, [](int) { interrupted = true; });
  std::signal(SIGTERM, [](int) { interrupted = true; });  // roslaunch's escalation: still a checkpoint
  reportFileSizeLimitAsError();
  ros::NodeHandle nh, pnh("~");
  try {
    graph::ParamReader p(pnh);
    std::string config = "config/ipmd_cassie.yaml", bag, out_dir;
    std::string reward_topic = "/ipmd/reward_weights", policy_topic = "/ipmd/policy_weights";
    int steps = 0;
    bool resume = true, restart = false;
    std::string source_kind = "inprocess";
    graph::GraphSourceConfig gc;
    graph::DemonstrationReaderConfig reader;
    p.read("config", config);
    p.read("demonstrations", bag);
    p.read("out_dir", out_dir);
    p.read("steps", steps);
    p.read("resume", resume);
    p.read("restart", restart);
    p.read("reward_topic", reward_topic);
    p.read("policy_topic", policy_topic);
    env::StreamViewFiles files = graph::streamViewFiles(reader);  // action_scale: the env config's, below
    graph::readStreamViewParams(p, files, false);
    reader.trajectory = files.trajectory;
    reader.start_phase = files.start_phase;
    p.read("source", source_kind);
    p.read("bridge_ns", gc.ns);
    p.require(source_kind == "inprocess" || source_kind == "graph", "source", "inprocess or graph");
    ROS_INFO_STREAM("ipmd_trainer parameters:\n" << p.log());
    p.require(!bag.empty(), "demonstrations", "a bag of expert episodes (record one with launch/demonstrations.launch)");

    rl::ImitationIrlConfig c = rl::loadImitationIrlConfig(sim::resolvePath(config));
    if (!out_dir.empty()) c.learner.out_dir = out_dir;
    if (steps > 0) c.learner.total_steps = steps;
    c.learner.resume = resume;
    c.learner.restart = restart;
    c.learner.out_dir = sim::resolvePath(c.learner.out_dir);
    c.learner.stop_requested = [] { return interrupted.load() || !ros::ok(); };
    reader.action_scale = env::loadImitationEnvConfig(sim::resolvePath(c.env_config)).action_scale;

    graph::DemonstrationStats stats;
    const rl::ReplayBuffer demos = graph::readDemonstrations(bag, reader, &stats);
    ROS_INFO_STREAM("ipmd_trainer: " << stats.transitions << " expert transitions from " << stats.episodes
                                     << " episodes of " << bag);

    ros::Publisher reward_pub = nh.advertise<NetworkWeights>(reward_topic, 1, true);
    ros::Publisher policy_pub = nh.advertise<NetworkWeights>(policy_topic, 1, true);
    ros::AsyncSpinner spinner(1);
    spinner.start();
    auto publish = [&](const rl::IrlCheckpoint& k) {
      for (const auto& [pub, kind, file] : {std::make_tuple(&reward_pub, "reward", k.reward_file),
                                            std::make_tuple(&policy_pub, "policy", k.policy_file)}) {
        const ros::Time stamp = ros::Time::now();
        NetworkWeights w;
        graph::createNetworkWeightsMsg(kind, k.version, static_cast<std::uint64_t>(k.steps), readFile(file), stamp, w);
        pub->publish(w);
      }
      ROS_INFO_STREAM("ipmd_trainer: published weights version " << k.version << " at " << k.steps << " samples");
    };
    std::unique_ptr<graph::GraphSource> graph_source;
    if (source_kind == "graph") {
      gc.env_config = c.env_config;
      gc.start_phase = reader.start_phase;
      graph_source = std::make_unique<graph::GraphSource>(nh, gc);
    }
    const rl::ImitationIrlResult r = rl::trainImitationIrl(c, demos, commandLine(argc, argv), publish, graph_source.get());
    ROS_INFO_STREAM("ipmd_trainer: done, " << r.train.steps << " samples; IRL agent on the true r_I: return "
                                           << r.final_eval.mean_return << ", length " << r.final_eval.mean_length);
    spinner.stop();
    return 0;
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("ipmd_trainer: " << e.what());
    return 1;
  }
}
