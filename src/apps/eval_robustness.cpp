// Robustness sweep of a deterministic imitation policy (issue 21): the policy walks the imitation
// MDP under each named perturbation of a plan (config/robustness/sweep.yaml; sim/perturbation.h
// names the parameters) at each of its levels, and on terrain; per level: fall rate, mean episode
// length, per-step r_I, forward speed and lateral drift over the plan's episodes (the same start
// phases at every level). Also the envelope of each sweep (the widest range of levels around the
// nominal one without a fall) and the plan's aim.
//
//   eval_robustness POLICY.yaml --out DIR [--env config/imitation.yaml]
//                   [--plan config/robustness/sweep.yaml] [--episodes N] [--only a,b] [--threads 2]
//
// Writes DIR/robustness.csv (one row per sweep and level) and DIR/robustness.yaml (the same with
// the envelopes, the aim and the provenance); scripts/plot_robustness.py draws the heat map.
// Exit status: 0 done and the aim met (or none given), 1 usage or configuration error, 2 the aim
// is missed.
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "cassie_irl/common/cli.h"
#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/files.h"
#include "cassie_irl/common/provenance.h"
#include "cassie_irl/control/policy_network.h"
#include "cassie_irl/env/robustness.h"

using namespace cassie_irl;

namespace {

struct Job {
  std::size_t sweep = 0;
  double level = 0.0;
  env::ImitationEnvConfig config;
  std::string key;  // levels with the same key are the same experiment (run once)
};

std::string levelKey(const env::ImitationEnvConfig& c) {
  std::ostringstream k;
  k << sim::describePerturbation(c.sim.perturbation) << "|" << c.sim.terrain << "|"
    << c.sim.terrain_config.cap(sim::terrainFromName(c.sim.terrain == "flat" ? "random" : c.sim.terrain));
  return k.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Robustness sweep of a deterministic imitation policy: fall rate, episode length, per-step r_I, speed "
               "and lateral drift under each named perturbation of a plan at each of its levels, the envelope "
               "without falls, and the plan's aim.",
               "eval_robustness"};
  app.footer("Exit status: 0 done and the aim met (or none), 1 usage or configuration error, 2 the aim is missed.");
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  std::string policy_path, env_path = "config/imitation.yaml", plan_path = "config/robustness/sweep.yaml", out_dir;
  std::string only;
  int episodes = 0;
  int threads = 2;
  app.add_option("policy", policy_path, "cassie_irl_mlp_v1 policy with action_scale (train_sac's policy_mlp.yaml)")
      ->required();
  app.add_option("--out", out_dir, "directory for robustness.csv and robustness.yaml")->required();
  app.add_option("--env", env_path, "imitation env config (its randomisation, if any, is turned off)")
      ->capture_default_str();
  app.add_option("--plan", plan_path, "the sweeps (config/robustness/sweep.yaml)")->capture_default_str();
  app.add_option("--episodes", episodes, "episodes per level (default: the plan's)");
  app.add_option("--only", only, "comma-separated sweep names to run (default: all)");
  app.add_option("--threads", threads, "episodes run on this many threads")->capture_default_str();
  if (const auto status = parseCommandLine(app, argc, argv, "eval_robustness")) return *status;
  try {
    if (threads < 1 || threads > 64) throw ConfigError("--threads must be in [1, 64]");
    const auto start = std::chrono::steady_clock::now();
    const std::string policy_file = sim::resolvePath(policy_path);
    const double scale = control::loadImitationPolicyFile(policy_file, env::kObsDim, env::kActDim).action_scale;
    env::RobustnessPlan plan = env::loadRobustnessPlan(sim::resolvePath(plan_path));
    if (episodes > 0) plan.episodes = episodes;
    if (!only.empty()) {
      std::vector<env::RobustnessSweep> kept;
      std::stringstream names(only);
      std::string name;
      while (std::getline(names, name, ',')) {
        const auto it = std::find_if(plan.sweeps.begin(), plan.sweeps.end(),
                                     [&](const env::RobustnessSweep& s) { return s.name == name; });
        if (it == plan.sweeps.end()) throw ConfigError("--only: '" + name + "' is not a sweep of " + plan_path);
        kept.push_back(*it);
      }
      plan.sweeps = kept;
      plan.aim.erase(std::remove_if(plan.aim.begin(), plan.aim.end(),
                                    [&](const env::RobustnessAim& a) {
                                      return std::none_of(kept.begin(), kept.end(), [&](const env::RobustnessSweep& s) {
                                        return s.name == a.sweep;
                                      });
                                    }),
                     plan.aim.end());
    }
    const env::ImitationEnvConfig base = env::loadImitationEnvConfig(sim::resolvePath(env_path));
    if (base.randomisation.enabled()) {
      std::cout << "[eval_robustness] note: " << env_path << " randomises " << base.randomisation.ranges.size()
                << " parameters; the sweep turns that off and sets one parameter at a time\n";
    }
    const double motor_delay_ms = base.sim.motor.delay_steps * 0.5;

    // the jobs, one per distinct experiment (the nominal level of many sweeps runs once)
    std::vector<Job> jobs;
    std::map<std::string, std::size_t> first_of;
    std::vector<std::pair<std::size_t, std::size_t>> level_job;  // (sweep, job) per level, in order
    std::vector<double> level_value;
    for (std::size_t s = 0; s < plan.sweeps.size(); ++s) {
      for (double level : plan.sweeps[s].levels) {
        Job j{s, level, env::robustnessLevelConfig(base, plan, plan.sweeps[s], level), ""};
        j.key = levelKey(j.config);
        auto [it, fresh] = first_of.emplace(j.key, jobs.size());
        if (fresh) jobs.push_back(j);
        level_job.emplace_back(s, it->second);
        level_value.push_back(level);
      }
    }
    std::cout << "[eval_robustness] " << policy_path << ": " << plan.sweeps.size() << " sweeps, " << level_job.size()
              << " levels (" << jobs.size() << " distinct) x " << plan.episodes << " episodes on " << threads
              << " threads\n";

    std::vector<std::vector<env::EpisodeSummary>> outcome(jobs.size());
    std::atomic<std::size_t> next{0}, done{0};
    std::mutex print;
    std::string failure;
    auto worker = [&] {
      try {
        const control::ImitationPolicyFile policy =
            control::loadImitationPolicyFile(policy_file, env::kObsDim, env::kActDim);
        for (std::size_t i = next++; i < jobs.size(); i = next++) {
          env::ImitationEnv e(jobs[i].config);
          for (int k = 0; k < plan.episodes; ++k) outcome[i].push_back(env::runEpisode(e, *policy.network, scale));
          const std::size_t n = ++done;
          std::lock_guard<std::mutex> lock(print);
          int falls = 0;
          for (const auto& ep : outcome[i]) falls += ep.fell;
          std::cout << "[eval_robustness] " << n << "/" << jobs.size() << " " << plan.sweeps[jobs[i].sweep].name
                    << " = " << jobs[i].level << ": falls " << falls << "/" << plan.episodes << "\n"
                    << std::flush;
        }
      } catch (const std::exception& ex) {
        std::lock_guard<std::mutex> lock(print);
        failure = ex.what();
        next = jobs.size();
      }
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
    if (!failure.empty()) throw std::runtime_error(failure);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::vector<env::RobustnessResult> results;
    for (std::size_t i = 0; i < level_job.size(); ++i) {
      results.push_back(env::summariseLevel(plan.sweeps[level_job[i].first].name, level_value[i],
                                            outcome[level_job[i].second]));
    }

    std::filesystem::create_directories(out_dir);
    std::ostringstream csv;
    csv << "sweep,parameter,unit,level,episodes,falls,fall_rate,mean_length,mean_step_r_i,speed,lateral_drift\n";
    YAML::Emitter y;
    y << YAML::BeginMap;
    y << YAML::Key << "policy" << YAML::Value << policy_path << YAML::Key << "env" << YAML::Value << env_path;
    y << YAML::Key << "plan" << YAML::Value << plan_path << YAML::Key << "episodes_per_level" << YAML::Value
      << plan.episodes << YAML::Key << "seed" << YAML::Value << plan.seed;
    y << YAML::Key << "commit" << YAML::Value << gitCommit() << YAML::Key << "command" << YAML::Value
      << commandLine(argc, argv) << YAML::Key << "machine" << YAML::Value << machineDescription() << YAML::Key
      << "threads" << YAML::Value << threads << YAML::Key << "wall_seconds" << YAML::Value << wall;
    y << YAML::Key << "sweeps" << YAML::Value << YAML::BeginSeq;
    std::cout << std::fixed;
    for (const env::RobustnessSweep& s : plan.sweeps) {
      const std::string what = s.terrain.empty() ? s.parameter : "terrain " + s.terrain;
      std::cout << "\n" << s.name << " (" << what << ", " << s.unit() << ")\n"
                << "  level      falls  length  r_I/step  speed  drift\n";
      y << YAML::BeginMap << YAML::Key << "name" << YAML::Value << s.name << YAML::Key
        << (s.terrain.empty() ? "parameter" : "terrain") << YAML::Value << (s.terrain.empty() ? s.parameter : s.terrain)
        << YAML::Key << "unit" << YAML::Value << s.unit();
      if (sim::describePerturbation(s.with) != "nominal") {
        y << YAML::Key << "with" << YAML::Value << sim::describePerturbation(s.with);
      }
      y << YAML::Key << "levels" << YAML::Value << YAML::BeginSeq;
      for (const env::RobustnessResult& r : results) {
        if (r.sweep != s.name) continue;
        std::cout << "  " << std::setw(9) << std::setprecision(3) << r.level << "  " << std::setw(2) << r.falls << "/"
                  << r.episodes << "  " << std::setw(6) << std::setprecision(1) << r.mean_length << "  "
                  << std::setprecision(3) << std::setw(8) << r.mean_step_r_i << "  " << std::setw(5) << r.speed
                  << "  " << std::setw(5) << r.lateral_drift << "\n";
        csv << s.name << "," << what << "," << s.unit() << "," << r.level << "," << r.episodes << "," << r.falls << ","
            << r.fallRate() << "," << r.mean_length << "," << r.mean_step_r_i << "," << r.speed << ","
            << r.lateral_drift << "\n";
        y << YAML::Flow << YAML::BeginMap << YAML::Key << "level" << YAML::Value << r.level << YAML::Key << "falls"
          << YAML::Value << r.falls << YAML::Key << "episodes" << YAML::Value << r.episodes << YAML::Key
          << "mean_length" << YAML::Value << r.mean_length << YAML::Key << "mean_step_r_i" << YAML::Value
          << r.mean_step_r_i << YAML::Key << "speed" << YAML::Value << r.speed << YAML::Key << "lateral_drift"
          << YAML::Value << r.lateral_drift << YAML::EndMap;
      }
      y << YAML::EndSeq;
      const auto envelope = env::robustnessEnvelope(s, results, motor_delay_ms);
      y << YAML::Key << "envelope" << YAML::Value;
      if (envelope) {
        y << YAML::Flow << YAML::BeginSeq << envelope->lo << envelope->hi << YAML::EndSeq;
        std::cout << "  never falls over [" << std::setprecision(3) << envelope->lo << ", " << envelope->hi << "] "
                  << s.unit() << "\n";
      } else {
        y << YAML::Null;
        std::cout << "  envelope: none (the nominal level falls, or the sweep has no nominal level)\n";
      }
      y << YAML::EndMap;
    }
    y << YAML::EndSeq;
    bool aim_met = true;
    if (!plan.aim.empty()) {
      std::cout << "\naim (no fall at any level in the range):\n";
      y << YAML::Key << "aim" << YAML::Value << YAML::BeginSeq;
      for (const env::RobustnessAim& a : plan.aim) {
        int falls = 0, levels = 0;
        for (const env::RobustnessResult& r : results) {
          if (r.sweep == a.sweep && r.level >= a.lo - 1e-12 && r.level <= a.hi + 1e-12) falls += r.falls, ++levels;
        }
        const bool met = falls == 0 && levels > 0;
        aim_met &= met;
        std::cout << "  " << std::setw(18) << std::left << a.sweep << std::right << " [" << std::setprecision(3) << a.lo
                  << ", " << a.hi << "]: " << (met ? "met" : "MISSED") << " (" << falls << " falls over " << levels
                  << " levels)\n";
        y << YAML::Flow << YAML::BeginMap << YAML::Key << "sweep" << YAML::Value << a.sweep << YAML::Key << "lo"
          << YAML::Value << a.lo << YAML::Key << "hi" << YAML::Value << a.hi << YAML::Key << "falls" << YAML::Value
          << falls << YAML::Key << "met" << YAML::Value << met << YAML::EndMap;
      }
      y << YAML::EndSeq << YAML::Key << "aim_met" << YAML::Value << aim_met;
    }
    y << YAML::EndMap;
    writeFileAtomic(out_dir + "/robustness.csv", csv.str());
    writeFileAtomic(out_dir + "/robustness.yaml", std::string(y.c_str()) + "\n");
    std::cout << "\n[eval_robustness] " << std::setprecision(0) << wall << " s; wrote " << out_dir
              << "/robustness.csv and robustness.yaml" << (plan.aim.empty() ? "" : aim_met ? "; aim met" : "; aim MISSED")
              << "\n";
    return aim_met ? 0 : 2;
  } catch (const std::exception& e) {
    std::cerr << "[eval_robustness] error: " << e.what() << "\n";
    return 1;
  }
}
