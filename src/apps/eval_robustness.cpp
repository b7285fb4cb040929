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
// the envelopes, the aim and the provenance); scripts/plot_robustness.py draws the heat map. Every
// finished level is kept in DIR/levels.cache as it ends: a run that is stopped or fails goes on
// from there when started again with the same policy, env config, episodes, seed and commit
// (--fresh ignores it).
// Exit status: 0 done and the aim met (or none given), 1 usage or configuration error, 2 the aim
// is missed.
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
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

std::string fileDigest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return std::to_string(std::hash<std::string>{}(bytes.str()));
}

// the finished levels of an earlier run with the same inputs: key -> its episodes
using Cache = std::map<std::string, std::vector<env::EpisodeSummary>>;

Cache readCache(const std::string& path, const std::string& header) {
  Cache cache;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line) || line != header) return cache;
  while (std::getline(in, line)) {
    const auto tab = line.find('\t');
    if (tab == std::string::npos) continue;
    std::vector<env::EpisodeSummary> eps;
    std::stringstream rest(line.substr(tab + 1));
    std::string ep;
    bool ok = true;
    while (std::getline(rest, ep, ';')) {
      env::EpisodeSummary e;
      int fell = 0;
      std::stringstream f(ep);
      char c1, c2, c3, c4, c5, c6, c7;
      if (!(f >> e.length >> c1 >> fell >> c2 >> e.r_i >> c3 >> e.joint >> c4 >> e.com >> c5 >> e.orient >> c6 >>
            e.speed >> c7 >> e.lateral_drift)) {
        ok = false;  // a line cut by a kill: that level runs again
        break;
      }
      e.fell = fell != 0;
      e.ended = e.fell ? "fell" : "time limit";
      eps.push_back(e);
    }
    if (ok && !eps.empty()) cache[line.substr(0, tab)] = eps;
  }
  return cache;
}

std::string cacheLine(const std::string& key, const std::vector<env::EpisodeSummary>& eps) {
  std::ostringstream line;
  line.precision(17);
  line << key << "\t";
  for (std::size_t i = 0; i < eps.size(); ++i) {
    const env::EpisodeSummary& e = eps[i];
    line << (i ? ";" : "") << e.length << "," << (e.fell ? 1 : 0) << "," << e.r_i << "," << e.joint << "," << e.com
         << "," << e.orient << "," << e.speed << "," << e.lateral_drift;
  }
  return line.str() + "\n";
}

