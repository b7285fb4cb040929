#include "cassie_irl/env/imitation.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <ostream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/yaml_config.h"
#include "cassie_irl/control/policy_network.h"
#include "cassie_irl/gait/reference_start.h"

namespace cassie_irl::env {
namespace {

using model::kNumJoints;
using model::kNumMotors;

double quatDistance(const sim::Quat& q, const Eigen::Vector4d& r) {
  // |q - r| with the sign of r chosen to match q (q and -q are the same rotation)
  double plus = 0.0, minus = 0.0;
  for (int i = 0; i < 4; ++i) {
    plus += (q[i] - r(i)) * (q[i] - r(i));
    minus += (q[i] + r(i)) * (q[i] + r(i));
  }
  return std::sqrt(std::min(plus, minus));
}

// the randomisation's draws: a stream of their own, so that turning randomisation on leaves the
// episodes' start phases and maps as they were
std::mt19937_64 randomisationStream(std::uint64_t seed) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), 0x7a11d0u};
  return std::mt19937_64(seq);
}

}  // namespace

ImitationTerms imitationReward(const sim::SensorSnapshot& s, const gait::ReferenceSample& ref,
                               const model::CassieIndex& ix, double x_offset, const ImitationRewardConfig& c) {
  double e_joint = 0.0;
  for (std::size_t m = 0; m < kNumMotors; ++m) {
    const double dq = s.q[model::kMotorToJoint[m]] - ref.qpos(ix.motor_qpos[m]);
    e_joint += c.joint_weights[m % 5] * dq * dq;
  }
  e_joint *= c.joint_scale;
  const Eigen::Vector3d com(s.com_position[0], s.com_position[1], s.com_position[2]);
  const Eigen::Vector3d ref_com = ref.com + Eigen::Vector3d(x_offset, 0, 0);
  const double e_com = c.com_scale * (com - ref_com).norm();
  const double e_orient = c.orient_scale * quatDistance(s.pelvis_orientation, ref.qpos.segment<4>(ix.pelvis_qpos + 3));
  ImitationTerms t;
  t.joint = c.c_joint * std::exp(-e_joint);
  t.com = c.c_com * std::exp(-e_com);
  t.orient = c.c_orient * std::exp(-e_orient);
  t.total = t.joint + t.com + t.orient;
  return t;
}

void buildImitationObservation(const sim::SensorSnapshot& s, double pelvis_height, const gait::ReferenceSample& next,
                               const model::CassieIndex& ix, double* out) {
  int k = 0;
  for (std::size_t j = 0; j < kNumJoints; ++j) out[k++] = s.q[j];
  for (std::size_t j = 0; j < kNumJoints; ++j) out[k++] = s.qd[j];
  for (double v : s.pelvis_orientation) out[k++] = v;
  for (double v : s.pelvis_angular_velocity) out[k++] = v;
  out[k++] = pelvis_height;
  for (double v : s.pelvis_linear_velocity) out[k++] = v;
  for (std::size_t j = 0; j < kNumJoints; ++j) out[k++] = next.qpos(ix.joint_qpos[j]);
  for (std::size_t j = 0; j < kNumJoints; ++j) out[k++] = next.qvel(ix.joint_dof[j]);
  out[k++] = std::sin(2 * M_PI * next.phase);
  out[k++] = std::cos(2 * M_PI * next.phase);
}

ImitationStreamView::ImitationStreamView(std::shared_ptr<const gait::ReferenceTrajectory> reference,
                                         const model::CassieIndex& index, double action_scale, int start_phase,
                                         const ImitationRewardConfig& reward)
    : reference_(std::move(reference)),
      index_(index),
      action_scale_(action_scale),
      start_phase_(start_phase),
      reward_(reward) {
  if (!reference_ || reference_->size() == 0) throw InvalidArgument("ImitationStreamView needs a reference trajectory");
  if (!(action_scale > 0)) throw InvalidArgument("ImitationStreamView: action_scale must be > 0");
  if (start_phase < 0 || start_phase >= reference_->size()) {
    throw InvalidArgument("ImitationStreamView: start_phase " + std::to_string(start_phase) + " is outside the " +
                          std::to_string(reference_->size()) + " samples of the reference");
  }
}

const gait::ReferenceSample& ImitationStreamView::aim(std::uint64_t step) const {
  return reference_->samples[(start_phase_ + step + 1) % static_cast<std::uint64_t>(reference_->size())];
}

int ImitationStreamView::aimIndex(std::uint64_t step) const {
  return static_cast<int>((start_phase_ + step + 1) % static_cast<std::uint64_t>(reference_->size()));
}

void ImitationStreamView::observation(const sim::SensorSnapshot& state, std::uint64_t step, double* out) const {
  buildImitationObservation(state, height_(state), aim(step), index_, out);
}

