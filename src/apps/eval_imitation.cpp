// Evaluates a deterministic imitation policy (a cassie_irl_mlp_v1 file with action_scale, as
// train_sac exports it) on the stage-1 imitation MDP and checks it against the expert's bar:
// every episode runs its full length without a fall, mean per-step r_I >= 0.75 x (c1+c2+c3),
// forward CoM speed within 20 % of the reference gait's.
//
//   eval_imitation POLICY.yaml [--env config/imitation.yaml] [--episodes 10] [--seed 20000]
//                  [--trace FILE.csv] [--out SUMMARY.yaml] [--sim-model MJCF --model-map MAP.yaml]
//
// --sim-model and --model-map evaluate on a Cassie model the project did not write (sim-to-sim):
// the robot's MJCF and a name map (config/models/menagerie_cassie_map.yaml for MuJoCo Menagerie's
// Cassie), in place of the sim config's model_path / model_map.
//
// Prints one line per episode (length, how it ended, return, mean r_I and its three terms,
// forward speed) and the verdict. `eval_imitation --help` lists every option with its default.
// Exit status: 0 the bar is met, 1 usage or configuration error (bad option, missing or invalid
// file), 2 the bar is missed.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <numeric>
#include <optional>

#include "cassie_irl/common/cli.h"
#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/files.h"
#include "cassie_irl/control/policy_network.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/env/rollout.h"

using namespace cassie_irl;

