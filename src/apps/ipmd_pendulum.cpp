// Ground-truth validation of IPMD on the pendulum (its true reward known), several settings in
// one run (rl/pendulum_irl.h): average-reward vs the discounted (gamma 0.99) MaxEnt-IRL
// criterion, reward learning rates, reward update frequency, a state-only reward. Per setting:
// the IRL agent's true return (mean of its last three evaluations) as a share of the way from
// random to expert, and the Pearson correlation of r_theta with the true reward over expert +
// agent state-actions and over state-actions drawn uniformly from the task's box.
//
//   ipmd_pendulum [--steps N] [--expert-steps N] [--seed S] [--setting K]
//
// `ipmd_pendulum --help` lists every option with its default.
// Exit status: 0 success, 1 usage or configuration error (bad option).
#include <malloc.h>

#include <iomanip>
#include <iostream>

#include "cassie_irl/common/cli.h"
#include "cassie_irl/rl/pendulum_irl.h"

using namespace cassie_irl;

int main(int argc, char** argv) {
  mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);
  std::vector<rl::PendulumIrlSetting> settings = {{"average, lr 3e-5, reward every 10", true, 3e-5, false, 10},
                                                  {"discounted 0.99, lr 3e-5, every 10", false, 3e-5, false, 10},
                                                  {"average, lr 3e-4, reward every 10", true, 3e-4, false, 10},
                                                  {"average, state-only, lr 3e-5, every 10", true, 3e-5, true, 10},
                                                  {"average, lr 3e-5, reward every update", true, 3e-5, false, 1},
                                                  {"discounted, lr 3e-5, every update", false, 3e-5, false, 1}};
  CLI::App app{
      "Ground-truth validation of IPMD on the pendulum (its true reward known), several settings in one run "
      "(rl/pendulum_irl.h): average-reward vs the discounted (gamma 0.99) MaxEnt-IRL criterion, reward "
      "learning rates, reward update frequency, a state-only reward. Per setting: the IRL agent's true "
      "return (mean of its last three evaluations) as a share of the way from random to expert, and the "
      "Pearson correlation of r_theta with the true reward over expert + agent state-actions and over "
      "state-actions drawn uniformly from the task's box.",
      "ipmd_pendulum"};
  app.footer("Exit status: 0 success, 1 usage or configuration error.");
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // a repeated option: the last wins
  long steps = 30000, expert_steps = 12000;
  std::uint64_t seed = 1;
  int only = -1;
  app.add_option("--steps", steps, "IPMD steps per setting")->capture_default_str();
  app.add_option("--expert-steps", expert_steps, "SAC steps of the expert")->capture_default_str();
  app.add_option("--seed", seed, "seed of the expert and of every setting")->capture_default_str();
  app.add_option("--setting", only,
                 "run only this row of the table, 0-" + std::to_string(settings.size() - 1) + " (default: all)");
  if (const auto status = parseCommandLine(app, argc, argv, "ipmd_pendulum")) return *status;
  if (only >= static_cast<int>(settings.size())) {
    std::cerr << "[ipmd_pendulum] error: --setting must be 0-" << settings.size() - 1 << " (got " << only << ")\n";
    return 1;
  }
  try {
    const rl::PendulumExpert expert = rl::trainPendulumExpert(expert_steps, seed);
    std::cout << std::fixed << std::setprecision(1) << "ipmd_pendulum: expert (SAC, " << expert_steps << " steps) "
              << expert.expert_return << ", random " << expert.random_return << " on the same 10 episodes; "
              << expert.demonstrations->size() << " demonstration transitions; IPMD " << steps << " steps per setting\n"
              << "  setting                               | IRL return | of the way | Pearson expert+agent | Pearson "
                 "box | wall s | evaluations\n";
    if (only >= 0) settings = {settings.at(only)};
    for (const rl::PendulumIrlSetting& s : settings) {
      const rl::PendulumIrlResult r = rl::runPendulumIrl(expert, s, steps, seed);
      std::cout << "  " << std::left << std::setw(38) << s.name << std::right << "| " << std::setw(10) << r.irl_return
                << " | " << std::setw(9) << 100 * r.progress << "% | " << std::setprecision(3) << std::setw(20)
                << r.pearson_visited << " | " << std::setw(11) << r.pearson_box << " | " << std::setprecision(0)
                << std::setw(6) << r.wall_seconds << " |";
      for (const auto& e : r.evals) std::cout << " " << e.mean_return;
      std::cout << "\n" << std::setprecision(1) << std::flush;
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "[ipmd_pendulum] error: " << e.what() << "\n";
    return 1;
  }
}