void ImitationStreamView::action(const sim::MotorArray& target, std::uint64_t step, double* out) const {
  const gait::ReferenceSample& a = aim(step);
  for (std::size_t k = 0; k < kNumMotors; ++k) out[k] = (target[k] - a.motor_target[k]) / action_scale_;
}

ImitationTerms ImitationStreamView::reward(const sim::SensorSnapshot& next_state, std::uint64_t step) const {
  const std::uint64_t n = static_cast<std::uint64_t>(reference_->size());
  const std::uint64_t reached = start_phase_ + step + 1;  // the sample the command aimed at
  return imitationReward(next_state, reference_->samples[reached % n], index_,
                         static_cast<double>(reached / n) * reference_->forward_progression, reward_);
}

ImitationEnvConfig loadImitationEnvConfig(const std::string& path, std::ostream* log) {
  const YAML::Node n = loadYamlFile(path, "imitation env config");
  // the keys this loader owns, checked before any is read (reward_terms' own keys: rewards.cpp)
  checkKeys(n,
            {"sim_config", "trajectory", "episode_steps", "min_height", "min_reward", "random_phase", "action_scale",
             "seed", "reward", "reward_terms", "terrain", "terrain_maps", "terrain_mix", "randomisation"},
            path);
  checkKeys(n["reward"], {"c_joint", "c_com", "c_orient", "joint_scale", "joint_weights", "com_scale", "orient_scale"},
            path, "reward.");
  ImitationEnvConfig c;
  std::string sim_path = "config/sim.yaml";
  auto read = [&](const YAML::Node& node, const std::string& key, auto& value) {
    readKey(node, key, value, path, log, &node == &n ? "" : "reward.");
  };
  if (log) *log << "[imitation env config] " << path << "\n";
  read(n, "sim_config", sim_path);
  read(n, "trajectory", c.trajectory);
  read(n, "episode_steps", c.episode_steps);
  read(n, "min_height", c.min_height);
  read(n, "min_reward", c.min_reward);
  read(n, "random_phase", c.random_phase);
  read(n, "action_scale", c.action_scale);
  read(n, "seed", c.seed);
  const YAML::Node r = n["reward"];
  read(r, "c_joint", c.reward.c_joint);
  read(r, "c_com", c.reward.c_com);
  read(r, "c_orient", c.reward.c_orient);
  read(r, "joint_scale", c.reward.joint_scale);
  read(r, "com_scale", c.reward.com_scale);
  read(r, "orient_scale", c.reward.orient_scale);
  if (r && r["joint_weights"]) {
    try {
      c.reward.joint_weights = r["joint_weights"].as<std::array<double, 5>>();
    } catch (const YAML::Exception&) {
      throw ConfigError("config '" + path +
                        "': reward.joint_weights must be a list of 5 numbers (per leg: hip roll, "
                        "hip yaw, hip pitch, knee, foot)");
    }
  }
  requireRange(c.episode_steps, 1, 1e7, path, "episode_steps", "control steps");
  requireRange(c.min_height, 0, 1.2, path, "min_height", "m");
  requireRange(c.min_reward, 0, 10, path, "min_reward");
  requireAbove(c.action_scale, 0, control::kMaxActionScale, path, "action_scale", "rad per unit of policy output");
  requireRange(c.reward.c_joint, 0, 10, path, "reward.c_joint");
  requireRange(c.reward.c_com, 0, 10, path, "reward.c_com");
  requireRange(c.reward.c_orient, 0, 10, path, "reward.c_orient");
  requireRange(c.reward.joint_scale, 0, 1e4, path, "reward.joint_scale");
  requireRange(c.reward.com_scale, 0, 1e4, path, "reward.com_scale");
  requireRange(c.reward.orient_scale, 0, 1e4, path, "reward.orient_scale");
  for (std::size_t i = 0; i < c.reward.joint_weights.size(); ++i) {
    requireRange(c.reward.joint_weights[i], 0, 10, path, "reward.joint_weights[" + std::to_string(i) + "]");
  }
  c.reward_terms = loadRewardTermsConfig(n["reward_terms"], path, log);
  read(n, "terrain", c.terrain);
  std::string maps = "per_episode";
  read(n, "terrain_maps", maps);
  if (maps == "per_episode")
    c.terrain_maps = TerrainMaps::kPerEpisode;
  else if (maps == "static")
    c.terrain_maps = TerrainMaps::kStatic;
  else
    throw ConfigError("config '" + path + "': terrain_maps must be per_episode or static, got '" + maps + "'");
  if (n["terrain_mix"]) {
    try {
      c.terrain_mix = n["terrain_mix"].as<std::vector<std::string>>();
    } catch (const YAML::Exception&) {
      throw ConfigError("config '" + path + "': terrain_mix must be a list of terrain names");
    }
  }
  if (const YAML::Node dr = n["randomisation"]; dr && !dr.IsNull()) {
    checkKeys(dr, sim::perturbationParameterNames(), path, "randomisation.");
    for (const auto& kv : dr) {
      RandomisationRange range;
      range.parameter = kv.first.as<std::string>();
      const std::string key = "randomisation." + range.parameter;
      std::vector<double> bounds;
      try {
        bounds = kv.second.as<std::vector<double>>();
      } catch (const YAML::Exception&) {
      }
      if (bounds.size() != 2 || !(bounds[0] <= bounds[1])) {
        throw ConfigError("config '" + path + "': " + key + " must be a range [lo, hi] of two numbers with lo <= hi");
      }
      sim::Perturbation probe;
      sim::setPerturbationParameter(probe, range.parameter, bounds[0], "config '" + path + "' " + key + "[0]");
      sim::setPerturbationParameter(probe, range.parameter, bounds[1], "config '" + path + "' " + key + "[1]");
      range.lo = bounds[0];
      range.hi = bounds[1];
      if (log) *log << "  " << key << ": [" << range.lo << ", " << range.hi << "]\n";
      c.randomisation.ranges.push_back(range);
    }
  }
  // sim_config is a reference inside the file: package-relative
  c.sim = sim::loadSimConfig(sim::resolvePackagePath(sim_path), log);
  if (!c.terrain.empty() && c.terrain != "mixed") {
    sim::terrainFromName(c.terrain);  // throws, listing the valid names
    c.sim.terrain = c.terrain;
  }
  if (c.terrain == "mixed") {
    if (c.terrain_mix.empty()) throw ConfigError("config '" + path + "': terrain mixed needs a non-empty terrain_mix");
    for (const std::string& t : c.terrain_mix) sim::terrainFromName(t);
  }
  return c;
}

