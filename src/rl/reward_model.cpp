#include "cassie_irl/rl/reward_model.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

#include "cassie_irl/common/errors.h"

namespace cassie_irl::rl {

RewardModel RewardModel::fromFile(const std::string& path, int expect_obs, int expect_act) {
  std::ifstream f(path);
  if (!f) {
    throw ConfigError("reward file '" + path +
                      "' does not exist or cannot be read; export one with ipmd_trainer "
                      "(reward_mlp.yaml) or point ~reward_file at config/rewards/");
  }
  std::stringstream text;
  text << f.rdbuf();
  return fromText(text.str(), path, expect_obs, expect_act);
}

RewardModel RewardModel::fromText(const std::string& yaml, const std::string& source, int expect_obs, int expect_act) {
  return build(control::parsePolicyNetwork(yaml, source), yaml, source, expect_obs, expect_act);
}

RewardModel RewardModel::build(std::unique_ptr<control::PolicyNetwork> net, const std::string& yaml_text,
                               const std::string& source, int expect_obs, int expect_act) {
  const YAML::Node root = YAML::Load(yaml_text);
  auto fail = [&](const std::string& what) { throw ConfigError("reward file '" + source + "': " + what); };
  // each key read as its type; a value of another type is the file's problem, not an exception
  // of yaml-cpp's
  auto text = [&](const char* key) -> std::string {
    if (!root[key]) return "";
    try {
      return root[key].as<std::string>();
    } catch (const YAML::Exception&) {
      fail(std::string(key) + " must be a string");
    }
    return "";
  };
  auto count = [&](const char* key, long lo, long hi) -> long {
    long v = 0;
    try {
      v = root[key].as<long>();
    } catch (const YAML::Exception&) {
      fail(std::string(key) + " must be a whole number, got '" + YAML::Dump(root[key]) + "'");
    }
    if (v < lo || v > hi) {
      fail(std::string(key) + " is " + std::to_string(v) + ", outside [" + std::to_string(lo) + ", " +
           std::to_string(hi) + "]");
    }
    return v;
  };
  const std::string kind = text("kind");
  if (kind != "reward") fail("kind is '" + kind + "', expected 'reward' (a policy file given as a reward?)");
  const std::string input = text("input");
  if (input != "state_action" && input != "state") fail("input must be state_action or state, got '" + input + "'");
  if (!root["obs_dim"] || !root["act_dim"]) fail("obs_dim and act_dim are missing");
  RewardModel m;
  constexpr long kMaxDim = 1000000;
  m.obs_dim_ = static_cast<int>(count("obs_dim", 1, kMaxDim));
  m.act_dim_ = static_cast<int>(count("act_dim", 0, kMaxDim));
  m.state_only_ = input == "state";
  m.version_ = root["version"] ? static_cast<std::uint32_t>(count("version", 0, 0xffffffffL)) : 0;
  m.source_ = source;
  const int in = m.obs_dim_ + (m.state_only_ ? 0 : m.act_dim_);
  if (net->inputSize() != in || net->outputSize() != 1) {
    fail("the network maps " + std::to_string(net->inputSize()) + " -> " + std::to_string(net->outputSize()) +
         " but a " + input + " reward of obs_dim " + std::to_string(m.obs_dim_) + ", act_dim " +
         std::to_string(m.act_dim_) + " maps " + std::to_string(in) + " -> 1");
  }
  if ((expect_obs && m.obs_dim_ != expect_obs) || (expect_act && m.act_dim_ != expect_act)) {
    fail("it was trained on observations of " + std::to_string(m.obs_dim_) + " and actions of " +
         std::to_string(m.act_dim_) + " values; this graph has " + std::to_string(expect_obs) + " and " +
         std::to_string(expect_act));
  }
  m.net_ = std::move(net);
  m.in_.resize(in);
  m.out_.resize(1);
  return m;
}

double RewardModel::evaluate(const double* obs, const double* act) const noexcept {
  for (int i = 0; i < obs_dim_; ++i) in_(i) = obs[i];
  if (!state_only_) {
    for (int i = 0; i < act_dim_; ++i) in_(obs_dim_ + i) = act[i];
  }
  net_->evaluate(in_, out_);
  return out_(0);
}

}  // namespace cassie_irl::rl
