// Offline reward analysis of a bag (include/cassie_irl/analysis/reward_analysis.h): every
// (state, PD target, next state) step of the bag, its locomotion features and r_theta; a
// value-decomposition model fitted to r_theta (held-out R^2 and RMSE); Integrated Gradients on
// every step; rankings and gait events. Writes DIR/attributions.csv, ranking.csv,
// gait_events.csv, summary.yaml and the model (for the feature_attribution node); plot with
// scripts/plot_attribution.py DIR.
//
//   analyse_reward BAG --reward REWARD.yaml [--out DIR] [--vdn-out FILE] [--mixer qmix|vdn]
//       [--epochs N] [--env-config FILE] [options, see --help]
//
// --env is an alias of --env-config. `analyse_reward --help` lists every option with its default.
// Exit status: 0 success, 1 usage or configuration error (bad option, missing or invalid file,
// a bag without the needed messages).
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cassie_irl/analysis/reward_analysis.h"
#include "cassie_irl/common/cli.h"
#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/provenance.h"
#include "cassie_irl/env/stream_view_factory.h"
#include "cassie_irl/ros/demonstrations.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;
using Clock = std::chrono::steady_clock;

namespace {

// a path as given when it exists (relative to the working directory), else package-relative
std::string locate(const std::string& path) {
  if (path.empty() || path[0] == '/' || std::filesystem::exists(path)) return path;
  return sim::resolvePath(path);
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, ',');) {
    if (!part.empty()) out.push_back(part);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const auto t_start = Clock::now();
  CLI::App app{
      "Offline reward analysis of a bag: every (state, PD target, next state) step of the bag, its "
      "locomotion features and r_theta; a value-decomposition model (QMIX or VDN over feature groups) fitted "
      "to r_theta (held-out R^2 and RMSE); Integrated Gradients on every step; rankings and gait events. "
      "Writes DIR/attributions.csv, ranking.csv, gait_events.csv, summary.yaml and the model (for the "
      "feature_attribution node); plot with scripts/plot_attribution.py DIR.",
      "analyse_reward"};
  app.footer(
      "Exit status: 0 success, 1 usage or configuration error (bad option, missing or invalid file, a bag "
      "without the needed messages).");
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // a repeated option: the last wins
  std::string bag, reward_path, out_dir, vdn_out, trajectory = "config/gait/walk.traj",
                                                  env_config = "config/imitation.yaml", groups_list;
  analysis::ValueDecompositionConfig mc;
  analysis::RewardAnalysisConfig ac;
  graph::DemonstrationReaderConfig rc;
  int threads = 1, start_phase = 0;
  std::uint64_t seed = mc.seed;
  std::string mixer = analysis::toString(mc.mixer), ig_method = analysis::toString(ac.ig.method),
              baseline = analysis::toString(ac.baseline);
  app.add_option("bag", bag, "a bag of the graph: cassie_irl/CassieState and cassie_irl/PDTarget")->required();
  app.add_option("--reward", reward_path, "the reward r_theta (cassie_irl_mlp_v1, obs_dim 69, act_dim 10)")->required();
  app.add_option("--out", out_dir, "output folder (default: results/analysis_<bag name>)");
  app.add_option("--vdn-out", vdn_out,
                 "the fitted model; the feature_attribution node's vdn_file (default: DIR/vdn.pt)");
  app.add_option("--mixer", mixer, "qmix (monotonic QMIX mixer) | vdn (the plain sum)")->capture_default_str();
  app.add_option("--epochs", ac.fit.epochs, "passes over the training split")->capture_default_str();
  app.add_option("--batch", ac.fit.batch, "minibatch size")->capture_default_str();
  app.add_option("--lr", ac.fit.lr, "Adam learning rate")->capture_default_str();
  app.add_option("--holdout", ac.fit.holdout, "random held-out fraction of the fitted steps")->capture_default_str();
  app.add_option("--holdout-episodes", ac.holdout_episodes,
                 "fraction of the episodes (the last ones) left out of the fit (0: none)")
      ->capture_default_str();
  app.add_option("--groups", groups_list,
                 "comma-separated feature groups (default: all 12; names in analysis/features.h)");
  app.add_option("--ig-steps", ac.ig.steps, "Integrated Gradients points")->capture_default_str();
  app.add_option("--ig-method", ig_method,
                 "gausslegendre | riemann_left | riemann_right | riemann_middle | riemann_trapezoid")
      ->capture_default_str();
  app.add_option("--baseline", baseline, "IG baseline: zero | mean")->capture_default_str();
  CLI::Option* seed_opt =
      app.add_option("--seed", seed, "model initialisation, split and minibatch order")->capture_default_str();
  app.add_option("--threads", threads, "LibTorch threads")->capture_default_str();
  app.add_option("--state-topic", rc.state_topic, "CassieState topic in the bag")->capture_default_str();
  app.add_option("--target-topic", rc.target_topic, "PDTarget topic in the bag")->capture_default_str();
  app.add_option("--trajectory", trajectory, "the reference of the imitation MDP")->capture_default_str();
  app.add_option("--env,--env-config", env_config, "imitation env config: action_scale and r_I")->capture_default_str();
  app.add_option("--start-phase", start_phase, "the reference sample episodes start on")->capture_default_str();
  if (const auto status = parseCommandLine(app, argc, argv, "analyse_reward")) return *status;
  try {
    // the library's message (it names the choices) under the option's name
    auto option = [](const std::string& name, auto parse) {
      try {
        return parse();
      } catch (const ConfigError& e) {
        throw ConfigError(name + ": " + e.what());
      }
    };
    mc.mixer = option("--mixer", [&] { return analysis::parseMixerType(mixer); });
    ac.ig.method = option("--ig-method", [&] { return analysis::parseIgMethod(ig_method); });
    ac.baseline = option("--baseline", [&] { return analysis::parseBaselineType(baseline); });
    if (seed_opt->count()) mc.seed = ac.fit.seed = seed;
    const std::vector<std::string> groups = splitList(groups_list);
    if (ac.fit.epochs < 0) throw ConfigError("--epochs must be >= 0");
    if (ac.fit.batch < 1) throw ConfigError("--batch must be >= 1");
    if (!(ac.fit.lr > 0.0)) throw ConfigError("--lr must be > 0");
    if (!(ac.fit.holdout > 0.0 && ac.fit.holdout < 1.0)) throw ConfigError("--holdout must be in (0, 1)");
    if (!(ac.holdout_episodes >= 0.0 && ac.holdout_episodes < 1.0)) {
      throw ConfigError("--holdout-episodes must be in [0, 1) (a fraction of the episodes)");
    }
    if (ac.ig.steps < 1) throw ConfigError("--ig-steps must be >= 1");
    if (threads < 1) throw ConfigError("--threads must be >= 1");
    ac.fit.torch_threads = threads;
    ac.log = &std::cout;
    ac.validate();
    mc.validate();
    if (out_dir.empty()) out_dir = sim::resolvePath("results/analysis_" + std::filesystem::path(bag).stem().string());
    if (vdn_out.empty()) vdn_out = out_dir + "/vdn.pt";
    analysis::setTorchThreads(threads);

    // the inputs first, so that a wrong file fails before the bag is read
    const rl::RewardModel reward = rl::RewardModel::fromFile(locate(reward_path), env::kObsDim, env::kActDim);
    const env::ImitationStreamView view =
        env::loadStreamView({"urdf/cassie.xml", locate(trajectory), locate(env_config), start_phase}).view;
    analysis::FeatureSet features(groups);
    analysis::ValueDecomposition model(features.groups(), mc);

    auto t0 = Clock::now();
    graph::DemonstrationStats stats;
    const std::vector<env::ControlStep> steps = graph::readRecordedSteps(bag, rc, &stats);
    const double seconds_read = std::chrono::duration<double>(Clock::now() - t0).count();
    std::cout << "analyse_reward: " << bag << ": " << stats.states << " states, " << stats.targets << " PD targets, "
              << steps.size() << " steps in " << stats.episodes << " episode(s) (" << std::setprecision(3)
              << seconds_read << " s)" << std::endl;

    const analysis::RewardAnalysis result = analysis::analyseReward(steps, view, reward, features, model, ac);
    std::filesystem::create_directories(std::filesystem::path(vdn_out).parent_path().empty()
                                            ? std::filesystem::path(".")
                                            : std::filesystem::path(vdn_out).parent_path());
    model.save(vdn_out);

    analysis::AnalysisProvenance p;
    p.command = commandLine(argc, argv);
    p.commit = gitCommit();
    p.machine = machineDescription();
    p.bag = std::filesystem::absolute(bag).string();
    p.reward_file = std::filesystem::absolute(locate(reward_path)).string();
    p.reward_version = reward.version();
    p.vdn_file = std::filesystem::absolute(vdn_out).string();
    p.seconds_read = seconds_read;
    p.seconds_total = std::chrono::duration<double>(Clock::now() - t_start).count();
    analysis::writeRewardAnalysis(out_dir, result, features, model, ac, p);

    std::cout << std::setprecision(4) << "analyse_reward: held-out R^2 " << result.fit.holdout.r2 << ", RMSE "
              << result.fit.holdout.rmse << " (random split)";
    if (result.episode_holdout) {
      std::cout << "; R^2 " << result.episode_holdout->r2 << ", RMSE " << result.episode_holdout->rmse << " on "
                << result.episodes_held_out << " held-out episode(s)";
    }
    std::cout << "\ntop features by mean |attribution|:\n";
    for (std::size_t i = 0; i < std::min<std::size_t>(8, result.dimension_ranking.size()); ++i) {
      const analysis::RankedFeature& r = result.dimension_ranking[i];
      std::cout << "  " << i + 1 << ". " << std::left << std::setw(32) << r.name << std::right << " " << r.mean_abs
                << " (mean " << r.mean << ")\n";
    }
    std::cout << "analyse_reward: wrote " << out_dir
              << "/{attributions.csv, ranking.csv, gait_events.csv, summary.yaml} and " << vdn_out << " in "
              << std::setprecision(3) << p.seconds_total << " s; plot with "
              << "scripts/plot_attribution.py " << out_dir << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "[analyse_reward] error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
