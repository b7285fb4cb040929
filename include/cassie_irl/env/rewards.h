// The rewards of the reference-tracking MDP as named, weighted terms (stage one and stage four):
//
//   r = w_I r_I + w_h r_h + w_theta r_theta + w_v r_v        (config key `reward_terms`)
//
// r_I   imitation (env/imitation.h): the stage-one reward, against the reference sample reached.
// r_h   hand-made (paper eq. r_h = r_f + r_s - r_c; the authors' code): speed * v_x + alive
//       - control * |a|^2, v_x the CoM velocity along world x (m/s) after the step, a the policy's
//       residual in its own units ([-1, 1] per motor). Defaults 0.125 (= 0.5 x 0.25), 0.5, 0.1.
// r_v   regulariser from the reward analysis' top features, against the flat-ground reference:
//       form paper:  e^{-|q_o - q_o^r|} + e^{-|pitch - pitch^r|} + e^{-|v_com - v_com^r|}
//       form code:   e^{-|q_o - (1,0,0,0)|^2} + e^{-pitch^2} + e^{-|qd_m - qd_m^r|^2}
//       (the authors' public code: squared norms, identity orientation, pitch 0, and the ten
//       motor joint velocities in place of the CoM velocity). Each term is in (0, 1].
// r_theta  the learned reward (a cassie_irl_mlp_v1 file of kind reward, rl/reward_model.h) on the
//       observation of the state the action answered and the action in policy units, times its
//       weight (the scaling; r_theta per step is ~ +-20 for the shipped reward, r_h ~ 0.5).
//
// Every term is evaluated on every step (so that all of them can be logged and published);
// only those with a non-zero weight enter the sum. A config without `reward_terms` is r_I alone.
#pragma once

#include <array>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "cassie_irl/gait/reference_trajectory.h"
#include "cassie_irl/model/cassie_index.h"
#include "cassie_irl/sim/cassie_sim.h"

namespace YAML {
class Node;
}

namespace cassie_irl::rl {
class RewardModel;
}

namespace cassie_irl::env {

struct HandRewardConfig {
  double speed = 0.125;  // per m/s of CoM velocity along world x
  double alive = 0.5;    // every step
  double control = 0.1;  // per unit of |a|^2, a in policy units
};

enum class RegulariserForm { kPaper, kCode };

struct RegulariserConfig {
  RegulariserForm form = RegulariserForm::kPaper;
};

struct RegulariserTerms {
  double orientation = 0.0, pitch = 0.0, velocity = 0.0;
  double total = 0.0;
};

// r_h of the state after a step and the action (policy units, actDim values)
double handReward(const sim::SensorSnapshot& next, const double* action, int act_dim, const HandRewardConfig& c);

// the pelvis pitch (rad, rotation about the pelvis' y axis in the yaw-pitch-roll convention) of a
// quaternion (w, x, y, z)
double pitchOf(const std::array<double, 4>& q);

// r_v of the state after a step against the reference sample reached and its CoM velocity
RegulariserTerms regulariserReward(const sim::SensorSnapshot& next, const gait::ReferenceSample& ref,
                                   const Eigen::Vector3d& ref_com_velocity, const model::CassieIndex& ix,
                                   const RegulariserConfig& c);

// the reference's CoM velocity at each sample (central differences over the cycle, the cycle's
// forward progression carried across the wrap)
std::vector<Eigen::Vector3d> referenceComVelocities(const gait::ReferenceTrajectory& reference);

struct RewardTermsConfig {
  double w_imitation = 1.0;
  double w_hand = 0.0;
  double w_learned = 0.0;
  double w_regulariser = 0.0;
  HandRewardConfig hand;
  RegulariserConfig regulariser;
  std::string learned_file;  // required when w_learned != 0 (package-relative)
  bool imitationOnly() const { return w_hand == 0 && w_learned == 0 && w_regulariser == 0 && w_imitation == 1; }
};

// reads a `reward_terms:` map, e.g.
//   reward_terms:
//     hand: {weight: 1.0, speed: 0.125, alive: 0.5, control: 0.1}
//     learned: {weight: 0.025, file: config/rewards/reward_mlp.yaml}
//     regulariser: {weight: 1.0, form: paper}
// Terms not listed have weight 0 (imitation too, once the map is present). Throws ConfigError
// naming the file and the key: an unknown term or key, a bad form, a learned term without a file.
RewardTermsConfig loadRewardTermsConfig(const YAML::Node& node, const std::string& file, std::ostream* log = nullptr);

// the value of every term of one step, and their weighted sum
struct RewardBreakdown {
  double imitation = 0.0, hand = 0.0, learned = 0.0, regulariser = 0.0;
  RegulariserTerms regulariser_terms;
  double total = 0.0;
};

// evaluates the configured sum. Owns its own copy of r_theta (the network's buffers are not
// shared), so one per environment or node thread. Never throws in evaluate().
class RewardSum {
 public:
  // throws ConfigError when the learned reward's file is missing or is not a reward on
  // (obs_dim, act_dim). load_learned false: r_theta is supplied to evaluate() (reward_net, whose
  // r_theta follows published weights)
  RewardSum(const RewardTermsConfig& config, std::shared_ptr<const gait::ReferenceTrajectory> reference,
            const model::CassieIndex& index, int obs_dim, int act_dim, bool load_learned = true);
  ~RewardSum();
  RewardSum(RewardSum&&) noexcept;
  RewardSum& operator=(RewardSum&&) noexcept;

  // obs: the observation the action answered (obs_dim values); action: policy units, as the
  // robot received it ((clamped target - a-hat) / action_scale); next: the state after the step;
  // reached: index of the reference sample the step aimed at; imitation: r_I of that step
  // (computed by the caller, who also needs it for termination); learned: r_theta when supplied
  // (else the loaded model's; NaN without one, and then the total is NaN if its weight is not 0)
  RewardBreakdown evaluate(const double* obs, const double* action, const sim::SensorSnapshot& next, int reached,
                           double imitation, const double* learned = nullptr) const noexcept;
  const RewardTermsConfig& config() const { return config_; }
  bool hasLearned() const { return learned_ != nullptr; }
  // "1*hand + 0.025*learned(config/rewards/reward_mlp.yaml)"
  std::string describe() const;

 private:
  RewardTermsConfig config_;
  std::shared_ptr<const gait::ReferenceTrajectory> reference_;
  model::CassieIndex index_;
  int act_dim_ = 0;
  std::vector<Eigen::Vector3d> ref_com_velocity_;
  std::unique_ptr<rl::RewardModel> learned_;
};

}  // namespace cassie_irl::env
