// Evaluates a deterministic policy of the reference-tracking MDP (train_sac's policy_mlp.yaml) on
// held-out maps of a terrain: episodes of the env config's length (600 steps in
// config/adaptation/), maps from the evaluation stream (env::evaluationMapSeed, never a training
// map), every reward term of the config logged. Metrics per episode and their mean with a 95 %
// Student-t interval over the episodes (analysis/locomotion_metrics.h has the definitions).
//
//   eval_adaptation POLICY.yaml --env config/adaptation/base.yaml [--terrain gravel]
//                   [--episodes 10] [--first-map 0] [--seed 30000] [--flight-force 10]
//                   [--trace FILE.csv] [--trace-episodes 1] [--out EVAL.yaml]
//
// Exit status 0 on success, 1 on a usage or configuration error (the message names the option or
// file and the fix).
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>

#include "cassie_irl/analysis/locomotion_metrics.h"
#include "cassie_irl/common/cli.h"
#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/files.h"
#include "cassie_irl/common/provenance.h"
#include "cassie_irl/control/policy_network.h"
#include "cassie_irl/env/imitation.h"

using namespace cassie_irl;

namespace {

void emitInterval(YAML::Emitter& y, const std::string& key, const std::vector<double>& v) {
  const analysis::Interval i = analysis::meanInterval95(v);
  y << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "mean" << YAML::Value << i.mean
    << YAML::Key << "ci95" << YAML::Value << i.half_width << YAML::Key << "n" << YAML::Value << i.n << YAML::EndMap;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Evaluates a policy on held-out terrain maps (stage four): falls, sagittal speed, travel, lateral "
      "drift, lateral velocity std, flight fraction, every reward term."};
  std::string policy_path, env_path = "config/adaptation/base.yaml", terrain, trace_path, out_path;
  int episodes = 10, trace_episodes = 1;
  std::uint64_t first_map = 0, seed = 30000;
  double flight_force = 10.0;
  app.add_option("policy", policy_path, "cassie_irl_mlp_v1 policy with action_scale (train_sac's policy_mlp.yaml)")
      ->required();
  app.add_option("--env", env_path, "env config (terrain, reward terms, episode length)")->capture_default_str();
  app.add_option("--terrain", terrain, "terrain to evaluate on (overrides the env config's; not 'mixed')");
  app.add_option("--episodes", episodes, "episodes, each on its own held-out map")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--first-map", first_map, "index of the first evaluation map (episode e: map first + e)")
      ->capture_default_str();
  app.add_option("--seed", seed, "seed of the start phases")->capture_default_str();
  app.add_option("--flight-force", flight_force, "N: a foot below this vertical force is off the ground")
      ->capture_default_str();
  app.add_option("--trace", trace_path, "CSV of every step of the first --trace-episodes episodes");
  app.add_option("--trace-episodes", trace_episodes, "episodes written to the trace")->capture_default_str();
  app.add_option("--out", out_path, "YAML with the per-episode metrics and their summary");
  if (const auto status = parseCommandLine(app, argc, argv, "eval_adaptation")) return *status;
  try {
    const std::string file = sim::resolvePath(policy_path);
    const control::ImitationPolicyFile policy = control::loadImitationPolicyFile(file, env::kObsDim, env::kActDim);
    env::ImitationEnvConfig ec = env::loadImitationEnvConfig(sim::resolvePath(env_path));
    if (!terrain.empty()) {
      if (terrain == "mixed") throw ConfigError("--terrain: evaluate on one terrain at a time, not 'mixed'");
      sim::terrainFromName(terrain);
      ec.terrain = terrain;
      ec.sim.terrain = terrain;
    }
    if (ec.terrain == "mixed") {
      throw ConfigError("env config '" + env_path + "' trains on mixed terrain; name the terrain with --terrain");
    }
    ec.seed = seed;
    ec.evaluation_maps = true;
    ec.first_eval_map = first_map;
    if (std::abs(policy.action_scale - ec.action_scale) > 1e-12) {
      throw ConfigError("policy '" + file + "' has action_scale " + std::to_string(policy.action_scale) +
                        " but env config '" + env_path + "' has " + std::to_string(ec.action_scale) +
                        "; evaluate with the env config it was trained with");
    }
    env::ImitationEnv env(ec);
    const double dt = ec.sim.control_steps * env.sim().physicsTimestep();

    std::optional<AtomicFileWriter> trace_file;  // in place when every episode is written
    if (!trace_path.empty()) trace_file.emplace(trace_path);
    std::ofstream null_stream;
    std::ostream& trace = trace_file ? static_cast<std::ostream&>(trace_file->stream()) : null_stream;
    if (trace_file) {
      trace << "episode,step,time,com_x,com_y,com_z,com_vx,com_vy,force_left,force_right,reward,r_imitation,"
               "r_hand,r_theta,r_regulariser\n";
      trace << std::setprecision(6);
    }

    std::cout << "[eval_adaptation] " << policy_path << " on '" << (ec.terrain.empty() ? ec.sim.terrain : ec.terrain)
              << "', " << episodes << " held-out maps from evaluation map " << first_map << ", episodes of "
              << ec.episode_steps << " steps; reward " << env.rewardSum().describe() << "\n";
    Eigen::VectorXd obs(env::kObsDim), out(env::kActDim);
    env::Action a{};
    std::vector<analysis::LocomotionMetrics> metrics;
    std::vector<double> returns;
    std::vector<std::uint64_t> maps;
    std::vector<int> phases;
    std::vector<std::array<double, 4>> term_means;
    for (int e = 0; e < episodes; ++e) {
      env.reset(obs.data());
      maps.push_back(env.mapSeed());
      phases.push_back(env.phase());
      analysis::LocomotionTrace t;
      t.dt = dt;
      t.com_x0 = env.sim().sensors().com_position[0];
      t.com_y0 = env.sim().sensors().com_position[1];
      double ret = 0.0;
      std::array<double, 4> terms{};
      for (;;) {
        policy.network->evaluate(obs, out);
        for (int k = 0; k < env::kActDim; ++k) a[k] = policy.action_scale * out(k);
        const env::StepResult r = env.step(a, obs.data());
        const sim::SensorSnapshot& s = env.sim().sensors();
        const env::RewardBreakdown& b = env.lastRewards();
        t.com_x.push_back(s.com_position[0]);
        t.com_y.push_back(s.com_position[1]);
        t.com_vx.push_back(s.com_velocity[0]);
        t.com_vy.push_back(s.com_velocity[1]);
        t.force_left.push_back(s.foot_wrench[0][2]);
        t.force_right.push_back(s.foot_wrench[1][2]);
        ret += r.reward;
        terms[0] += b.imitation;
        terms[1] += b.hand;
        terms[2] += b.learned;
        terms[3] += b.regulariser;
        if (trace_file && e < trace_episodes) {
          trace << e << "," << env.steps() << "," << s.time << "," << s.com_position[0] << "," << s.com_position[1]
                << "," << s.com_position[2] << "," << s.com_velocity[0] << "," << s.com_velocity[1] << ","
                << s.foot_wrench[0][2] << "," << s.foot_wrench[1][2] << "," << r.reward << "," << b.imitation << ","
                << b.hand << "," << b.learned << "," << b.regulariser << "\n";
        }
        if (r.terminated) {
          t.fell = true;
          break;
        }
        if (r.truncated) break;
      }
      const analysis::LocomotionMetrics m = analysis::computeLocomotionMetrics(t, ec.episode_steps, flight_force);
      for (double& v : terms) v /= std::max(1, m.length);
      metrics.push_back(m);
      returns.push_back(ret);
      term_means.push_back(terms);
      std::cout << std::fixed << std::setprecision(3) << "episode " << e << " (map " << first_map + e << ", phase "
                << phases.back() << "): " << m.length << " steps" << (m.fell ? ", fell" : "") << ", speed "
                << m.mean_speed << " m/s (walking " << m.mean_speed_walking << "), travel " << m.travel << " m, drift "
                << m.drift_final << " (max " << m.drift_max << ") m, lateral v std " << m.lateral_velocity_std
                << " m/s, flight " << m.flight_fraction << ", return " << ret << "\n";
    }
    if (trace_file) trace_file->commit();

    auto column = [&](auto get) {
      std::vector<double> v;
      for (const auto& m : metrics) v.push_back(get(m));
      return v;
    };
    int falls = 0;
    for (const auto& m : metrics) falls += m.fell ? 1 : 0;
    const auto speed = column([](const analysis::LocomotionMetrics& m) { return m.mean_speed; });
    const analysis::Interval si = analysis::meanInterval95(speed);
    std::cout << std::fixed << std::setprecision(3) << "[eval_adaptation] falls " << falls << "/" << episodes
              << "; mean sagittal speed " << si.mean << " +- " << si.half_width << " m/s (95 % t interval over "
              << episodes << " episodes)\n";

    if (!out_path.empty()) {
      YAML::Emitter y;
      y << YAML::BeginMap;
      y << YAML::Key << "policy" << YAML::Value << policy_path << YAML::Key << "env" << YAML::Value << env_path;
      y << YAML::Key << "terrain" << YAML::Value << env.mapTerrain();
      y << YAML::Key << "reward" << YAML::Value << env.rewardSum().describe();
      y << YAML::Key << "episodes" << YAML::Value << episodes << YAML::Key << "episode_steps" << YAML::Value
        << ec.episode_steps << YAML::Key << "first_map" << YAML::Value << first_map << YAML::Key << "seed"
        << YAML::Value << seed << YAML::Key << "flight_force" << YAML::Value << flight_force;
      y << YAML::Key << "commit" << YAML::Value << gitCommit();
      y << YAML::Key << "summary" << YAML::Value << YAML::BeginMap;
      y << YAML::Key << "falls" << YAML::Value << falls;
      emitInterval(y, "length", column([](const auto& m) { return double(m.length); }));
      emitInterval(y, "mean_speed", speed);
      emitInterval(y, "mean_speed_walking", column([](const auto& m) { return m.mean_speed_walking; }));
      emitInterval(y, "travel", column([](const auto& m) { return m.travel; }));
      emitInterval(y, "drift_final", column([](const auto& m) { return m.drift_final; }));
      emitInterval(y, "drift_max", column([](const auto& m) { return m.drift_max; }));
      emitInterval(y, "lateral_velocity_std", column([](const auto& m) { return m.lateral_velocity_std; }));
      emitInterval(y, "flight_fraction", column([](const auto& m) { return m.flight_fraction; }));
      emitInterval(y, "return", returns);
      y << YAML::EndMap;
      y << YAML::Key << "per_episode" << YAML::Value << YAML::BeginSeq;
      for (std::size_t e = 0; e < metrics.size(); ++e) {
        const auto& m = metrics[e];
        y << YAML::Flow << YAML::BeginMap << YAML::Key << "map_index" << YAML::Value << first_map + e << YAML::Key
          << "map" << YAML::Value << maps[e] << YAML::Key << "phase" << YAML::Value << phases[e] << YAML::Key
          << "length" << YAML::Value << m.length << YAML::Key << "fell" << YAML::Value << m.fell << YAML::Key
          << "mean_speed" << YAML::Value << m.mean_speed << YAML::Key << "mean_speed_walking" << YAML::Value
          << m.mean_speed_walking << YAML::Key << "travel" << YAML::Value << m.travel << YAML::Key << "drift_final"
          << YAML::Value << m.drift_final << YAML::Key << "drift_max" << YAML::Value << m.drift_max << YAML::Key
          << "lateral_velocity_std" << YAML::Value << m.lateral_velocity_std << YAML::Key << "flight_fraction"
          << YAML::Value << m.flight_fraction << YAML::Key << "return" << YAML::Value << returns[e] << YAML::Key
          << "r_imitation" << YAML::Value << term_means[e][0] << YAML::Key << "r_hand" << YAML::Value
          << term_means[e][1] << YAML::Key << "r_theta" << YAML::Value << term_means[e][2] << YAML::Key
          << "r_regulariser" << YAML::Value << term_means[e][3] << YAML::EndMap;
      }
      y << YAML::EndSeq << YAML::EndMap;
      writeFileAtomic(out_path, std::string(y.c_str()) + "\n");
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "[eval_adaptation] error: " << e.what() << "\n";
    return 1;
  }
}