sim::Perturbation DomainRandomisation::draw(const sim::Perturbation& base, std::mt19937_64& rng) const {
  sim::Perturbation p = base;
  for (const RandomisationRange& r : ranges) {
    const double v = r.lo == r.hi ? r.lo : std::uniform_real_distribution<double>(r.lo, r.hi)(rng);
    sim::setPerturbationParameter(p, r.parameter, v, "randomisation");
  }
  return p;
}

ImitationEnv::ImitationEnv(const ImitationEnvConfig& config, std::shared_ptr<const gait::ReferenceTrajectory> reference)
    : config_(config),
      reference_(reference ? std::move(reference)
                           : std::make_shared<const gait::ReferenceTrajectory>(
                                 gait::ReferenceTrajectory::load(sim::resolvePackagePath(config.trajectory)))),
      sim_(config.sim),
      rng_(config.seed),
      randomisation_rng_(randomisationStream(config.seed)),
      height_(sim_.modelFile()),  // the model the simulation runs (an adapted one with model_map)
      // the reference in the simulated model's qpos layout (remapped by joint name or refused)
      // before anything indexes it with sim_.index()
      reward_sum_(config.reward_terms,
                  (reference_ = gait::referenceForModel(reference_, sim_.model(), sim_.modelFile())), sim_.index(),
                  kObsDim, kActDim),
      obs_(kObsDim, 0.0) {
  const mjModel* m = sim_.model();
  model::motorJointLimits(m, sim_.index(), lower_, upper_);
  const double dt = config.sim.control_steps * sim_.physicsTimestep();
  if (std::abs(dt - reference_->control_dt) > 1e-9) {
    throw ConfigError("reference trajectory is sampled every " + std::to_string(reference_->control_dt) +
                      " s but the control period is " + std::to_string(dt) +
                      " s; regenerate it with control_dt matching control_steps x 0.5 ms");
  }
}

const gait::ReferenceSample& ImitationEnv::nextReference() const {
  return reference_->samples[(phase_ + 1) % reference_->size()];
}

void ImitationEnv::observe(double* obs) {
  // what the robot reports (delayed, noisy under a perturbation); the rewards judge the truth
  const sim::SensorSnapshot& seen = sim_.observed();
  buildImitationObservation(seen, height_(seen), nextReference(), sim_.index(), obs_.data());
  std::copy(obs_.begin(), obs_.end(), obs);
}