std::string levelKey(const env::ImitationEnvConfig& c) {
  std::ostringstream k;
  k << sim::describePerturbation(c.sim.perturbation) << "|" << c.sim.terrain << "|"
    << c.sim.terrain_config.cap(sim::terrainFromName(c.sim.terrain == "flat" ? "random" : c.sim.terrain));
  return k.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Robustness sweep of a deterministic imitation policy: fall rate, episode length, per-step r_I, speed "
      "and lateral drift under each named perturbation of a plan at each of its levels, the envelope "
      "without falls, and the plan's aim.",
      "eval_robustness"};
  app.footer("Exit status: 0 done and the aim met (or none), 1 usage or configuration error, 2 the aim is missed.");
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  std::string policy_path, env_path = "config/imitation.yaml", plan_path = "config/robustness/sweep.yaml", out_dir;
  std::string only;
  int episodes = 0;
  int threads = 2;
  bool fresh = false;
  app.add_option("policy", policy_path, "cassie_irl_mlp_v1 policy with action_scale (train_sac's policy_mlp.yaml)")
      ->required();
  app.add_option("--out", out_dir, "directory for robustness.csv and robustness.yaml")->required();
  app.add_option("--env", env_path, "imitation env config (its randomisation, if any, is turned off)")
      ->capture_default_str();
  app.add_option("--plan", plan_path, "the sweeps (config/robustness/sweep.yaml)")->capture_default_str();
  app.add_option("--episodes", episodes, "episodes per level (default: the plan's)");
  app.add_option("--only", only, "comma-separated sweep names to run (default: all)");
  app.add_option("--threads", threads, "episodes run on this many threads")->capture_default_str();
  app.add_flag("--fresh", fresh, "run every level again, ignoring DIR/levels.cache of an earlier run");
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

    // the levels an interrupted run of the same inputs finished
    std::filesystem::create_directories(out_dir);
    const std::string cache_path = out_dir + "/levels.cache";
    const std::string commit = gitCommit();  // at the start: the code the levels ran with
    const std::string header = "# eval_robustness levels v1\t" + fileDigest(policy_file) + "\t" +
                               fileDigest(sim::resolvePath(env_path)) + "\t" + std::to_string(plan.episodes) + "\t" +
                               std::to_string(plan.seed) + "\t" + commit;
    Cache cache = fresh ? Cache{} : readCache(cache_path, header);
    std::vector<std::vector<env::EpisodeSummary>> outcome(jobs.size());
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      const auto hit = cache.find(jobs[i].key);
      if (hit != cache.end() && static_cast<int>(hit->second.size()) == plan.episodes)
        outcome[i] = hit->second;
      else
        todo.push_back(i);
    }
    if (todo.size() < jobs.size()) {
      std::cout << "[eval_robustness] " << jobs.size() - todo.size() << " levels from " << cache_path
                << " (an earlier run with the same inputs; --fresh runs them again)\n";
    }
    {
      // the cache holds this run's inputs from here on: the finished levels, then each new one
      std::ostringstream keep;
      keep << header << "\n";
      for (std::size_t i = 0; i < jobs.size(); ++i) {
        if (!outcome[i].empty()) keep << cacheLine(jobs[i].key, outcome[i]);
      }
      writeFileAtomic(cache_path, keep.str());
    }
    std::ofstream cache_out(cache_path, std::ios::app);
    std::atomic<std::size_t> next{0}, done{jobs.size() - todo.size()};
    std::mutex print;
    std::string failure;
    auto worker = [&] {
      try {
        const control::ImitationPolicyFile policy =
            control::loadImitationPolicyFile(policy_file, env::kObsDim, env::kActDim);
        for (std::size_t t = next++; t < todo.size(); t = next++) {
          const std::size_t i = todo[t];
          env::ImitationEnv e(jobs[i].config);
          for (int k = 0; k < plan.episodes; ++k) outcome[i].push_back(env::runEpisode(e, *policy.network, scale));
          const std::size_t n = ++done;
          std::lock_guard<std::mutex> lock(print);
          cache_out << cacheLine(jobs[i].key, outcome[i]) << std::flush;
          int falls = 0;
          for (const auto& ep : outcome[i]) falls += ep.fell;
          std::cout << "[eval_robustness] " << n << "/" << jobs.size() << " " << plan.sweeps[jobs[i].sweep].name
                    << " = " << jobs[i].level << ": falls " << falls << "/" << plan.episodes << "\n"
                    << std::flush;
        }
      } catch (const std::exception& ex) {
        std::lock_guard<std::mutex> lock(print);
        failure = ex.what();
        next = todo.size();
      }
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
    if (!failure.empty()) {
      throw std::runtime_error(failure + " (the levels finished so far are kept in " + cache_path +
                               "; fix the cause and run the same command again to go on)");
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::vector<env::RobustnessResult> results;
    for (std::size_t i = 0; i < level_job.size(); ++i) {
      results.push_back(
          env::summariseLevel(plan.sweeps[level_job[i].first].name, level_value[i], outcome[level_job[i].second]));
    }

    std::ostringstream csv;
    csv << "sweep,parameter,unit,level,episodes,falls,fall_rate,mean_length,mean_step_r_i,speed,lateral_drift\n";
    YAML::Emitter y;
    y << YAML::BeginMap;
    y << YAML::Key << "policy" << YAML::Value << policy_path << YAML::Key << "env" << YAML::Value << env_path;
    y << YAML::Key << "plan" << YAML::Value << plan_path << YAML::Key << "episodes_per_level" << YAML::Value
      << plan.episodes << YAML::Key << "seed" << YAML::Value << plan.seed;
    y << YAML::Key << "commit" << YAML::Value << commit << YAML::Key << "command" << YAML::Value
      << commandLine(argc, argv) << YAML::Key << "machine" << YAML::Value << machineDescription() << YAML::Key
      << "threads" << YAML::Value << threads << YAML::Key << "wall_seconds" << YAML::Value << wall;
    y << YAML::Key << "sweeps" << YAML::Value << YAML::BeginSeq;
    std::cout << std::fixed;
    for (const env::RobustnessSweep& s : plan.sweeps) {
      const std::string what = s.terrain.empty() ? s.parameter : "terrain " + s.terrain;
      std::cout << "\n"
                << s.name << " (" << what << ", " << s.unit() << ")\n"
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
                  << std::setprecision(3) << std::setw(8) << r.mean_step_r_i << "  " << std::setw(5) << r.speed << "  "
                  << std::setw(5) << r.lateral_drift << "\n";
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
              << "/robustness.csv and robustness.yaml"
              << (plan.aim.empty() ? ""
                  : aim_met        ? "; aim met"
                                   : "; aim MISSED")
              << "\n";
    return aim_met ? 0 : 2;
  } catch (const std::exception& e) {
    std::cerr << "[eval_robustness] error: " << e.what() << "\n";
    return 1;
  }
}
