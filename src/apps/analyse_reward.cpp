// Offline reward analysis of a bag (include/cassie_irl/analysis/reward_analysis.h): every
// (state, PD target, next state) step of the bag, its locomotion features and r_theta; a
// value-decomposition model fitted to r_theta (held-out R^2 and RMSE); Integrated Gradients on
// every step; rankings and gait events. Writes DIR/attributions.csv, ranking.csv,
// gait_events.csv, summary.yaml and the model (for the feature_attribution node); plot with
// scripts/plot_attribution.py DIR.
//
//   analyse_reward BAG --reward REWARD.yaml [--out DIR] [--vdn-out FILE] [--mixer qmix|vdn]
//       [--epochs N] [options, see --help]
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cassie_irl/analysis/reward_analysis.h"
#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/provenance.h"
#include "cassie_irl/model/mujoco_model.h"
#include "cassie_irl/ros/demonstrations.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;
using Clock = std::chrono::steady_clock;

namespace {

const char* kUsage = R"(usage: analyse_reward BAG --reward REWARD.yaml [options]

Fits a value decomposition of the learned reward over locomotion features on the bag's control
steps and attributes it with Integrated Gradients.

  BAG                      a bag of the graph: cassie_irl/CassieState and cassie_irl/PDTarget
  --reward FILE            the reward r_theta (cassie_irl_mlp_v1, obs_dim 69, act_dim 10)
  --out DIR                output folder (default results/analysis_<bag name>)
  --vdn-out FILE           the fitted model (default DIR/vdn.pt); the feature_attribution node's vdn_file
  --mixer qmix|vdn         monotonic QMIX mixer (default) or the plain sum (VDN)
  --epochs N               passes over the training split (default 100)
  --batch N                minibatch size (default 256)
  --lr X                   Adam learning rate (default 3e-4)
  --holdout F              random held-out fraction of the fitted steps (default 0.2)
  --holdout-episodes F     fraction of the episodes (the last ones) left out of the fit (default 0.2; 0: none)
  --groups a,b,...         feature groups (default: all 12; names in analysis/features.h)
  --ig-steps N             Integrated Gradients points (default 50)
  --ig-method M            gausslegendre (default) | riemann_left | riemann_right | riemann_middle | riemann_trapezoid
  --baseline zero|mean     IG baseline (default zero)
  --seed N                 model initialisation, split and minibatch order (default 0)
  --threads N              LibTorch threads (default 1)
  --state-topic T          (default /cassie/state)
  --target-topic T         (default /cassie/pd_target)
  --trajectory FILE        the reference of the imitation MDP (default config/gait/walk.traj)
  --env-config FILE        action_scale and r_I (default config/imitation.yaml)
  --start-phase N          the reference sample episodes start on (default 0)
)";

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
  try {
    std::string bag, reward_path, out_dir, vdn_out, trajectory = "config/gait/walk.traj",
                                                   env_config = "config/imitation.yaml";
    std::vector<std::string> groups;
    analysis::ValueDecompositionConfig mc;
    analysis::RewardAnalysisConfig ac;
    graph::DemonstrationReaderConfig rc;
    int threads = 1, start_phase = 0;
    std::string ig_method = "gausslegendre", baseline = "zero";
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw ConfigError("option " + a + " needs a value (see analyse_reward --help)");
        return argv[++i];
      };
      auto number = [&](auto parse) {
        const std::string v = value();
        try {
          std::size_t used = 0;
          const auto x = parse(v, &used);
          if (used == v.size()) return x;
        } catch (const std::exception&) {
        }
        throw ConfigError("option " + a + " takes a number, got '" + v + "'");
      };
      auto integer = [&] { return number([](const std::string& v, std::size_t* u) { return std::stoll(v, u); }); };
      auto real = [&] { return number([](const std::string& v, std::size_t* u) { return std::stod(v, u); }); };
      if (a == "--help" || a == "-h") {
        std::cout << kUsage;
        return 0;
      } else if (a == "--reward") reward_path = value();
      else if (a == "--out") out_dir = value();
      else if (a == "--vdn-out") vdn_out = value();
      else if (a == "--mixer") mc.mixer = analysis::parseMixerType(value());
      else if (a == "--epochs") ac.fit.epochs = static_cast<int>(integer());
      else if (a == "--batch") ac.fit.batch = static_cast<int>(integer());
      else if (a == "--lr") ac.fit.lr = real();
      else if (a == "--holdout") ac.fit.holdout = real();
      else if (a == "--holdout-episodes") ac.holdout_episodes = real();
      else if (a == "--groups") groups = splitList(value());
      else if (a == "--ig-steps") ac.ig.steps = static_cast<int>(integer());
      else if (a == "--ig-method") ig_method = value();
      else if (a == "--baseline") baseline = value();
      else if (a == "--seed") mc.seed = ac.fit.seed = static_cast<std::uint64_t>(integer());
      else if (a == "--threads") threads = static_cast<int>(integer());
      else if (a == "--state-topic") rc.state_topic = value();
      else if (a == "--target-topic") rc.target_topic = value();
      else if (a == "--trajectory") trajectory = value();
      else if (a == "--env-config") env_config = value();
      else if (a == "--start-phase") start_phase = static_cast<int>(integer());
      else if (!a.empty() && a[0] == '-') throw ConfigError("unknown option '" + a + "' (see analyse_reward --help)");
      else if (bag.empty()) bag = a;
      else throw ConfigError("more than one bag given ('" + bag + "', '" + a + "'); analyse one bag at a time");
    }
    if (bag.empty() || reward_path.empty()) {
      std::cerr << kUsage;
      return 1;
    }
    ac.ig.method = analysis::parseIgMethod(ig_method);
    ac.baseline = analysis::parseBaselineType(baseline);
    ac.fit.torch_threads = threads;
    ac.log = &std::cout;
    ac.validate();
    mc.validate();
    if (threads < 1) throw ConfigError("--threads must be >= 1");
    if (out_dir.empty()) out_dir = sim::resolvePath("results/analysis_" + std::filesystem::path(bag).stem().string());
    if (vdn_out.empty()) vdn_out = out_dir + "/vdn.pt";
    analysis::setTorchThreads(threads);

    // the inputs first, so that a wrong file fails before the bag is read
    const rl::RewardModel reward = rl::RewardModel::fromFile(locate(reward_path), env::kObsDim, env::kActDim);
    const env::ImitationEnvConfig ec = env::loadImitationEnvConfig(locate(env_config));
    const model::LoadedModel lm = model::loadMjcf(sim::resolvePath("urdf/cassie.xml"));
    const env::ImitationStreamView view(
        std::make_shared<const gait::ReferenceTrajectory>(gait::ReferenceTrajectory::load(locate(trajectory))),
        model::CassieIndex::resolve(lm.model.get(), false), ec.action_scale, start_phase, ec.reward);
    analysis::FeatureSet features(groups);
    analysis::ValueDecomposition model(features.groups(), mc);

    auto t0 = Clock::now();
    graph::DemonstrationStats stats;
    const std::vector<graph::RecordedStep> recorded = graph::readRecordedSteps(bag, rc, &stats);
    std::vector<analysis::StreamStep> steps(recorded.size());
    for (std::size_t i = 0; i < recorded.size(); ++i) {
      steps[i].episode = recorded[i].episode;
      steps[i].step = recorded[i].step;
      steps[i].state = recorded[i].state;
      steps[i].next_state = recorded[i].next_state;
      steps[i].target = recorded[i].target.q;
    }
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
    std::cout << "analyse_reward: wrote " << out_dir << "/{attributions.csv, ranking.csv, gait_events.csv, summary.yaml} and "
              << vdn_out << " in " << std::setprecision(3) << p.seconds_total << " s; plot with "
              << "scripts/plot_attribution.py " << out_dir << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "analyse_reward: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
