#include "cassie_irl/control/imitation_policy_controller.h"

#include <algorithm>
#include <cmath>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/model/mujoco_model.h"
#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl::control {

ImitationPolicyController::ImitationPolicyController(const ImitationPolicyConfig& config)
    : config_(config), height_(sim::robotModelFile(config.model_path, config.model_map)) {
  const bool from_text = !config.policy_text.empty();
  const std::string file = from_text ? "weights on a topic" : sim::resolvePath(config.policy_file);
  network_ = from_text ? parsePolicyNetwork(config.policy_text, file) : loadPolicyNetwork(file);
  const PolicyMetadata meta = from_text ? parsePolicyMetadata(config.policy_text, file) : loadPolicyMetadata(file);
  stochastic_ = meta.stochastic;
  const int outputs = stochastic_ ? 2 * env::kActDim : env::kActDim;
  if (network_->inputSize() != env::kObsDim || network_->outputSize() != outputs) {
    throw ConfigError(
        "policy file '" + file + "' maps " + std::to_string(network_->inputSize()) + " -> " +
        std::to_string(network_->outputSize()) + "; an imitation policy maps the " + std::to_string(env::kObsDim) +
        "-d observation of env/imitation.h to " + std::to_string(env::kActDim) + " motor residuals" +
        (stochastic_
             ? " (output: squashed_gaussian: their means and log std, " + std::to_string(2 * env::kActDim) + " outputs)"
             : ""));
  }
  if (config.explore && !stochastic_) {
    throw ConfigError("policy file '" + file +
                      "': explore needs the stochastic actor (output: squashed_gaussian, as a trainer publishes for "
                      "actor groups with acting: local); this file holds the deterministic policy only");
  }
  rng_.seed(config.explore_seed);
  action_scale_ = meta.action_scale;
  reference_ = gait::ReferenceTrajectory::load(sim::resolvePath(config.trajectory));
  const std::string model_file = sim::robotModelFile(config.model_path, config.model_map);
  const model::LoadedModel m = model::loadMjcf(model_file);
  // the reference in this model's qpos layout, which index_ addresses (ConfigError when a joint
  // does not map)
  reference_.matchModel(m.model.get(), model_file);
  index_ = model::CassieIndex::resolve(m.model.get(), false, model_file, config.model_map);
  obs_.resize(env::kObsDim);
  out_.resize(outputs);
}

sim::MotorCommand ImitationPolicyController::act(const sim::SensorSnapshot& state) noexcept {
  // the reference sample this command aims at: one period after the state's
  const int n = reference_.size();
  const int next = static_cast<int>((config_.start_phase + state.step + 1) % static_cast<std::uint64_t>(n));
  const gait::ReferenceSample& ref = reference_.samples[next];
  // the height term from leg kinematics and contact, as in training (no terrain map needed)
  env::buildImitationObservation(state, height_(state), ref, index_, obs_.data());
  network_->evaluate(obs_, out_);
  if (!out_.allFinite()) return sim::MotorCommand::damping();
  double delta[model::kNumMotors];
  for (std::size_t k = 0; k < model::kNumMotors; ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    double a = out_(i);
    if (stochastic_) {  // the actor's mean and log std before tanh
      double u = a;
      if (config_.explore) u += std::exp(std::clamp(out_(i + env::kActDim), kLogStdMin, kLogStdMax)) * normal_(rng_);
      a = std::tanh(u);
    }
    delta[k] = action_scale_ * a;
  }
  return gait::referenceCommand(ref, delta);  // the policy node clamps to the joint limits
}

}  // namespace cassie_irl::control
