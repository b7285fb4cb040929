// Ground-truth validation of IPMD on the pendulum (its true reward known), several settings in
// one run (rl/pendulum_irl.h): average-reward vs the discounted (gamma 0.99) MaxEnt-IRL
// criterion, reward learning rates, reward update frequency, a state-only reward. Per setting:
// the IRL agent's true return (mean of its last three evaluations) as a share of the way from
// random to expert, and the Pearson correlation of r_theta with the true reward over expert +
// agent state-actions and over state-actions drawn uniformly from the task's box.
//
//   ipmd_pendulum [--steps N] [--expert-steps N] [--seed S] [--setting K] [--out FILE.yaml]
//
// --out writes the table with its provenance (ipmd_pendulum_v1), rewritten after every setting so
// that an interrupted run keeps the finished rows; the report (scripts/make_report.py) reads
// docs/pendulum/ipmd_pendulum.yaml.
//
// `ipmd_pendulum --help` lists every option with its default.
// Exit status: 0 success, 1 usage or configuration error (bad option).
#include <malloc.h>

#include <yaml-cpp/yaml.h>

#include <iomanip>
#include <iostream>

#include "cassie_irl/common/cli.h"
#include "cassie_irl/common/files.h"
#include "cassie_irl/common/provenance.h"
#include "cassie_irl/rl/pendulum_irl.h"

using namespace cassie_irl;

namespace {

struct Table {
  std::string command, commit, machine, started;
  long steps = 0, expert_steps = 0;
  std::uint64_t seed = 0;
  const rl::PendulumExpert* expert = nullptr;
  std::vector<std::pair<rl::PendulumIrlSetting, rl::PendulumIrlResult>> rows;
};

void writeTable(const std::string& path, const Table& t) {
  YAML::Emitter y;
  y << YAML::BeginMap << YAML::Key << "ipmd_pendulum_v1" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "command" << YAML::Value << t.command << YAML::Key << "commit" << YAML::Value << t.commit
    << YAML::Key << "machine" << YAML::Value << t.machine << YAML::Key << "started" << YAML::Value << t.started
    << YAML::Key << "written" << YAML::Value << utcTimestamp() << YAML::Key << "seed" << YAML::Value << t.seed
    << YAML::Key << "ipmd_steps_per_setting" << YAML::Value << t.steps << YAML::Key << "expert_sac_steps" << YAML::Value
    << t.expert_steps << YAML::Key << "expert_return" << YAML::Value << t.expert->expert_return << YAML::Key
    << "random_return" << YAML::Value << t.expert->random_return << YAML::Key << "demonstration_transitions"
    << YAML::Value << t.expert->demonstrations->size() << YAML::Key << "evaluation" << YAML::Value
    << "true return of the same 10 episodes (a pendulum seeded 99); irl_return = mean of the last three "
       "evaluations; progress = (irl - random) / (expert - random)";
  y << YAML::Key << "settings" << YAML::Value << YAML::BeginSeq;
  for (const auto& [s, r] : t.rows) {
    y << YAML::BeginMap << YAML::Key << "name" << YAML::Value << s.name << YAML::Key << "criterion" << YAML::Value
      << (s.average_reward ? "average reward" : "discounted 0.99") << YAML::Key << "lr_reward" << YAML::Value
      << s.lr_reward << YAML::Key << "state_only" << YAML::Value << s.state_only << YAML::Key << "reward_every"
      << YAML::Value << s.reward_every << YAML::Key << "irl_return" << YAML::Value << r.irl_return << YAML::Key
      << "progress" << YAML::Value << r.progress << YAML::Key << "pearson_visited" << YAML::Value << r.pearson_visited
      << YAML::Key << "pearson_box" << YAML::Value << r.pearson_box << YAML::Key << "wall_seconds" << YAML::Value
      << r.wall_seconds << YAML::Key << "evaluations" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const auto& e : r.evals) y << YAML::Flow << YAML::BeginSeq << e.step << e.mean_return << YAML::EndSeq;
    y << YAML::EndSeq << YAML::EndMap;
  }
  y << YAML::EndSeq << YAML::EndMap << YAML::EndMap;
  writeFileAtomic(path, std::string(y.c_str()) + "\n");
}

}  // namespace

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
  std::string out;
  app.add_option("--steps", steps, "IPMD steps per setting")->capture_default_str();
  app.add_option("--expert-steps", expert_steps, "SAC steps of the expert")->capture_default_str();
  app.add_option("--seed", seed, "seed of the expert and of every setting")->capture_default_str();
  app.add_option("--setting", only,
                 "run only this row of the table, 0-" + std::to_string(settings.size() - 1) + " (default: all)");
  app.add_option("--out", out,
                 "also write the table with its provenance to this YAML file (after every setting); "
                 "docs/pendulum/ipmd_pendulum.yaml is the one the report reads");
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
    Table table{commandLine(argc, argv),
                gitCommit(),
                machineDescription(),
                utcTimestamp(),
                steps,
                expert_steps,
                seed,
                &expert,
                {}};
    for (const rl::PendulumIrlSetting& s : settings) {
      const rl::PendulumIrlResult r = rl::runPendulumIrl(expert, s, steps, seed);
      std::cout << "  " << std::left << std::setw(38) << s.name << std::right << "| " << std::setw(10) << r.irl_return
                << " | " << std::setw(9) << 100 * r.progress << "% | " << std::setprecision(3) << std::setw(20)
                << r.pearson_visited << " | " << std::setw(11) << r.pearson_box << " | " << std::setprecision(0)
                << std::setw(6) << r.wall_seconds << " |";
      for (const auto& e : r.evals) std::cout << " " << e.mean_return;
      std::cout << "\n" << std::setprecision(1) << std::flush;
      table.rows.emplace_back(s, r);
      if (!out.empty()) writeTable(out, table);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "[ipmd_pendulum] error: " << e.what() << "\n";
    return 1;
  }
}