void ImitationEnv::drawMap() {
  const std::string terrain = config_.terrain.empty() ? config_.sim.terrain : config_.terrain;
  std::string name = terrain;
  if (terrain == "mixed") {
    name = config_.terrain_mix[std::uniform_int_distribution<std::size_t>(0, config_.terrain_mix.size() - 1)(rng_)];
  }
  std::uint64_t seed = config_.sim.terrain_seed;
  if (config_.evaluation_maps)
    seed = sim::evaluationMapSeed(config_.first_eval_map + episodes_);
  else if (config_.terrain_maps == TerrainMaps::kPerEpisode)
    seed = sim::trainingMapSeed(config_.seed, episodes_);
  if (name != map_terrain_ || seed != map_seed_ || episodes_ == 0) {
    if (name != "flat" || map_terrain_ != "flat") sim_.setTerrain(name, seed);
  }
  map_terrain_ = name;
  map_seed_ = seed;
}

void ImitationEnv::reset(double* obs) {
  drawMap();
  ++episodes_;
  const int n = reference_->size();
  phase_ = config_.random_phase ? std::uniform_int_distribution<int>(0, n - 1)(rng_) : 0;
  cycles_ = 0;
  steps_ = 0;
  pushed_at_ = -1;
  if (config_.randomisation.enabled()) {
    sim_.setPerturbation(config_.randomisation.draw(config_.sim.perturbation, randomisation_rng_),
                         randomisation_rng_());
  }
  const gait::ReferenceSample& s = reference_->samples[phase_];
  gait::placeOnReference(sim_, s);
  observe(obs);
}

StepResult ImitationEnv::step(const std::vector<double>& delta_a, double* obs) {
  if (delta_a.size() != kNumMotors) {
    throw InvalidArgument("imitation action has " + std::to_string(delta_a.size()) +
                          " entries; it is a residual for the 10 motors (order: model::kMotorNames)");
  }
  Action a{};
  std::copy(delta_a.begin(), delta_a.end(), a.begin());
  return step(a, obs);
}

StepResult ImitationEnv::step(const double* delta_a, double* obs) {
  Action a{};
  std::copy_n(delta_a, kNumMotors, a.begin());
  return step(a, obs);
}

StepResult ImitationEnv::step(const Action& delta_a, double* obs) {
  for (std::size_t k = 0; k < kNumMotors; ++k) {
    if (!std::isfinite(delta_a[k])) {
      throw InvalidArgument("imitation action for motor " + std::string(model::kMotorNames[k]) +
                            " is not finite; the policy produced NaN/Inf");
    }
  }
  const int n = reference_->size();
  int next = phase_ + 1;
  if (next == n) {
    next = 0;
    ++cycles_;
  }
  const gait::ReferenceSample& ref = reference_->samples[next];
  // the policy node clamps its targets to the joint limits: so does training
  const sim::MotorCommand command = gait::referenceCommand(ref, delta_a.data(), &lower_, &upper_);
  sim_.setTarget(command);
  schedulePush(next);
  const sim::StepStatus status = sim_.stepControl();
  phase_ = next;
  ++steps_;

  StepResult r;
  const sim::SensorSnapshot& s = sim_.sensors();
  terms_ = imitationReward(s, ref, sim_.index(), cycles_ * reference_->forward_progression, config_.reward);
  // the rewards see the action the robot received, (clamped target - a-hat) / action_scale, as
  // the stream (graph, bags, hardware) does
  double action[kActDim];
  for (int k = 0; k < kActDim; ++k) action[k] = (command.q[k] - ref.motor_target[k]) / config_.action_scale;
  rewards_ = reward_sum_.evaluate(obs_.data(), action, s, next, terms_.total);
  r.reward = rewards_.total;
  const double ground = sim_.heightfield().heightAt(s.pelvis_position[0], s.pelvis_position[1]);
  r.terminated = status != sim::StepStatus::kOk || s.pelvis_position[2] - ground < config_.min_height ||
                 terms_.total < config_.min_reward;
  r.truncated = !r.terminated && steps_ >= config_.episode_steps;
  observe(obs);
  return r;
}

void ImitationEnv::schedulePush(int next_phase) {
  const sim::Perturbation& p = sim_.perturbation();
  if (p.push_impulse <= 0 || pushed_at_ >= 0) return;
  const double dt = config_.sim.control_steps * sim_.physicsTimestep();
  const int n = reference_->size();
  const int phase = std::min(n - 1, static_cast<int>(p.push_phase * n));
  if (steps_ * dt < p.push_time || next_phase != phase) return;
  // the direction from the robot's heading (the pelvis's yaw), counter-clockwise
  const sim::Quat& q = sim_.sensors().pelvis_orientation;
  const double yaw = std::atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]));
  const double angle = yaw + p.push_direction * M_PI / 180.0;
  const double force = p.push_impulse / p.push_duration;
  sim_.push({force * std::cos(angle), force * std::sin(angle), 0.0}, p.push_duration);
  pushed_at_ = steps_;
}

}  // namespace cassie_irl::env
