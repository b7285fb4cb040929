// Weights received on a topic (msg/NetworkWeights): the input is the message's bytes as they come
// off the wire (ros::serialization; a buffer that does not decode is the transport's to refuse),
// then what the policy node (control::makeController with the text, mode imitation) and reward_net
// (rl::RewardModel::fromText with the MDP's sizes) do with it. A policy accepted must answer a
// state with a finite or damping-checked target without a crash.
#include <cassie_irl/NetworkWeights.h>
#include <ros/serialization.h>

#include "cassie_irl/control/controller_factory.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/rl/reward_model.h"
#include "cassie_irl/sim/sim_config.h"
#include "fuzz_common.h"

using namespace cassie_irl;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const sim::StandingPose standing = sim::loadSimConfig(sim::resolvePackagePath("config/sim.yaml")).standing;
  NetworkWeights msg;
  try {
    ros::serialization::IStream stream(const_cast<std::uint8_t*>(data), static_cast<std::uint32_t>(size));
    ros::serialization::deserialize(stream, msg);
  } catch (const ros::serialization::StreamOverrunException&) {
    return 0;
  }
  fuzz::expectDocumentedErrors("network_weights policy", [&] {
    control::ControllerSpec spec;
    spec.mode = "imitation";
    spec.standing = standing;
    spec.policy_text = msg.yaml;
    const auto c = control::makeController(spec);
    c->reset();
    (void)c->act(sim::SensorSnapshot{});
  });
  fuzz::expectDocumentedErrors("network_weights reward", [&] {
    const rl::RewardModel m = rl::RewardModel::fromText(
        msg.yaml, "weights on /fuzz version " + std::to_string(msg.version), env::kObsDim, env::kActDim);
    const std::vector<double> obs(env::kObsDim, 0.0), act(env::kActDim, 0.0);
    (void)m.evaluate(obs.data(), act.data());
  });
  return 0;
}
