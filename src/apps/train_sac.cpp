// Trains a SAC agent on the pendulum or on the stage-1 Cassie imitation MDP, in process.
//
//   train_sac CONFIG.yaml [--out DIR] [--steps N] [--restart] [--env-config FILE] [--seed N]
//
// --env-config (alias --env) replaces the config's env_config (the adaptation study's per-run
// env files); --seed sets the learner's and SAC's seeds (environment i gets seed + i).
// The config names the task (env: pendulum | imitation), the number of environments and
// worker threads, and holds `sac:` and `learner:` sections. The out folder gets metrics.csv,
// checkpoints/<step>/ for resuming (the newest two generations), policy.pt, policy_mlp.yaml and
// provenance.yaml (config, command, commit, samples, seed, wall time, final evaluation).
// A folder that holds a run is resumed, never overwritten: --restart starts it over.
// `train_sac --help` lists every option with its default.
// Exit status: 0 success, 1 usage or configuration error (bad option, missing or invalid file).
// Ctrl-C or SIGTERM ends the run with a checkpoint (rerun the same command to resume) and exits 0.
// A full disk or a file-size limit stops it with the path and exit status 1, the checkpoints kept.
#include <malloc.h>

#include <yaml-cpp/yaml.h>
#include <atomic>
#include <csignal>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cassie_irl/common/cli.h"
#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/files.h"
#include "cassie_irl/common/provenance.h"
#include "cassie_irl/common/yaml_config.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/env/pendulum.h"
#include "cassie_irl/rl/learner.h"

using namespace cassie_irl;

namespace {
std::atomic<bool> interrupted{false};  // Ctrl-C: end the run with a checkpoint
}  // namespace

