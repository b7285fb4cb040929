#include "cassie_irl/env/stream_view_factory.h"

#include "cassie_irl/model/mujoco_model.h"
#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl::env {

LoadedStreamView loadStreamView(const StreamViewFiles& files) {
  // the env config first: a wrong one fails before the model is compiled
  ImitationEnvConfig ec;
  if (!files.env_config.empty()) {
    ec = loadImitationEnvConfig(sim::resolvePath(files.env_config));
  } else {
    ec.action_scale = files.action_scale;
  }
  if (!files.trajectory.empty()) ec.trajectory = files.trajectory;

  // the model and its index
  const std::string model_file = sim::resolvePath(files.model);
  const model::LoadedModel lm = model::loadMjcf(model_file);
  const mjModel* m = lm.model.get();
  const model::CassieIndex ix = model::CassieIndex::resolve(m, false, model_file);
  sim::MotorArray lower{}, upper{};
  model::motorJointLimits(m, ix, lower, upper);

  // the reference, in the model's layout (or refused, naming the joint that does not map)
  gait::ReferenceTrajectory t = gait::ReferenceTrajectory::load(sim::resolvePath(ec.trajectory));
  t.matchModel(m, model_file);
  auto reference = std::make_shared<const gait::ReferenceTrajectory>(std::move(t));

  ImitationStreamView view(reference, ix, ec.action_scale, files.start_phase, ec.reward);
  return LoadedStreamView{std::move(ec), std::move(reference), ix, lower, upper, std::move(view)};
}

}  // namespace cassie_irl::env
