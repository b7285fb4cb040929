// The learners' config loaders (SAC, IPMD, the learner loop, stage two on Cassie), apart from the
// LibTorch translation units that use them: they are part of the core, so the tools read and
// check a training config without Torch, and the fuzz build (fuzz/learn_config.cpp) covers them.
#include <yaml-cpp/yaml.h>

#include <ostream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/yaml_config.h"
#include "cassie_irl/rl/imitation_irl.h"
#include "cassie_irl/rl/ipmd.h"
#include "cassie_irl/rl/learner.h"
#include "cassie_irl/rl/sac.h"

namespace cassie_irl::rl {
namespace {

// a section of a training file: root[name] when the file has one, else the file's top level; a
// file that is not a mapping of keys is refused (found by fuzz/learn_config.cpp: a scalar
// document made yaml-cpp throw BadSubscript)
YAML::Node section(const YAML::Node& root, const char* name, const std::string& path) {
  if (root.IsNull()) return root;
  if (!root.IsMap()) {
    throw ConfigError("config '" + path + "' is not a mapping of keys (e.g. '" + name +
                      ": {...}'); see config/sac_imitation.yaml");
  }
  return root[name] ? root[name] : root;
}

}  // namespace

SacConfig loadSacConfig(const std::string& path, std::ostream* log) {
  const YAML::Node root = loadYamlFile(path, "SAC config");
  const YAML::Node n = section(root, "sac", path);
  // the `sac:` section's keys (a file without one holds other sections' keys at its top)
  if (root.IsMap() && root["sac"]) {
    checkKeys(n,
              {"gamma", "tau", "lr_policy", "lr_critic", "lr_alpha", "batch", "init_alpha", "auto_alpha",
               "torch_threads", "device", "update", "seed", "hidden", "activation"},
              path, "sac.");
  }
  SacConfig c;
  auto read = [&](const char* key, auto& v) { readKey(n, key, v, path, nullptr, "sac."); };
  read("gamma", c.gamma);
  read("tau", c.tau);
  read("lr_policy", c.lr_policy);
  read("lr_critic", c.lr_critic);
  read("lr_alpha", c.lr_alpha);
  read("batch", c.batch);
  read("init_alpha", c.init_alpha);
  read("auto_alpha", c.auto_alpha);
  read("torch_threads", c.torch_threads);
  read("device", c.device);
  read("update", c.update);
  read("seed", c.seed);
  readKey(n, "hidden", c.policy.hidden, path, nullptr, "sac.");
  readKey(n, "activation", c.policy.activation, path, nullptr, "sac.");
  c.critic.hidden = c.policy.hidden;
  c.critic.activation = c.policy.activation;
  if (log) {
    *log << "[sac config] " << path << ": gamma " << c.gamma << ", tau " << c.tau << ", lr " << c.lr_policy << "/"
         << c.lr_critic << "/" << c.lr_alpha << ", batch " << c.batch << ", hidden";
    for (int h : c.policy.hidden) *log << " " << h;
    *log << ", threads " << c.torch_threads << ", device " << c.device << ", update " << c.update << "\n";
  }
  requireAbove(c.gamma, 0, 1, path, "sac.gamma");
  requireAbove(c.tau, 0, 1, path, "sac.tau");
  requireAbove(c.lr_policy, 0, 1, path, "sac.lr_policy");
  requireAbove(c.lr_critic, 0, 1, path, "sac.lr_critic");
  requireRange(c.lr_alpha, 0, 1, path, "sac.lr_alpha");
  requireRange(c.batch, 1, 1e6, path, "sac.batch", "transitions");
  requireAbove(c.init_alpha, 0, 1e3, path, "sac.init_alpha");
  requireRange(c.torch_threads, 1, 1024, path, "sac.torch_threads");
  if (c.policy.hidden.empty())
    throw ConfigError("config '" + path + "': sac.hidden must list at least one layer width");
  for (std::size_t i = 0; i < c.policy.hidden.size(); ++i) {
    requireRange(c.policy.hidden[i], 1, 1e5, path, "sac.hidden[" + std::to_string(i) + "]", "units");
  }
  if (c.policy.activation != "relu" && c.policy.activation != "tanh" && c.policy.activation != "elu") {
    throw ConfigError("config '" + path + "': sac.activation '" + c.policy.activation +
                      "' is unknown (relu | tanh | elu)");
  }
  if (c.update != "fused" && c.update != "autograd") {
    throw ConfigError("config '" + path + "': sac.update '" + c.update + "' is unknown (fused | autograd)");
  }
  if (c.device != "cpu" && c.device.rfind("cuda", 0) != 0) {
    throw ConfigError("config '" + path + "': sac.device '" + c.device + "' is unknown (cpu | cuda | cuda:N)");
  }
  return c;
}

IpmdConfig loadIpmdConfig(const std::string& path, std::ostream* log) {
  const YAML::Node root = loadYamlFile(path, "IPMD config");
  const YAML::Node n = section(root, "ipmd", path);
  // the `ipmd:` section's keys (a file without one holds other sections' keys at its top)
  if (root.IsMap() && root["ipmd"]) {
    checkKeys(n,
              {"state_only", "lr_reward", "reward_l2", "reward_penalty", "average_reward", "rho", "rho_momentum",
               "mirror_eta", "mirror_period", "reward_every", "reward_batch", "update", "seed", "reward_hidden"},
              path, "ipmd.");
  }
  IpmdConfig c;
  auto read = [&](const char* key, auto& v) { readKey(n, key, v, path, log, "ipmd."); };
  read("state_only", c.state_only);
  read("lr_reward", c.lr_reward);
  read("reward_l2", c.reward_l2);
  read("reward_penalty", c.reward_penalty);
  read("average_reward", c.average_reward);
  read("rho", c.rho);
  read("rho_momentum", c.rho_momentum);
  read("mirror_eta", c.mirror_eta);
  read("mirror_period", c.mirror_period);
  read("reward_every", c.reward_every);
  read("reward_batch", c.reward_batch);
  read("update", c.update);
  read("seed", c.seed);
  readKey(n, "reward_hidden", c.reward_net.hidden, path, nullptr, "ipmd.");
  if (c.reward_penalty != "rms" && c.reward_penalty != "square") {
    throw ConfigError("IPMD config '" + path + "': reward_penalty must be rms or square, got '" + c.reward_penalty +
                      "'");
  }
  if (c.update != "fused" && c.update != "autograd") {
    throw ConfigError("IPMD config '" + path + "': update must be fused or autograd, got '" + c.update + "'");
  }
  if (c.rho != "batch_mean" && c.rho != "running") {
    throw ConfigError("IPMD config '" + path + "': rho must be batch_mean or running, got '" + c.rho + "'");
  }
  requireAbove(c.lr_reward, 0, 1, path, "ipmd.lr_reward");
  requireRange(c.reward_l2, 0, 1e3, path, "ipmd.reward_l2");
  requireRange(c.rho_momentum, 0, 1, path, "ipmd.rho_momentum");
  requireRange(c.mirror_eta, 0, 1e3, path, "ipmd.mirror_eta");
  requireRange(c.mirror_period, 1, 1e9, path, "ipmd.mirror_period", "updates");
  requireRange(c.reward_every, 1, 1e9, path, "ipmd.reward_every", "updates");
  requireRange(c.reward_batch, 1, 1e6, path, "ipmd.reward_batch", "transitions");
  if (c.reward_net.hidden.empty()) {
    throw ConfigError("config '" + path + "': ipmd.reward_hidden must list at least one layer width");
  }
  for (std::size_t i = 0; i < c.reward_net.hidden.size(); ++i) {
    requireRange(c.reward_net.hidden[i], 1, 1e5, path, "ipmd.reward_hidden[" + std::to_string(i) + "]", "units");
  }
  return c;
}

LearnerConfig loadLearnerConfig(const std::string& path, std::ostream* log) {
  const YAML::Node root = loadYamlFile(path, "learner config");
  const YAML::Node n = section(root, "learner", path);
  // the `learner:` section's keys (a file without one holds other sections' keys at its top)
  if (root.IsMap() && root["learner"]) {
    checkKeys(n,
              {"total_steps", "start_steps", "update_after", "updates_per_step", "replay_capacity", "eval_every",
               "eval_episodes", "checkpoint_every", "log_every", "out_dir", "resume", "concurrent", "max_lag", "seed"},
              path, "learner.");
  }
  LearnerConfig c;
  auto read = [&](const char* key, auto& v) { readKey(n, key, v, path, log, "learner."); };
  read("total_steps", c.total_steps);
  read("start_steps", c.start_steps);
  read("update_after", c.update_after);
  read("updates_per_step", c.updates_per_step);
  read("replay_capacity", c.replay_capacity);
  read("eval_every", c.eval_every);
  read("eval_episodes", c.eval_episodes);
  read("checkpoint_every", c.checkpoint_every);
  read("log_every", c.log_every);
  read("out_dir", c.out_dir);
  read("resume", c.resume);
  read("concurrent", c.concurrent);
  read("max_lag", c.max_lag);
  read("seed", c.seed);
  requireRange(c.total_steps, 1, 1e12, path, "learner.total_steps", "transitions");
  requireRange(c.start_steps, 0, 1e12, path, "learner.start_steps", "transitions");
  requireRange(c.update_after, 0, 1e12, path, "learner.update_after", "transitions");
  requireRange(c.updates_per_step, 0, 1000, path, "learner.updates_per_step", "updates per transition");
  requireRange(c.replay_capacity, 1, 1e10, path, "learner.replay_capacity", "transitions");
  requireRange(c.eval_every, 0, 1e12, path, "learner.eval_every", "transitions");
  requireRange(c.eval_episodes, 1, 1e6, path, "learner.eval_episodes");
  requireRange(c.checkpoint_every, 0, 1e12, path, "learner.checkpoint_every", "transitions");
  requireRange(c.log_every, 1, 1e12, path, "learner.log_every", "transitions");
  requireRange(c.max_lag, 0, 1e12, path, "learner.max_lag", "updates");
  return c;
}

ImitationIrlConfig loadImitationIrlConfig(const std::string& path, std::ostream* log) {
  const YAML::Node n = loadYamlFile(path, "stage-two (IPMD on Cassie) config");
  // the top level: this loader's keys and the sections loadSacConfig, loadIpmdConfig and
  // loadLearnerConfig check
  checkKeys(n, {"env_config", "num_envs", "env_threads", "sac", "ipmd", "learner"}, path);
  ImitationIrlConfig c;
  c.config_path = path;
  readKey(n, "env_config", c.env_config, path, log, "");
  readKey(n, "num_envs", c.num_envs, path, log, "");
  readKey(n, "env_threads", c.env_threads, path, log, "");
  requireRange(c.num_envs, 1, 1024, path, "num_envs");
  requireRange(c.env_threads, 1, 1024, path, "env_threads");
  // each section is required: without one its loader would read the top level as its own
  for (const char* section : {"sac", "ipmd", "learner"}) {
    if (!n[section]) {
      throw ConfigError("config '" + path + "': the section '" + section +
                        ":' is missing (see config/ipmd_cassie.yaml)");
    }
  }
  c.sac = loadSacConfig(path, log);
  c.ipmd = loadIpmdConfig(path, log);
  c.learner = loadLearnerConfig(path, log);
  return c;
}

}  // namespace cassie_irl::rl