int main(int argc, char** argv) {
  // glibc returns big blocks to the OS between updates otherwise (measured 2x slower steps)
  mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
  std::signal(SIGINT, [](int) { interrupted = true; });
  std::signal(SIGTERM, [](int) { interrupted = true; });
  reportFileSizeLimitAsError();
  CLI::App app{
      "Trains a SAC agent on the pendulum or on the stage-1 Cassie imitation MDP, in process. The config "
      "names the task (env: pendulum | imitation), the number of environments and worker threads, and holds "
      "`sac:` and `learner:` sections. The out folder gets metrics.csv, checkpoints/<step>/ for resuming (the "
      "newest two generations), policy.pt, policy_mlp.yaml and provenance.yaml (config, command, commit, "
      "samples, seed, wall time, final evaluation). A folder holding a run is resumed, never overwritten.",
      "train_sac"};
  app.footer(
      "Exit status: 0 success, 1 usage, configuration or write error (a full disk: the checkpoints are kept). "
      "Ctrl-C or SIGTERM ends the run with a checkpoint (rerun the same command to resume) and exits 0.");
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // a repeated option: the last wins
  std::string config_path, out_dir, env_config_override;
  long steps = 0;
  std::uint64_t seed = 0;
  bool restart = false;
  app.add_option("config", config_path, "training config (config/sac_imitation.yaml, config/sac_pendulum.yaml)")
      ->required();
  CLI::Option* out_opt = app.add_option("--out", out_dir,
                                        "out folder (default: the config's learner out_dir, else "
                                        "results/sac)");
  CLI::Option* steps_opt =
      app.add_option("--steps", steps,
                     "environment transitions in all, resumed ones included (default: the config's "
                     "learner total_steps)");
  app.add_flag("--restart,--no-resume", restart,
               "start afresh: remove the out folder's run (metrics, checkpoints) first; without it a run there is "
               "resumed");
  app.add_option("--env,--env-config", env_config_override,
                 "imitation env config, replacing the config's env_config (default: the config's, else "
                 "config/imitation.yaml)");
  CLI::Option* seed_opt = app.add_option("--seed", seed,
                                         "the learner's and SAC's seed; environment i gets seed + i "
                                         "(default: the config's)");
  if (const auto status = parseCommandLine(app, argc, argv, "train_sac")) return *status;
  try {
    const std::string command = commandLine(argc, argv);
    rl::LearnerConfig lc = rl::loadLearnerConfig(config_path, &std::cout);
    rl::SacConfig sc = rl::loadSacConfig(config_path, &std::cout);
    if (out_opt->count()) lc.out_dir = out_dir;
    if (steps_opt->count()) lc.total_steps = steps;
    if (restart) lc.restart = true;
    if (seed_opt->count()) lc.seed = sc.seed = seed;
    if (lc.out_dir.empty()) lc.out_dir = sim::resolvePath("results/sac");
    lc.stop_requested = [] { return interrupted.load(); };
    const YAML::Node root = loadYamlFile(config_path, "training config");
    // the top level is this app's: a misspelt key is refused, not left at its default
    checkKeys(root, {"env", "num_envs", "env_threads", "env_config", "sac", "learner"}, config_path);
    std::string task = "imitation";
    int num_envs = 1, threads = 1;
    readKey(root, "env", task, config_path);
    readKey(root, "num_envs", num_envs, config_path);
    readKey(root, "env_threads", threads, config_path);
    requireRange(num_envs, 1, 4096, config_path, "num_envs");
    requireRange(threads, 1, 256, config_path, "env_threads");

    std::vector<std::unique_ptr<env::Env>> envs;
    std::unique_ptr<env::Env> eval_env;
    std::string reward_description = task;
    if (task == "pendulum") {
      for (int i = 0; i < num_envs; ++i)
        envs.push_back(
            std::make_unique<env::PendulumEnv>(env::PendulumConfig{"urdf/pendulum.xml", 200, 5, lc.seed + i}));
      eval_env = std::make_unique<env::PendulumEnv>(env::PendulumConfig{"urdf/pendulum.xml", 200, 5, 10000 + lc.seed});
    } else if (task == "imitation") {
      std::string env_cfg = "config/imitation.yaml";
      readKey(root, "env_config", env_cfg, config_path);
      if (!env_config_override.empty()) env_cfg = env_config_override;
      env::ImitationEnvConfig ec = env::loadImitationEnvConfig(sim::resolvePath(env_cfg), &std::cout);
      auto reference = std::make_shared<const gait::ReferenceTrajectory>(
          gait::ReferenceTrajectory::load(sim::resolvePath(ec.trajectory)));
      for (int i = 0; i < num_envs; ++i) {
        env::ImitationEnvConfig c = ec;
        c.seed = lc.seed + i;
        envs.push_back(std::make_unique<env::ImitationEnv>(c, reference));
      }
      env::ImitationEnvConfig c = ec;
      c.seed = 10000 + lc.seed;
      c.evaluation_maps = true;    // held-out maps: never one of the training stream's
      c.first_eval_map = 1000000;  // and not eval_adaptation's first maps either
      auto e = std::make_unique<env::ImitationEnv>(c, reference);
      reward_description = e->rewardSum().describe();
      eval_env = std::move(e);
    } else {
      throw ConfigError("config '" + config_path + "': env must be pendulum or imitation, got '" + task + "'");
    }
    env::VecEnv vec(std::move(envs), threads);
    rl::VecEnvSource source(vec);
    rl::Sac sac(source.obsDim(), source.actDim(), sc);
    std::cout << "[train_sac] " << task << ": " << num_envs << " envs on " << threads << " threads, " << lc.total_steps
              << " steps -> " << lc.out_dir << "\n";
    std::cout << "[train_sac] BLAS: " << blasDescription() << "\n";
    const rl::TrainResult r = rl::Learner(source, sac, lc).run([&](rl::Sac& s) {
      return rl::evaluatePolicy(s, *eval_env, lc.eval_episodes);
    });
    const rl::EvalResult final_eval = rl::evaluatePolicy(sac, *eval_env, 10);
    // the deterministic policy for the policy node (Eigen, no LibTorch): mode imitation
    std::ostringstream scale;
    scale << eval_env->actionScale(0);
    sac.exportPolicyMlp(lc.out_dir + "/policy_mlp.yaml",
                        {{"observation", task == "imitation" ? "cassie_irl_imitation_v1 (env/imitation.h)" : task},
                         {"action_scale", scale.str()},
                         {"trained_by", "train_sac " + config_path + " (commit " + gitCommit() + ")"}});

    YAML::Emitter y;
    y << YAML::BeginMap;
    y << YAML::Key << "task" << YAML::Value << task;
    y << YAML::Key << "config" << YAML::Value << config_path;
    y << YAML::Key << "reward" << YAML::Value << reward_description;
    y << YAML::Key << "command" << YAML::Value << command;
    y << YAML::Key << "commit" << YAML::Value << gitCommit();
    y << YAML::Key << "seed" << YAML::Value << lc.seed;
    y << YAML::Key << "samples" << YAML::Value << r.steps;
    y << YAML::Key << "updates" << YAML::Value << r.updates;
    y << YAML::Key << "wall_seconds_total" << YAML::Value << r.total_wall_seconds;
    y << YAML::Key << "wall_seconds_this_sitting" << YAML::Value << r.wall_seconds;
    y << YAML::Key << "machine" << YAML::Value << machineDescription();
    y << YAML::Key << "blas" << YAML::Value << blasDescription();
    y << YAML::Key << "resumed" << YAML::Value << r.resumed;
    y << YAML::Key << "final_eval_10_episodes" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
      << "mean_return" << YAML::Value << final_eval.mean_return << YAML::Key << "std_return" << YAML::Value
      << final_eval.std_return << YAML::Key << "mean_length" << YAML::Value << final_eval.mean_length << YAML::EndMap;
    y << YAML::EndMap;
    writeFileAtomic(lc.out_dir + "/provenance.yaml", std::string(y.c_str()) + "\n");
    std::cout << "[train_sac] done: " << r.steps << " samples, " << r.updates << " updates, " << r.wall_seconds
              << " s; final eval (10 episodes) return " << final_eval.mean_return << " +- " << final_eval.std_return
              << ", length " << final_eval.mean_length << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "[train_sac] error: " << e.what() << "\n";
    return 1;
  }
}
