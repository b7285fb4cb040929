#include "cassie_irl/env/robustness.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/yaml_config.h"

namespace cassie_irl::env {
namespace {

double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double& terrainCap(sim::TerrainConfig& c, sim::TerrainType t) {
  switch (t) {
    case sim::TerrainType::kRandom:
      return c.random_cap;
    case sim::TerrainType::kGradual:
      return c.gradual_cap;
    case sim::TerrainType::kGravel:
      return c.gravel_cap;
    case sim::TerrainType::kSine:
      return c.sine_cap;
    case sim::TerrainType::kFlat:
      break;
  }
  throw ConfigError("a terrain sweep needs a rough terrain (random, gradual, gravel, sine), not flat");
}

}  // namespace

std::string RobustnessSweep::unit() const {
  return terrain.empty() ? sim::perturbationParameter(parameter).unit : "m (height cap)";
}

RobustnessPlan loadRobustnessPlan(const std::string& path) {
  const YAML::Node n = loadYamlFile(path, "robustness plan");
  checkKeys(n, {"episodes", "seed", "sweeps", "aim"}, path);
  RobustnessPlan plan;
  readKey(n, "episodes", plan.episodes, path);
  readKey(n, "seed", plan.seed, path);
  requireRange(plan.episodes, 1, 10000, path, "episodes", "per level");
  const YAML::Node sweeps = n["sweeps"];
  if (!sweeps || !sweeps.IsSequence() || sweeps.size() == 0) {
    throw ConfigError("config '" + path + "': sweeps must be a non-empty list of {name, parameter or terrain, levels}");
  }
  for (std::size_t i = 0; i < sweeps.size(); ++i) {
    const YAML::Node s = sweeps[i];
    const std::string where = "sweeps[" + std::to_string(i) + "].";
    checkKeys(s, {"name", "parameter", "terrain", "levels", "with"}, path, where);
    RobustnessSweep sweep;
    readKey(s, "name", sweep.name, path, nullptr, where);
    readKey(s, "parameter", sweep.parameter, path, nullptr, where);
    readKey(s, "terrain", sweep.terrain, path, nullptr, where);
    readKey(s, "levels", sweep.levels, path, nullptr, where);
    if (sweep.name.empty()) throw ConfigError("config '" + path + "': " + where + "name is missing");
    for (const RobustnessSweep& other : plan.sweeps) {
      if (other.name == sweep.name)
        throw ConfigError("config '" + path + "': two sweeps are named '" + sweep.name + "'");
    }
    const std::string what = "config '" + path + "' sweep '" + sweep.name + "'";
    if (sweep.parameter.empty() == sweep.terrain.empty()) {
      throw ConfigError(what + ": give exactly one of parameter (sim/perturbation.h) or terrain");
    }
    if (sweep.levels.empty()) throw ConfigError(what + ": levels is empty");
    sweep.with = sim::readPerturbation(s["with"], sim::Perturbation{}, path, where + "with.");
    for (std::size_t l = 0; l < sweep.levels.size(); ++l) {
      const std::string level = what + ", level " + std::to_string(l);
      if (!sweep.parameter.empty()) {
        sim::Perturbation probe = sweep.with;
        sim::setPerturbationParameter(probe, sweep.parameter, sweep.levels[l], level);
      } else {
        sim::TerrainConfig probe;
        terrainCap(probe, sim::terrainFromName(sweep.terrain));
        requireAbove(sweep.levels[l], 0.0, 2.0, path, "sweep '" + sweep.name + "' level " + std::to_string(l),
                     "m (a height cap; the flat robot is every other sweep's nominal level)");
      }
    }
    plan.sweeps.push_back(sweep);
  }
  if (const YAML::Node aim = n["aim"]) {
    if (!aim.IsSequence()) throw ConfigError("config '" + path + "': aim must be a list of {sweep, lo, hi}");
    for (std::size_t i = 0; i < aim.size(); ++i) {
      const std::string where = "aim[" + std::to_string(i) + "].";
      checkKeys(aim[i], {"sweep", "lo", "hi"}, path, where);
      RobustnessAim a;
      readKey(aim[i], "sweep", a.sweep, path, nullptr, where);
      readKey(aim[i], "lo", a.lo, path, nullptr, where);
      readKey(aim[i], "hi", a.hi, path, nullptr, where);
      const bool known = std::any_of(plan.sweeps.begin(), plan.sweeps.end(),
                                     [&](const RobustnessSweep& s) { return s.name == a.sweep; });
      if (!known)
        throw ConfigError("config '" + path + "': " + where + "sweep '" + a.sweep + "' is not a sweep of the plan");
      if (!(a.lo <= a.hi)) throw ConfigError("config '" + path + "': " + where + " needs lo <= hi");
      plan.aim.push_back(a);
    }
  }
  return plan;
}

ImitationEnvConfig robustnessLevelConfig(const ImitationEnvConfig& base, const RobustnessPlan& plan,
                                         const RobustnessSweep& sweep, double level) {
  ImitationEnvConfig c = base;
  c.seed = plan.seed;
  c.randomisation = {};
  c.evaluation_maps = true;
  c.first_eval_map = 0;
  sim::Perturbation p = c.sim.perturbation;
  for (const sim::PerturbationParameter& param : sim::perturbationParameters()) {
    const double v = sweep.with.*param.field;
    if (v != sim::Perturbation{}.*param.field) p.*param.field = v;
  }
  if (!sweep.parameter.empty()) {
    sim::setPerturbationParameter(p, sweep.parameter, level, "sweep '" + sweep.name + "'");
  } else {
    c.terrain = sweep.terrain;
    c.sim.terrain = sweep.terrain;
    terrainCap(c.sim.terrain_config, sim::terrainFromName(sweep.terrain)) = level;
  }
  c.sim.perturbation = p;
  return c;
}

RobustnessResult summariseLevel(const std::string& sweep, double level, const std::vector<EpisodeSummary>& episodes) {
  RobustnessResult r;
  r.sweep = sweep;
  r.level = level;
  r.episodes = static_cast<int>(episodes.size());
  std::vector<double> lengths, rewards, speeds, drifts;
  for (const EpisodeSummary& e : episodes) {
    r.falls += e.fell ? 1 : 0;
    lengths.push_back(e.length);
    rewards.push_back(e.meanReward());
    speeds.push_back(e.speed);
    drifts.push_back(e.lateral_drift);
  }
  r.mean_length = mean(lengths);
  r.mean_step_r_i = mean(rewards);
  r.speed = mean(speeds);
  r.lateral_drift = mean(drifts);
  return r;
}

std::optional<double> nominalLevel(const RobustnessSweep& sweep, double motor_delay_ms) {
  // a terrain sweep starts from its lowest cap (the flat ground is the other sweeps' nominal level)
  if (!sweep.terrain.empty()) return *std::min_element(sweep.levels.begin(), sweep.levels.end());
  double nominal = 0.0;
  if (sweep.parameter == "motor_delay")
    nominal = motor_delay_ms;
  else if (!sweep.parameter.empty())
    nominal = sim::Perturbation{}.*sim::perturbationParameter(sweep.parameter).field;
  for (double l : sweep.levels) {
    if (std::abs(l - nominal) < 1e-9) return l;
  }
  return std::nullopt;
}

std::optional<Envelope> robustnessEnvelope(const RobustnessSweep& sweep, const std::vector<RobustnessResult>& results,
                                           double motor_delay_ms) {
  std::vector<std::pair<double, int>> levels;  // (level, falls) in level order
  for (const RobustnessResult& r : results) {
    if (r.sweep == sweep.name) levels.emplace_back(r.level, r.falls);
  }
  std::sort(levels.begin(), levels.end());
  const std::optional<double> nominal = nominalLevel(sweep, motor_delay_ms);
  if (!nominal) return std::nullopt;
  const auto at = std::find_if(levels.begin(), levels.end(), [&](const auto& l) { return l.first == *nominal; });
  if (at == levels.end() || at->second > 0) return std::nullopt;
  auto lo = at, hi = at;
  while (lo != levels.begin() && std::prev(lo)->second == 0) --lo;
  while (std::next(hi) != levels.end() && std::next(hi)->second == 0) ++hi;
  return Envelope{lo->first, hi->first};
}

}  // namespace cassie_irl::env
