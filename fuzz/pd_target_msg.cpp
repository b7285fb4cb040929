// PDTarget in (ros/conversions.h readPdTargetMsg, then sim::checkMotorCommand as sim_bridge applies
// it): random field values and array sizes. An accepted target must be finite with gains >= 0.
#include <cmath>

#include "cassie_irl/model/cassie_index.h"
#include "cassie_irl/model/mujoco_model.h"
#include "cassie_irl/ros/conversions.h"
#include "cassie_irl/sim/motor_command_limits.h"
#include "cassie_irl/sim/sim_config.h"
#include "ros_fill.h"

using namespace cassie_irl;

namespace {
sim::MotorCommandLimits limits() {
  const model::LoadedModel lm = model::loadMjcf(sim::resolvePackagePath("urdf/cassie.xml"));
  return sim::MotorCommandLimits::fromModel(lm.model.get(), model::CassieIndex::resolve(lm.model.get(), false));
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const sim::MotorCommandLimits kLimits = limits();
  FuzzedDataProvider in(data, size);
  // half the inputs mostly ordinary, so that a few bad fields get past the checks of the others
  fuzz::awkwardOdds() = in.ConsumeBool() ? 4 : 1024;
  PDTarget msg;
  fuzz::fillTarget(in, msg);
  fuzz::expectDocumentedErrors("pd_target_msg", [&] {
    sim::MotorCommand t;
    std::string error;
    if (!graph::readPdTargetMsg(msg, t, &error)) {
      if (error.empty()) fuzz::finding("pd_target_msg", "refused without a reason");
      return;
    }
    for (std::size_t m = 0; m < model::kNumMotors; ++m) {
      if (!std::isfinite(t.q[m]) || !std::isfinite(t.qd[m]) || !std::isfinite(t.tau_ff[m]) ||
          !(t.kp[m] >= 0 && std::isfinite(t.kp[m])) || !(t.kd[m] >= 0 && std::isfinite(t.kd[m])))
        fuzz::finding("pd_target_msg", "a non-finite or negative-gain target accepted");
    }
    std::string why;
    if (!sim::checkMotorCommand(t, kLimits, &why) && why.empty())
      fuzz::finding("pd_target_msg", "limits refused without a reason");
  });
  return 0;
}
