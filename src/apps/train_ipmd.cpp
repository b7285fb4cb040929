// Stage two on Cassie without ROS: IPMD from demonstration transitions saved by
// `read_demonstrations BAG --out FILE` (the ipmd_trainer node reads the bag itself).
//
//   train_ipmd config/ipmd_cassie.yaml --demos FILE [--out DIR] [--steps N] [--no-resume]
#include <malloc.h>

#include <atomic>
#include <csignal>

#include <iostream>

#include "cassie_irl/common/errors.h"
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
  try {
    if (argc < 2) {
      std::cerr << "usage: train_ipmd CONFIG.yaml --demos FILE [--out DIR] [--steps N] [--no-resume]\n";
      return 1;
    }
    rl::ImitationIrlConfig c = rl::loadImitationIrlConfig(argv[1], &std::cout);
    std::string demos;
    for (int i = 2; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw ConfigError("option '" + a + "' needs a value");
        return argv[++i];
      };
      if (a == "--demos") demos = value();
      else if (a == "--out") c.learner.out_dir = value();
      else if (a == "--steps") c.learner.total_steps = std::stol(value());
      else if (a == "--no-resume") c.learner.resume = false;
      else throw ConfigError("unknown option '" + a + "'");
    }
    c.learner.stop_requested = [] { return interrupted.load(); };
    if (demos.empty()) throw ConfigError("--demos FILE is required (write one with read_demonstrations BAG --out FILE)");
    const rl::ReplayBuffer buffer = rl::ReplayBuffer::fromFile(demos);
    const rl::ImitationIrlResult r = rl::trainImitationIrl(c, buffer, commandLine(argc, argv), [](const rl::IrlCheckpoint& k) {
      std::cerr << "\n[train_ipmd] weights version " << k.version << " at " << k.steps << " samples: " << k.reward_file
                << ", " << k.policy_file << "\n";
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
