// A trained imitation policy (stage one) as a Controller: the observation of the imitation MDP
// (env/imitation.h) from the robot state and the reference at the next phase, and
// a = â(next phase) + action_scale · network(observation), with that sample's velocity targets and
// feed-forward torque (gait::referenceCommand), the published gains.
//
// The network is a cassie_irl_mlp_v1 file (train_sac exports one: policy_mlp.yaml) whose
// top-level `action_scale` must be present; its phase clock counts control periods from the
// start of an episode (state.step), starting at `start_phase` of the reference.
//
// A file with `output: squashed_gaussian` (control/policy_network.h: the whole SAC actor, as a
// trainer publishes it for actor groups) acts with tanh(mean), the deterministic policy, or, with
// `explore`, samples tanh(mean + std * N(0, 1)) as the trainer's own sampler would: the group's
// policy node then collects the exploring transitions the trainer learns from (launch/actor_group.launch).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <random>
#include <string>

#include "cassie_irl/control/controller.h"
#include "cassie_irl/control/policy_network.h"
#include "cassie_irl/env/pelvis_height.h"
#include "cassie_irl/gait/reference_trajectory.h"
#include "cassie_irl/model/cassie_index.h"

namespace cassie_irl::control {

struct ImitationPolicyConfig {
  std::string policy_file;  // cassie_irl_mlp_v1 with action_scale
  std::string policy_text;  // the same file's text (weights received on a topic); used when non-empty
  std::string trajectory = "config/gait/walk.traj";  // the reference it was trained on
  // the robot the policy drives, for the pelvis height's kinematics and the reference's qpos
  // layout (the reference is remapped to it by joint name, or refused); with model_map a Cassie
  // MJCF the project did not write, adapted through that name map (model/model_adapter.h)
  std::string model_path = "urdf/cassie.xml";
  std::string model_map;
  int start_phase = 0;
  bool explore = false;            // sample the squashed Gaussian (needs output: squashed_gaussian)
  std::uint64_t explore_seed = 0;  // its random stream
};

class ImitationPolicyController : public Controller {
 public:
  // throws ConfigError naming the file and problem (sizes other than 69 -> 10, or 69 -> 20 with
  // output: squashed_gaussian; no action_scale; explore without a squashed_gaussian file; a
  // reference of another model)
  explicit ImitationPolicyController(const ImitationPolicyConfig& config);

  void reset() override {}
  sim::MotorCommand act(const sim::SensorSnapshot& state) noexcept override;
  std::string name() const override { return "imitation(" + network_->describe() + ")"; }
  double actionScale() const { return action_scale_; }
  bool stochastic() const { return stochastic_; }

 private:
  ImitationPolicyConfig config_;
  std::unique_ptr<PolicyNetwork> network_;
  gait::ReferenceTrajectory reference_;
  model::CassieIndex index_;
  env::PelvisHeight height_;
  double action_scale_ = 0.0;
  bool stochastic_ = false;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Eigen::VectorXd obs_, out_;
};

}  // namespace cassie_irl::control
