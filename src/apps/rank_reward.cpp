// Does a learned reward rank the expert above worse behaviour? Runs the imitation MDP with three
// kinds of agent and reports the mean r_theta per transition (and the true r_I) of each:
//   expert   the given policy (deterministic)
//   random   uniform actions in [-1, 1]
//   falling  delta-a = 0, the reference played open loop (falls within ~35 steps)
//
//   rank_reward REWARD.yaml EXPERT_POLICY.yaml [--env config/imitation.yaml] [--episodes 10]
//               [--seed 30000] [--out SUMMARY.yaml]
//
// `rank_reward --help` lists every option with its default.
// Exit status: 0 the expert's mean r_theta is above both others, 1 usage or configuration error
// (bad option, missing or invalid file), 2 it is not.
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <iomanip>
#include <iostream>
#include <random>

#include "cassie_irl/common/cli.h"
#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/files.h"
#include "cassie_irl/control/policy_network.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/rl/reward_model.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;

namespace {

struct Score {
  double r_theta = 0.0, r_i = 0.0;
  long transitions = 0;
  double length = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Does a learned reward rank the expert above worse behaviour? Runs the imitation MDP with three kinds "
      "of agent and reports the mean r_theta per transition (and the true r_I) of each: expert (the given "
      "policy, deterministic), random (uniform actions in [-1, 1]), falling (delta-a = 0, the reference "
      "played open loop; falls within ~35 steps).",
      "rank_reward"};
  app.footer(
      "Exit status: 0 the expert's mean r_theta is above both others, 1 usage or configuration error, 2 it "
      "is not.");
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // a repeated option: the last wins
  std::string reward_path, policy_path, env_path = "config/imitation.yaml", out_path;
  int episodes = 10;
  std::uint64_t seed = 30000;
  app.add_option("reward", reward_path, "the learned reward r_theta (cassie_irl_mlp_v1, obs_dim 69, act_dim 10)")
      ->required();
  app.add_option("expert_policy", policy_path, "the expert's policy (cassie_irl_mlp_v1, 69 -> 10)")->required();
  app.add_option("--env", env_path, "imitation env config")->capture_default_str();
  app.add_option("--episodes", episodes, "episodes per agent (>= 1)")->capture_default_str();
  app.add_option("--seed", seed, "seed of the episodes (the same for every agent)")->capture_default_str();
  app.add_option("--out", out_path, "YAML summary of the three agents' scores and the verdict (default: none written)");
  if (const auto status = parseCommandLine(app, argc, argv, "rank_reward")) return *status;
  try {
    if (episodes < 1) throw ConfigError("--episodes must be >= 1");
    const rl::RewardModel reward = rl::RewardModel::fromFile(sim::resolvePath(reward_path), env::kObsDim, env::kActDim);
    const auto policy = control::loadPolicyNetwork(sim::resolvePath(policy_path));
    if (policy->inputSize() != env::kObsDim || policy->outputSize() != env::kActDim) {
      throw ConfigError("policy file '" + policy_path + "' is not an imitation policy (69 -> 10)");
    }
    env::ImitationEnvConfig ec = env::loadImitationEnvConfig(sim::resolvePath(env_path));
    ec.min_reward = 0.0;  // the same episodes for every agent: only falls and the time limit end them
    const double scale = ec.action_scale;

    auto run = [&](const std::string& kind) {
      ec.seed = seed;
      env::ImitationEnv env(ec);
      std::mt19937_64 rng(seed + 1);
      std::uniform_real_distribution<double> uniform(-1.0, 1.0);
      Eigen::VectorXd obs(env::kObsDim), out(env::kActDim);
      std::vector<double> act(env::kActDim);
      Score s;
      for (int e = 0; e < episodes; ++e) {
        env.reset(obs.data());
        int steps = 0;
        for (;;) {
          if (kind == "expert") {
            policy->evaluate(obs, out);
            for (int k = 0; k < env::kActDim; ++k) act[k] = out(k);
          } else if (kind == "random") {
            for (double& v : act) v = uniform(rng);
          } else {
            std::fill(act.begin(), act.end(), 0.0);
          }
          s.r_theta += reward.evaluate(obs.data(), act.data());
          env::Action da{};
          for (int k = 0; k < env::kActDim; ++k) da[k] = scale * act[k];
          const env::StepResult r = env.step(da, obs.data());
          s.r_i += r.reward;
          ++s.transitions;
          ++steps;
          if (r.terminated || r.truncated) break;
        }
        s.length += steps;
      }
      s.r_theta /= s.transitions;
      s.r_i /= s.transitions;
      s.length /= episodes;
      std::cout << std::fixed << std::setprecision(4) << "  " << std::setw(8) << kind << ": mean r_theta " << s.r_theta
                << " per transition, mean r_I " << s.r_i << ", " << s.length << " steps per episode (" << s.transitions
                << " transitions)\n";
      return s;
    };
    std::cout << "[rank_reward] " << reward_path << " (version " << reward.version() << "), " << episodes
              << " episodes per agent\n";
    const Score expert = run("expert"), random = run("random"), falling = run("falling");
    const bool ranks = expert.r_theta > random.r_theta && expert.r_theta > falling.r_theta;
    std::cout << "[rank_reward] the learned reward " << (ranks ? "ranks" : "does NOT rank")
              << " the expert above the random and the falling agent\n";
    if (!out_path.empty()) {
      YAML::Emitter y;
      y << YAML::BeginMap << YAML::Key << "reward" << YAML::Value << reward_path << YAML::Key << "expert_policy"
        << YAML::Value << policy_path << YAML::Key << "episodes" << YAML::Value << episodes;
      for (const auto& [name, sc] :
           {std::make_pair("expert", expert), std::make_pair("random", random), std::make_pair("falling", falling)}) {
        y << YAML::Key << name << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "mean_r_theta"
          << YAML::Value << sc.r_theta << YAML::Key << "mean_r_I" << YAML::Value << sc.r_i << YAML::Key << "mean_length"
          << YAML::Value << sc.length << YAML::EndMap;
      }
      y << YAML::Key << "expert_ranked_first" << YAML::Value << ranks << YAML::EndMap;
      writeFileAtomic(out_path, std::string(y.c_str()) + "\n");
    }
    return ranks ? 0 : 2;
  } catch (const std::exception& e) {
    std::cerr << "[rank_reward] error: " << e.what() << "\n";
    return 1;
  }
}
