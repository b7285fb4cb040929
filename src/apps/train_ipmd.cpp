// Stage two on Cassie without ROS: IPMD from demonstration transitions saved by
// `read_demonstrations BAG --out FILE` (the ipmd_trainer node reads the bag itself).
//
//   train_ipmd config/ipmd_cassie.yaml --demos FILE [--out DIR] [--steps N] [--seed N] [--restart]
//
// `train_ipmd --help` lists every option with its default.
// Exit status: 0 success, 1 usage or configuration error (bad option, missing or invalid file).
// Ctrl-C or SIGTERM ends the run with a checkpoint (rerun the same command to resume) and exits 0.
// A folder that holds a run is resumed, never overwritten: --restart starts it over.
#include <malloc.h>

#include <atomic>
#include <csignal>
#include <cstdint>

#include <iostream>

#include "cassie_irl/common/cli.h"
#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/files.h"
#include "cassie_irl/common/provenance.h"
#include "cassie_irl/rl/imitation_irl.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;

namespace {
std::atomic<bool> interrupted{false};  // Ctrl-C: end the run with a checkpoint
}  // namespace

int main(int argc, char** argv) {
  mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);  // as train_sac: big blocks stay mapped between updates
  mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
  std::signal(SIGINT, [](int) { interrupted = true; });
  std::signal(SIGTERM, [](int) { interrupted = true; });
  reportFileSizeLimitAsError();
  CLI::App app{
      "Stage two on Cassie without ROS: IPMD from demonstration transitions saved by `read_demonstrations "
      "BAG --out FILE` (the ipmd_trainer node reads the bag itself).",
      "train_ipmd"};
  app.footer(
      "Exit status: 0 success, 1 usage, configuration or write error (a full disk: the checkpoints are kept). "
      "Ctrl-C or SIGTERM ends the run with a checkpoint (rerun the same command to resume) and exits 0.");
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // a repeated option: the last wins
  std::string config_path, demos, out_dir;
  long steps = 0;
  bool restart = false;
  app.add_option("config", config_path, "stage-two config (config/ipmd_cassie.yaml)")->required();
  app.add_option("--demos", demos,
                 "required: demonstration transitions (write them with read_demonstrations BAG --out FILE)");
  CLI::Option* out_opt = app.add_option("--out", out_dir, "out folder (default: the config's learner out_dir)");
  CLI::Option* steps_opt =
      app.add_option("--steps", steps,
                     "environment transitions in all, resumed ones included (default: the config's "
                     "learner total_steps)");
  std::uint64_t seed = 0;
  CLI::Option* seed_opt = app.add_option("--seed", seed,
                                         "the learner's, the agent's and the reward network's seed (as train_sac's "
                                         "--seed; environment i gets seed + i; default: the config's)");
  app.add_flag("--restart,--no-resume", restart,
               "start afresh: remove the out folder's run (metrics, checkpoints) first; without it a run there is "
               "resumed");
  if (const auto status = parseCommandLine(app, argc, argv, "train_ipmd")) return *status;
  try {
    rl::ImitationIrlConfig c = rl::loadImitationIrlConfig(config_path, &std::cout);
    if (out_opt->count()) c.learner.out_dir = out_dir;
    if (steps_opt->count()) c.learner.total_steps = steps;
    if (restart) c.learner.restart = true;
    if (seed_opt->count()) c.learner.seed = c.sac.seed = c.ipmd.seed = seed;
    c.learner.stop_requested = [] { return interrupted.load(); };
    if (demos.empty())
      throw ConfigError("--demos FILE is required (write one with read_demonstrations BAG --out FILE)");
    const rl::ReplayBuffer buffer = rl::ReplayBuffer::fromFile(demos);
    const rl::ImitationIrlResult r =
        rl::trainImitationIrl(c, buffer, commandLine(argc, argv), [](const rl::IrlCheckpoint& k) {
          std::cerr << "\n[train_ipmd] weights version " << k.version << " at " << k.steps
                    << " samples: " << k.reward_file << ", " << k.policy_file << "\n";
        });
    std::cout << "[train_ipmd] done: " << r.train.steps << " samples, " << r.train.total_wall_seconds
              << " s in all; IRL agent on the true r_I (10 episodes): return " << r.final_eval.mean_return << " +- "
              << r.final_eval.std_return << ", length " << r.final_eval.mean_length << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "[train_ipmd] error: " << e.what() << "\n";
    return 1;
  }
}
