// The reference-tracking MDP of stage one (imitation) and stage four (adaptation), Xie et al. 2018
// style: Cassie acts with a residual on the reference motor targets, a = a-hat + delta-a, held for
// one control period, with the reference and its clock in the observation. Stage one rewards r_I
// on flat ground; stage four (config/adaptation/) keeps the observation and action and rewards a
// weighted sum of r_h, r_theta and r_v (env/rewards.h) on rough terrain maps drawn per episode,
// with episodes of 600 steps that end only on a fall (min_reward 0).
//
// Observation layout (kObsDim = 69, all from the robot state a Cassie reports, plus the clock):
//   [ 0, 14)  q, the 14 state joints (rad), order of model::kJointNames
//   [14, 28)  q-dot (rad/s)
//   [28, 32)  pelvis orientation quaternion (w, x, y, z)
//   [32, 35)  pelvis angular velocity, pelvis frame (rad/s)
//   [35]      pelvis height above the ground under the stance foot (m), from leg kinematics and
//             contact (env/pelvis_height.h): what a Cassie can compute, on any terrain
//   [36, 39)  pelvis linear velocity, world frame (m/s)
//   [39, 53)  reference q-hat at the next phase
//   [53, 67)  reference q-hat-dot at the next phase
//   [67, 69)  sin, cos of 2 pi x the next phase
// Action: delta-a in R^10 (rad), motor order of model::kMotorNames, added to the next phase's
// reference motor targets (clamped to the joint limits, as the policy node does); the command
// also carries that sample's velocity targets and feed-forward torque (gait::referenceCommand);
// PD with the published gains.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "cassie_irl/env/env.h"
#include "cassie_irl/env/pelvis_height.h"
#include "cassie_irl/env/rewards.h"
#include "cassie_irl/gait/reference_trajectory.h"
#include "cassie_irl/sim/cassie_sim.h"

namespace cassie_irl::env {

constexpr int kObsDim = 69;
constexpr int kActDim = static_cast<int>(model::kNumMotors);
using Action = std::array<double, model::kNumMotors>;

// r_I = c_joint e^{-E_joint} + c_com e^{-E_com} + c_orient e^{-E_orient}, with
//   E_joint  = joint_scale * sum_m w_m (q_m - q-hat_m)^2 over the 10 motor joints
//   E_com    = com_scale * |p_com - p-hat_com|       (m)
//   E_orient = orient_scale * |p_o - p-hat_o|        (quaternion distance, sign-aligned)
// defaults: the published Cassie imitation reward (0.5, 0.3, 0.1; 30; w per leg
// [0.15, 0.15, 0.1, 0.05, 0.05])
struct ImitationRewardConfig {
  double c_joint = 0.5;
  double c_com = 0.3;
  double c_orient = 0.1;
  double joint_scale = 30.0;
  std::array<double, 5> joint_weights = {0.15, 0.15, 0.1, 0.05, 0.05};
  double com_scale = 1.0;
  double orient_scale = 1.0;
  double maximum() const { return c_joint + c_com + c_orient; }
};

struct ImitationTerms {
  double joint = 0.0, com = 0.0, orient = 0.0;  // the three weighted exponentials
  double total = 0.0;
};

// the reward of a state against a reference sample whose pelvis/CoM x is shifted by x_offset
ImitationTerms imitationReward(const sim::SensorSnapshot& s, const gait::ReferenceSample& ref,
                               const model::CassieIndex& ix, double x_offset, const ImitationRewardConfig& c);

// writes the observation (kObsDim values) for a state, its pelvis height (PelvisHeight) and the
// reference at the next phase; the one observation function of training, the stream (graph,
// bags) and the policy node
void buildImitationObservation(const sim::SensorSnapshot& s, double pelvis_height, const gait::ReferenceSample& next,
                               const model::CassieIndex& ix, double* out);

// The imitation MDP seen from a stream of states and PD targets (the ROS graph, a bag, a robot):
// an episode starts on reference sample start_phase at step 0, so the command answering the
// state of step k aims at sample (start_phase + k + 1) mod n, as ImitationEnv::step does.
class ImitationStreamView {
 public:
  ImitationStreamView(std::shared_ptr<const gait::ReferenceTrajectory> reference, const model::CassieIndex& index,
                      double action_scale, int start_phase = 0, const ImitationRewardConfig& reward = {});
  // the reference sample the command answering the state of step k aims at
  const gait::ReferenceSample& aim(std::uint64_t step) const;
  // the observation (kObsDim values) of the state of step k
  void observation(const sim::SensorSnapshot& state, std::uint64_t step, double* out) const;
  // the action in policy units, (target - a-hat) / action_scale, of the target answering step k
  void action(const sim::MotorArray& target, std::uint64_t step, double* out) const;
  // r_I of the state of step k + 1 (the result of the command answering step k)
  ImitationTerms reward(const sim::SensorSnapshot& next_state, std::uint64_t step) const;
  // index of the reference sample the command answering step k aims at
  int aimIndex(std::uint64_t step) const;
  const gait::ReferenceTrajectory& reference() const { return *reference_; }
  double actionScale() const { return action_scale_; }