namespace {

double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / v.size();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Evaluates a deterministic imitation policy (a cassie_irl_mlp_v1 file with action_scale, as train_sac "
      "exports it) on the stage-1 imitation MDP and checks it against the expert's bar: every episode runs "
      "its full length without a fall, mean per-step r_I >= 0.75 x (c1+c2+c3), forward CoM speed within "
      "20 % of the reference gait's.",
      "eval_imitation"};
  app.footer("Exit status: 0 the bar is met, 1 usage or configuration error, 2 the bar is missed.");
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // a repeated option: the last wins
  std::string policy_path, env_path = "config/imitation.yaml", trace_path, out_path;
  int episodes = 10;
  std::uint64_t seed = 20000;
  app.add_option("policy", policy_path, "cassie_irl_mlp_v1 policy with action_scale (train_sac's policy_mlp.yaml)")
      ->required();
  app.add_option("--env", env_path, "imitation env config")->capture_default_str();
  app.add_option("--episodes", episodes, "episodes to evaluate (>= 1)")->capture_default_str();
  app.add_option("--seed", seed, "seed of the evaluation episodes")->capture_default_str();
  app.add_option("--trace", trace_path, "CSV of every step of every episode (default: none written)");
  app.add_option("--out", out_path, "YAML summary of the evaluation and the verdict (default: none written)");
  std::string sim_model, model_map;
  app.add_option("--sim-model", sim_model,
                 "a Cassie robot MJCF to evaluate on instead of the sim config's model (with --model-map: a model "
                 "the project did not write)");
  app.add_option(
      "--model-map", model_map,
      "name map of --sim-model's model (model/model_adapter.h; e.g. config/models/menagerie_cassie_map.yaml)");
  if (const auto status = parseCommandLine(app, argc, argv, "eval_imitation")) return *status;
  try {
    if (episodes < 1) throw ConfigError("--episodes must be >= 1");

    const std::string file = sim::resolvePath(policy_path);
    const control::ImitationPolicyFile policy = control::loadImitationPolicyFile(file, env::kObsDim, env::kActDim);
    const auto& net = policy.network;
    const double scale = policy.action_scale;
    env::ImitationEnvConfig ec = env::loadImitationEnvConfig(sim::resolvePath(env_path));
    ec.seed = seed;
    if (!model_map.empty() && sim_model.empty()) throw ConfigError("--model-map needs --sim-model (the robot's MJCF)");
    if (!sim_model.empty()) {
      // command-line paths: from the current directory, then the package root
      ec.sim.model_path = sim::resolvePath(sim_model);
      ec.sim.model_map = model_map.empty() ? "" : sim::resolvePath(model_map);
      std::cout << "[eval_imitation] model " << ec.sim.model_path
                << (model_map.empty() ? "" : " adapted with the name map " + ec.sim.model_map) << "\n";
    }
    if (std::abs(scale - ec.action_scale) > 1e-12) {
      std::cout << "[eval_imitation] note: the policy's action_scale " << scale << " differs from the env's "
                << ec.action_scale << "; using the policy's\n";
    }
    env::ImitationEnv env(ec);
    const double ref_speed = env.reference().forward_progression / env.reference().period();
    const double r_max = ec.reward.maximum();

    std::optional<AtomicFileWriter> trace_file;  // in place when every episode is written
    if (!trace_path.empty()) trace_file.emplace(trace_path);
    std::ofstream null_stream;
    std::ostream& trace = trace_file ? static_cast<std::ostream&>(trace_file->stream()) : null_stream;
    if (trace_file) {
      trace << "episode,step,phase,reward,joint,com,orient,pelvis_x,pelvis_y,pelvis_z,com_x,com_vx\n";
    }

    std::vector<env::EpisodeSummary> eps;
    for (int e = 0; e < episodes; ++e) {
      int step = 0;
      const env::EpisodeSummary ep = env::runEpisode(env, *net, scale, [&](const env::StepResult&) {
        ++step;
        if (!trace_file) return;
        const env::ImitationTerms& t = env.lastTerms();
        const sim::SensorSnapshot& s = env.sim().sensors();
        trace << e << "," << step << "," << env.phase() << "," << t.total << "," << t.joint << "," << t.com << ","
              << t.orient << "," << s.pelvis_position[0] << "," << s.pelvis_position[1] << "," << s.pelvis_position[2]
              << "," << s.com_position[0] << "," << s.com_velocity[0] << "\n";
      });
      eps.push_back(ep);
      std::cout << std::fixed << std::setprecision(3) << "episode " << e << ": " << ep.length << " steps, " << ep.ended
                << ", return " << ep.r_i << ", mean r_I " << ep.meanReward() << " (joint " << ep.joint / ep.length
                << ", com " << ep.com / ep.length << ", orient " << ep.orient / ep.length << "), speed " << ep.speed
                << " m/s\n";
    }

    std::vector<double> rets, per_step, speeds, lengths;
    int falls = 0;
    for (const env::EpisodeSummary& ep : eps) {
      rets.push_back(ep.r_i);
      per_step.push_back(ep.meanReward());
      speeds.push_back(ep.speed);
      lengths.push_back(ep.length);
      if (ep.fell) ++falls;
    }
    const double mean_r = mean(per_step), mean_speed = mean(speeds);
    const bool ok_falls = falls == 0;
    const bool ok_reward = mean_r >= 0.75 * r_max;
    const bool ok_speed = std::abs(mean_speed - ref_speed) <= 0.2 * ref_speed;
    std::cout << std::fixed << std::setprecision(3) << "[eval_imitation] " << episodes << " episodes of up to "
              << ec.episode_steps << " steps: falls " << falls << (ok_falls ? " (ok)" : " (bar: 0)")
              << "; mean per-step r_I " << mean_r << " of " << r_max << " (bar " << 0.75 * r_max
              << (ok_reward ? ", ok)" : ", missed)") << "; mean episodic r_I " << mean(rets) << "; forward speed "
              << mean_speed << " m/s vs reference " << ref_speed << " (bar +-20 %" << (ok_speed ? ", ok)" : ", missed)")
              << "; mean length " << mean(lengths) << "\n";
    const bool pass = ok_falls && ok_reward && ok_speed;
    if (trace_file) trace_file->commit();
    std::cout << "[eval_imitation] verdict: " << (pass ? "meets the expert bar" : "does NOT meet the expert bar")
              << "\n";
    if (!out_path.empty()) {
      YAML::Emitter y;
      y << YAML::BeginMap << YAML::Key << "policy" << YAML::Value << policy_path << YAML::Key << "env" << YAML::Value
        << env_path << YAML::Key << "model" << YAML::Value << ec.sim.model_path << YAML::Key << "model_map"
        << YAML::Value << ec.sim.model_map << YAML::Key << "episodes" << YAML::Value << episodes << YAML::Key << "seed"
        << YAML::Value << seed << YAML::Key << "falls" << YAML::Value << falls << YAML::Key << "mean_length"
        << YAML::Value << mean(lengths) << YAML::Key << "mean_episodic_return" << YAML::Value << mean(rets) << YAML::Key
        << "mean_step_reward" << YAML::Value << mean_r << YAML::Key << "reward_bar" << YAML::Value << 0.75 * r_max
        << YAML::Key << "forward_speed" << YAML::Value << mean_speed << YAML::Key << "reference_speed" << YAML::Value
        << ref_speed << YAML::Key << "meets_bar" << YAML::Value << pass << YAML::EndMap;
      writeFileAtomic(out_path, std::string(y.c_str()) + "\n");
    }
    return pass ? 0 : 2;
  } catch (const std::exception& e) {
    std::cerr << "[eval_imitation] error: " << e.what() << "\n";
    return 1;
  }
}
