// sac_trainer: stage one with the ROS graph as the sample source. The learner acts through a
// lockstep sim_bridge (graph::GraphSource: its actions go out as PD targets, the bridge's states
// come back as observations and r_I), trains SAC as train_sac does (config ~config, out_dir,
// checkpoints and resume, Ctrl-C ends with a checkpoint), evaluates on an in-process copy of the
// MDP, and at every checkpoint publishes the deterministic policy, versioned and latched, as
// NetworkWeights (kind policy) on ~policy_topic, which a policy node with ~weights_topic runs.
//
// Parameters: config (config/sac_imitation.yaml), out_dir / steps (override the learner's),
// resume (true; a folder holding a run is resumed, never overwritten), restart (false; true
// removes the run first), bridge_ns (/cassie), start_phase (the bridge's episode/reference_phase),
// policy_topic (/sac/policy_weights). The bridge needs episode/reference_trajectory set to the
// env config's trajectory, episode/max_steps to its episode_steps and episode/fall_height to its
// min_height (launch/sac_trainer.launch sets them).
#include <cassie_irl/NetworkWeights.h>
#include <malloc.h>
#include <ros/ros.h>
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <csignal>
#include <fstream>
#include <sstream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/files.h"
#include "cassie_irl/common/provenance.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/ros/conversions.h"
#include "cassie_irl/ros/graph_source.h"
#include "cassie_irl/ros/params.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;

namespace {
std::atomic<bool> interrupted{false};
}  // namespace

int main(int argc, char** argv) {
  mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);  // as train_sac
  mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
  ros::init(argc, argv, "sac_trainer", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, [](int) { interrupted = true; });
  std::signal(SIGTERM, [](int) { interrupted = true; });  // roslaunch's escalation: still a checkpoint
  reportFileSizeLimitAsError();
  ros::NodeHandle nh, pnh("~");
  try {
    graph::ParamReader p(pnh);
    std::string config = "config/sac_imitation.yaml", out_dir, policy_topic = "/sac/policy_weights";
    int steps = 0;
    bool resume = true, restart = false;
    graph::GraphSourceConfig gc;
    p.read("config", config);
    p.read("out_dir", out_dir);
    p.read("steps", steps);
    p.read("resume", resume);
    p.read("restart", restart);
    p.read("bridge_ns", gc.ns);
    p.read("start_phase", gc.start_phase);
    p.read("policy_topic", policy_topic);
    ROS_INFO_STREAM("sac_trainer parameters:\n" << p.log());
    const std::string config_path = sim::resolvePath(config);
    rl::LearnerConfig lc = rl::loadLearnerConfig(config_path);
    const rl::SacConfig sc = rl::loadSacConfig(config_path);
    const YAML::Node root = YAML::LoadFile(config_path);
    gc.env_config = root["env_config"] ? root["env_config"].as<std::string>() : "config/imitation.yaml";
    if (!out_dir.empty()) lc.out_dir = out_dir;
    if (lc.out_dir.empty()) lc.out_dir = "results/sac_graph";
    lc.out_dir = sim::resolvePath(lc.out_dir);
    if (steps > 0) lc.total_steps = steps;
    lc.resume = resume;
    lc.restart = restart;
    lc.stop_requested = [] { return interrupted.load() || !ros::ok(); };

    ros::AsyncSpinner spinner(2);
    spinner.start();
    graph::GraphSource source(nh, gc);
    env::ImitationEnvConfig ec = env::loadImitationEnvConfig(sim::resolvePath(gc.env_config));
    ec.seed = 10000 + lc.seed;
    env::ImitationEnv eval_env(ec);
    rl::Sac sac(source.obsDim(), source.actDim(), sc);
    ros::Publisher policy_pub = nh.advertise<NetworkWeights>(policy_topic, 1, true);
    std::uint32_t version = 0;
    std::ostringstream scale;
    scale << ec.action_scale;
    const std::string policy_file = lc.out_dir + "/policy_mlp.yaml";
    auto publish = [&](long trained) {
      ++version;
      sac.exportPolicyMlp(policy_file, {{"observation", "cassie_irl_imitation_v1 (env/imitation.h)"},
                                        {"action_scale", scale.str()},
                                        {"version", std::to_string(version)},
                                        {"trained_steps", std::to_string(trained)},
                                        {"trained_by", "sac_trainer " + config + " (commit " + gitCommit() + ")"}});
      const ros::Time stamp = ros::Time::now();
      std::ifstream f(policy_file);
      std::stringstream text;
      text << f.rdbuf();
      NetworkWeights w;
      graph::createNetworkWeightsMsg("policy", version, static_cast<std::uint64_t>(trained), text.str(), stamp, w);
      policy_pub.publish(w);
      ROS_INFO_STREAM("sac_trainer: published policy version " << version << " at " << trained << " samples");
    };
    ROS_INFO_STREAM("sac_trainer: learning through the graph at " << gc.ns << " -> " << lc.out_dir);
    const rl::TrainResult r = rl::trainSac(source, sac, lc, [&](rl::Sac& s) {
      return rl::evaluatePolicy(s, eval_env, lc.eval_episodes);
    }, nullptr, publish);
    ROS_INFO_STREAM("sac_trainer: done, " << r.steps << " samples, " << r.updates << " updates, "
                                          << r.total_wall_seconds << " s in all");
    spinner.stop();
    return 0;
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("sac_trainer: " << e.what());
    return 1;
  }
}