 private:
  std::shared_ptr<const gait::ReferenceTrajectory> reference_;
  model::CassieIndex index_;
  double action_scale_;
  int start_phase_;
  ImitationRewardConfig reward_;
  PelvisHeight height_;
};

// Terrain maps of an environment. The terrain is ImitationEnvConfig::terrain (default: the sim
// config's); `mixed` draws one of terrain_mix per episode. Caps: the sim config's.
enum class TerrainMaps {
  kStatic,      // one map for the whole run: sim.terrain_seed (the authors' setting)
  kPerEpisode,  // a fresh map every episode from the training stream (trainingMapSeed)
};

// Domain randomisation: every episode draws each named parameter of sim/perturbation.h uniformly
// from its [lo, hi] (on top of the sim config's `perturbation:`), from a stream seeded by the
// env's seed; the env config's `randomisation:` section, e.g.
//   randomisation: {mass_scale: [0.85, 1.15], motor_delay: [3, 10], push_impulse: [0, 3]}
struct RandomisationRange {
  std::string parameter;
  double lo = 0.0, hi = 0.0;
};
struct DomainRandomisation {
  std::vector<RandomisationRange> ranges;
  bool enabled() const { return !ranges.empty(); }
  // a perturbation drawn from the ranges on top of base
  sim::Perturbation draw(const sim::Perturbation& base, std::mt19937_64& rng) const;
};

struct ImitationEnvConfig {
  sim::SimConfig sim;
  std::string trajectory = "config/gait/walk.traj";
  int episode_steps = 400;     // time limit in control steps
  double min_height = 0.4;     // terminate when the pelvis is lower (m above the terrain)
  double min_reward = 0.3;     // terminate when a step's r_I is lower (0: never, r_I >= 0)
  bool random_phase = true;    // reset at a random phase of the cycle
  double action_scale = 0.25;  // rad of residual per unit of policy output
  std::uint64_t seed = 0;
  ImitationRewardConfig reward;    // r_I's coefficients
  RewardTermsConfig reward_terms;  // the reward the learner sees (default: r_I alone)
  std::string terrain;             // a terrain name or "mixed"; empty: sim.terrain
  TerrainMaps terrain_maps = TerrainMaps::kPerEpisode;
  std::vector<std::string> terrain_mix = {"random", "gradual", "gravel"};  // terrain: mixed
  // maps from the evaluation stream: episode e of this env runs on evaluationMapSeed(first_eval_map + e)
  bool evaluation_maps = false;
  std::uint64_t first_eval_map = 0;
  DomainRandomisation randomisation;  // none by default
};

// reads the env keys (and the sim config file it names) from YAML; throws ConfigError
ImitationEnvConfig loadImitationEnvConfig(const std::string& path, std::ostream* log = nullptr);

class ImitationEnv : public Env {
 public:
  explicit ImitationEnv(const ImitationEnvConfig& config,
                        std::shared_ptr<const gait::ReferenceTrajectory> reference = nullptr);

  int obsDim() const override { return kObsDim; }
  int actDim() const override { return kActDim; }
  double actionScale(int) const override { return config_.action_scale; }
  // starts an episode; writes the first observation
  void reset(double* obs) override;
  StepResult step(const double* delta_a, double* obs) override;
  // one control period under a = a-hat + delta-a; writes the next observation. Throws
  // InvalidArgument when the action holds a non-finite value.
  StepResult step(const Action& delta_a, double* obs);
  // the same from a vector; throws InvalidArgument when its size is not 10
  StepResult step(const std::vector<double>& delta_a, double* obs);

  // the three terms of the last step's r_I
  const ImitationTerms& lastTerms() const { return terms_; }
  // every reward term of the last step and their configured sum (the step's reward)
  const RewardBreakdown& lastRewards() const { return rewards_; }
  const RewardSum& rewardSum() const { return reward_sum_; }
  // the terrain and map seed of the current episode
  const std::string& mapTerrain() const { return map_terrain_; }
  std::uint64_t mapSeed() const { return map_seed_; }
  std::uint64_t episodes() const { return episodes_; }
  // the control step of this episode at which the perturbation's push started (-1: none yet)
  int pushedAt() const { return pushed_at_; }
  int phase() const { return phase_; }
  int steps() const { return steps_; }
  const sim::CassieSim& sim() const { return sim_; }
  sim::CassieSim& sim() { return sim_; }
  const gait::ReferenceTrajectory& reference() const { return *reference_; }
  const ImitationEnvConfig& config() const { return config_; }
  // the reference sample the next action aims at
  const gait::ReferenceSample& nextReference() const;

 private:
  void observe(double* obs);
  void drawMap();
  void schedulePush(int next_phase);

  ImitationEnvConfig config_;
  std::shared_ptr<const gait::ReferenceTrajectory> reference_;
  sim::CassieSim sim_;
  std::mt19937_64 rng_;
  std::mt19937_64 randomisation_rng_;
  int pushed_at_ = -1;
  int phase_ = 0;   // index of the current reference sample
  int cycles_ = 0;  // completed cycles since reset (x offset = cycles * progression)
  int steps_ = 0;
  ImitationTerms terms_;
  PelvisHeight height_;
  RewardSum reward_sum_;
  RewardBreakdown rewards_;
  std::vector<double> obs_;  // the observation the next action answers (r_theta's input)
  std::string map_terrain_;
  std::uint64_t map_seed_ = 0, episodes_ = 0;
  sim::MotorArray lower_{}, upper_{};  // joint limits of the motor joints (the model's ranges)
};

}  // namespace cassie_irl::env
