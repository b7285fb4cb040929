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
// policy_topic (/sac/policy_weights); groups, discover_wait, min_groups, drop_after: actor groups
// on any hosts instead of the one bridge (graph::makeGraphSource, launch/actor_groups.launch); acting
// (central: the learner acts for the groups | local: each group's policy node acts, sampling the
// stochastic actor published on actor_topic (/sac/actor_weights) before the first sample and every
// weights_every samples (1000); graph::publishActorForGroups). The bridge needs
// episode/reference_trajectory set to the env config's trajectory, episode/max_steps to its episode_steps and
// episode/fall_height to its min_height (launch/sac_trainer.launch sets them).
#include <malloc.h>
#include <yaml-cpp/yaml.h>

#include <sstream>

#include "cassie_irl/common/provenance.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/ros/trainer_node.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;

int main(int argc, char** argv) {
  mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);  // as train_sac
  mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
  return graph::runTrainerNode(argc, argv, "sac_trainer", [&](ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    graph::ParamReader p(pnh);
    graph::TrainerParams tp;
    tp.config = "config/sac_imitation.yaml";
    std::string policy_topic = "/sac/policy_weights";
    graph::GraphSourceConfig gc;
    graph::readTrainerParams(p, tp);
    p.read("start_phase", gc.start_phase);
    p.read("policy_topic", policy_topic);
    graph::readActing(p, gc);
    const graph::ActorPublication actor = graph::readActorPublication(p, "/sac/actor_weights");
    const std::string config_path = sim::resolvePath(tp.config);
    rl::LearnerConfig lc = rl::loadLearnerConfig(config_path);
    const rl::SacConfig sc = rl::loadSacConfig(config_path);
    const YAML::Node root = YAML::LoadFile(config_path);
    gc.env_config = root["env_config"] ? root["env_config"].as<std::string>() : "config/imitation.yaml";
    graph::applyTrainerParams(tp, lc, "results/sac_graph");

    ros::AsyncSpinner spinner(2);
    spinner.start();
    const std::unique_ptr<rl::SampleSource> source_ptr = graph::makeGraphSource(nh, p, gc, "sac_trainer");
    ROS_INFO_STREAM("sac_trainer parameters:\n" << p.log());
    rl::SampleSource& source = *source_ptr;
    env::ImitationEnvConfig ec = env::loadImitationEnvConfig(sim::resolvePath(gc.env_config));
    ec.seed = 10000 + lc.seed;
    env::ImitationEnv eval_env(ec);
    rl::Sac sac(source.obsDim(), source.actDim(), sc);
    graph::WeightsPublisher policy_pub(nh, policy_topic, "policy", "sac_trainer");
    std::ostringstream scale;
    scale << ec.action_scale;
    const std::string policy_file = lc.out_dir + "/policy_mlp.yaml";
    // a resumed run's versions go on from its last export (the policy node shows the newest)
    std::uint32_t version = lc.resume && !lc.restart ? rl::exportedVersion(policy_file, &std::cerr) : 0;
    const std::string trained_by = "sac_trainer " + tp.config + " (commit " + gitCommit() + ")";
    auto publish = [&](long trained) {
      ++version;
      sac.exportPolicyMlp(policy_file, {{"observation", "cassie_irl_imitation_v1 (env/imitation.h)"},
                                        {"action_scale", scale.str()},
                                        {"version", std::to_string(version)},
                                        {"trained_steps", std::to_string(trained)},
                                        {"trained_by", trained_by}});
      policy_pub.publish(version, static_cast<std::uint64_t>(trained), policy_file);
    };
    if (gc.local_acting) graph::publishActorForGroups(nh, actor, "sac_trainer", scale.str(), trained_by, lc);
    ROS_INFO_STREAM("sac_trainer: learning through the graph (" << source.numEnvs() << " bridge(s)) -> " << lc.out_dir);
    const rl::TrainResult r =
        rl::Learner(source, sac, lc)
            .run([&](rl::Sac& s) { return rl::evaluatePolicy(s, eval_env, lc.eval_episodes); }, publish);
    ROS_INFO_STREAM("sac_trainer: done, " << r.steps << " samples, " << r.updates << " updates, "
                                          << r.total_wall_seconds << " s in all");
    spinner.stop();
  });
}
