#include "cassie_irl/rl/imitation_irl.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/files.h"
#include "cassie_irl/common/provenance.h"
#include "cassie_irl/common/yaml_config.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/env/vec_env.h"
#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl::rl {

namespace fs = std::filesystem;

ImitationIrlResult trainImitationIrl(const ImitationIrlConfig& c, const ReplayBuffer& demos, const std::string& command,
                                     const std::function<void(const IrlCheckpoint&)>& on_checkpoint,
                                     SampleSource* external_source) {
  const LearnerConfig& lc = c.learner;
  if (lc.out_dir.empty()) throw ConfigError("learner.out_dir must name a folder for the stage-two run");
  fs::create_directories(lc.out_dir);
  // references inside the config file: package-relative
  const env::ImitationEnvConfig ec = env::loadImitationEnvConfig(sim::resolvePackagePath(c.env_config), &std::cout);
  auto reference = std::make_shared<const gait::ReferenceTrajectory>(
      gait::ReferenceTrajectory::load(sim::resolvePackagePath(ec.trajectory)));
  std::vector<std::unique_ptr<env::Env>> envs;
  for (int i = 0; i < c.num_envs; ++i) {
    env::ImitationEnvConfig e = ec;
    e.seed = lc.seed + i;
    envs.push_back(std::make_unique<env::ImitationEnv>(e, reference));
  }
  env::ImitationEnvConfig e = ec;
  e.seed = 10000 + lc.seed;
  env::ImitationEnv eval_env(e, reference);
  env::VecEnv vec(std::move(envs), c.env_threads);
  VecEnvSource in_process(vec);
  SampleSource& source = external_source ? *external_source : in_process;
  Sac sac(source.obsDim(), source.actDim(), c.sac);
  Ipmd ipmd(source.obsDim(), source.actDim(), c.ipmd, demos);  // validates the demonstrations

  const std::string reward_yaml = lc.out_dir + "/reward_mlp.yaml", policy_yaml = lc.out_dir + "/policy_mlp.yaml";
  // the published weights' version keeps rising over the sittings of a run
  std::uint32_t version = lc.resume && !lc.restart ? exportedVersion(reward_yaml, &std::cerr) : 0;
  // the reward network and its optimiser are part of every checkpoint generation
  LearnerConfig learner = lc;
  learner.save_extra = [&](const std::string& dir) { ipmd.saveReward(dir + "/reward.pt"); };
  learner.load_extra = [&](const std::string& dir) {
    ipmd.loadReward(dir + "/reward.pt");
    std::cout << "[ipmd] resumed the reward from " << dir << "/reward.pt\n";
  };
  std::ostringstream scale;
  scale << ec.action_scale;
  const std::string trained_by = "trainImitationIrl " + c.config_path + " (commit " + gitCommit() + ")";
  auto writeWeights = [&](long steps) {
    ++version;
    const std::vector<std::pair<std::string, std::string>> common = {
        {"version", std::to_string(version)}, {"trained_steps", std::to_string(steps)}, {"trained_by", trained_by}};
    std::vector<std::pair<std::string, std::string>> policy_meta = {
        {"observation", "cassie_irl_imitation_v1 (env/imitation.h)"}, {"action_scale", scale.str()}};
    policy_meta.insert(policy_meta.end(), common.begin(), common.end());
    ipmd.exportReward(reward_yaml, common);
    sac.exportPolicyMlp(policy_yaml, policy_meta);
    if (on_checkpoint) on_checkpoint(IrlCheckpoint{steps, version, reward_yaml, policy_yaml});
  };

  ImitationIrlResult r;
  r.demonstrations = demos.size();
  std::cout << "[ipmd] " << demos.size() << " expert transitions; "
            << (external_source ? std::string("an external sample source (the graph)")
                                : std::to_string(c.num_envs) + " envs on " + std::to_string(c.env_threads) + " threads")
            << "; " << (c.ipmd.average_reward ? "average-reward" : "discounted") << " criterion -> " << lc.out_dir
            << "\n";
  r.train = Learner(source, sac, learner, &ipmd.hooks())
                .run([&](Sac& s) { return evaluatePolicy(s, eval_env, lc.eval_episodes); }, writeWeights);
  r.final_eval = evaluatePolicy(sac, eval_env, 10);

  YAML::Emitter y;
  y << YAML::BeginMap;
  y << YAML::Key << "stage" << YAML::Value << "two: IPMD on the imitation MDP from expert demonstrations";
  y << YAML::Key << "config" << YAML::Value << c.config_path;
  y << YAML::Key << "command" << YAML::Value << command;
  y << YAML::Key << "commit" << YAML::Value << gitCommit();
  y << YAML::Key << "seed" << YAML::Value << lc.seed;
  y << YAML::Key << "demonstration_transitions" << YAML::Value << r.demonstrations;
  y << YAML::Key << "samples" << YAML::Value << r.train.steps;
  y << YAML::Key << "updates" << YAML::Value << r.train.updates;
  y << YAML::Key << "reward_steps" << YAML::Value << ipmd.rewardSteps();
  y << YAML::Key << "weights_version" << YAML::Value << version;
  y << YAML::Key << "wall_seconds_total" << YAML::Value << r.train.total_wall_seconds;
  y << YAML::Key << "machine" << YAML::Value << machineDescription();
  y << YAML::Key << "blas" << YAML::Value << blasDescription();
  y << YAML::Key << "final_eval_10_episodes_true_r_I" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
    << "mean_return" << YAML::Value << r.final_eval.mean_return << YAML::Key << "std_return" << YAML::Value
    << r.final_eval.std_return << YAML::Key << "mean_length" << YAML::Value << r.final_eval.mean_length << YAML::EndMap;
  y << YAML::EndMap;
  writeFileAtomic(lc.out_dir + "/provenance.yaml", std::string(y.c_str()) + "\n");
  return r;
}

}  // namespace cassie_irl::rl
