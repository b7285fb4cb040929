// Robustness sweeps (eval_robustness): a deterministic imitation policy evaluated on the imitation
// MDP under named perturbations (sim/perturbation.h), each at several levels, and on terrain.
//
// A plan (config/robustness/sweep.yaml):
//   episodes: 10                  # per level
//   seed: 30000                   # the env's seed: the same start phases at every level
//   sweeps:
//     - {name: payload, parameter: payload_mass, levels: [0, 2.5, 5, 7.5, 10], with: {payload_z: 0.1}}
//     - {name: gravel, terrain: gravel, levels: [0.02, 0.05, 0.1]}  # levels: the terrain's cap (m, > 0)
//   aim:                          # optional: levels that must never fell the policy
//     - {sweep: payload, lo: 0, hi: 5}
// `with` fixes other parameters for the whole sweep (a push's direction, a payload's place).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cassie_irl/env/imitation.h"
#include "cassie_irl/env/rollout.h"

namespace cassie_irl::env {

struct RobustnessSweep {
  std::string name;
  std::string parameter;  // a perturbation parameter, or empty for a terrain sweep
  std::string terrain;    // a terrain sweep: its levels are the terrain's height cap (m)
  std::vector<double> levels;
  sim::Perturbation with;  // on top of the env config's sim perturbation
  std::string unit() const;
};

struct RobustnessAim {
  std::string sweep;
  double lo = 0.0, hi = 0.0;
};

struct RobustnessPlan {
  int episodes = 10;
  std::uint64_t seed = 30000;
  std::vector<RobustnessSweep> sweeps;
  std::vector<RobustnessAim> aim;
};

// throws ConfigError naming the file, the sweep and the key: an unknown key or parameter (with the
// closest valid name), a level out of the parameter's range, an aim naming no sweep
RobustnessPlan loadRobustnessPlan(const std::string& path);

// the env config of one level of a sweep: base with the sweep's perturbation (or terrain) applied,
// randomisation off, held-out terrain maps, the plan's seed
ImitationEnvConfig robustnessLevelConfig(const ImitationEnvConfig& base, const RobustnessPlan& plan,
                                         const RobustnessSweep& sweep, double level);

struct RobustnessResult {
  std::string sweep;
  double level = 0.0;
  int episodes = 0, falls = 0;
  double mean_length = 0.0, mean_step_r_i = 0.0, speed = 0.0, lateral_drift = 0.0;
  double fallRate() const { return episodes ? static_cast<double>(falls) / episodes : 0.0; }
};
RobustnessResult summariseLevel(const std::string& sweep, double level, const std::vector<EpisodeSummary>& episodes);

// the widest interval of a sweep's levels, in level order, that contains the nominal level (the
// one of the unperturbed robot) and no level with a fall; nullopt when the nominal level falls or
// the sweep has no nominal level. `motor_delay_ms` is the sim config's delay (the nominal level of
// a motor_delay sweep).
struct Envelope {
  double lo = 0.0, hi = 0.0;
};
std::optional<Envelope> robustnessEnvelope(const RobustnessSweep& sweep, const std::vector<RobustnessResult>& results,
                                           double motor_delay_ms);
// the level of a sweep that leaves the robot as it is (its parameter's nominal value), if it is one
// of the sweep's levels; a terrain sweep's lowest cap
std::optional<double> nominalLevel(const RobustnessSweep& sweep, double motor_delay_ms);

}  // namespace cassie_irl::env
