// The learned reward file (rl/reward_model.h): RewardModel::fromText with any sizes and with the
// imitation MDP's, and fromFile on the same bytes. An accepted model is evaluated once.
#include <vector>

#include "cassie_irl/env/imitation.h"
#include "cassie_irl/rl/reward_model.h"
#include "fuzz_common.h"

using namespace cassie_irl;

namespace {
void evaluateOnce(const rl::RewardModel& m) {
  if (m.obsDim() < 0 || m.actDim() < 0) fuzz::finding("reward_mlp", "negative sizes accepted");
  const std::vector<double> obs(m.obsDim() + 1, 0.0), act(m.actDim() + 1, 0.0);
  (void)m.evaluate(obs.data(), act.data());
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::InputFile file("reward_mlp.yaml");
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expectDocumentedErrors("reward_mlp any sizes",
                               [&] { evaluateOnce(rl::RewardModel::fromText(text, "fuzz input")); });
  fuzz::expectDocumentedErrors("reward_mlp imitation sizes", [&] {
    const rl::RewardModel m = rl::RewardModel::fromFile(file.write(data, size), env::kObsDim, env::kActDim);
    if (m.obsDim() != env::kObsDim || m.actDim() != env::kActDim)
      fuzz::finding("reward_mlp", "a model of other sizes than expected accepted");
    evaluateOnce(m);
  });
  return 0;
}
