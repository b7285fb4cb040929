#include "cassie_irl/control/controller_factory.h"

#include "cassie_irl/common/errors.h"
#include "cassie_irl/control/fixed_target_controller.h"
#include "cassie_irl/control/imitation_policy_controller.h"
#include "cassie_irl/control/standing_controller.h"

namespace cassie_irl::control {

std::vector<std::string> controllerModes() { return {"stand", "hold", "policy", "imitation"}; }

std::unique_ptr<Controller> makeController(const ControllerSpec& spec) {
  // balances standing: IK posture, feed-forward and CoM/tilt feedback (standing_controller.h)
  if (spec.mode == "stand") return std::make_unique<StandingController>();
  // holds the standing posture with fixed PD targets; only the gantry keeps the robot up
  if (spec.mode == "hold") {
    return std::make_unique<FixedTargetController>(standingMotorCommand(spec.standing), "hold");
  }
  // a trained stage-1 imitation policy (cassie_irl_mlp_v1 exported by train_sac) on its reference
  if (spec.mode == "imitation") {
    ImitationPolicyConfig config;
    config.policy_file = spec.policy_file;
    config.policy_text = spec.policy_text;
    config.trajectory = spec.trajectory;
    config.start_phase = spec.start_phase;
    config.model_path = spec.model_path;
    config.model_map = spec.model_map;
    config.explore = spec.explore;
    config.explore_seed = spec.explore_seed;
    return std::make_unique<ImitationPolicyController>(config);
  }
  if (spec.mode == "policy") {
    PolicyControllerConfig config;
    config.base = standingMotorCommand(spec.standing);
    config.action_scale = spec.action_scale;
    config.phase_period = spec.phase_period;
    try {
      return std::make_unique<PolicyController>(loadPolicyNetwork(spec.policy_file), config);
    } catch (const InvalidArgument& e) {
      throw ConfigError("policy file '" + spec.policy_file + "': " + e.what());
    }
  }
  std::string modes;
  for (const std::string& m : controllerModes()) modes += (modes.empty() ? "" : " | ") + m;
  throw ConfigError("unknown controller mode '" + spec.mode + "' (valid: " + modes + ")");
}

}  // namespace cassie_irl::control
