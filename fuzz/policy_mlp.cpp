// The policy network file (control/policy_network.h, cassie_irl_mlp_v1): parsePolicyNetwork on the
// text, parseActionScale, and loadImitationPolicyFile on the same bytes as a file. An accepted
// network is evaluated once on a zero input of its size.
#include <Eigen/Core>

#include "cassie_irl/control/policy_network.h"
#include "cassie_irl/env/imitation.h"
#include "fuzz_common.h"

using namespace cassie_irl;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::InputFile file("policy_mlp.yaml");
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expectDocumentedErrors("policy_mlp parse", [&] {
    const auto net = control::parsePolicyNetwork(text, "fuzz input");
    if (net->inputSize() < 0 || net->outputSize() < 0) fuzz::finding("policy_mlp", "negative sizes accepted");
    Eigen::VectorXd in = Eigen::VectorXd::Zero(net->inputSize()), out;
    net->evaluate(in, out);
    if (out.size() != net->outputSize()) fuzz::finding("policy_mlp", "output of another size than outputSize()");
    (void)net->describe();
  });
  fuzz::expectDocumentedErrors("policy_mlp action_scale", [&] {
    const double s = control::parseActionScale(text, "fuzz input");
    if (!(s > 0 && s <= control::kMaxActionScale)) fuzz::finding("policy_mlp", "action_scale outside (0, 2] accepted");
  });
  fuzz::expectDocumentedErrors("policy_mlp imitation file", [&] {
    const control::ImitationPolicyFile p =
        control::loadImitationPolicyFile(file.write(data, size), env::kObsDim, env::kActDim);
    if (p.network->inputSize() != env::kObsDim || p.network->outputSize() != env::kActDim)
      fuzz::finding("policy_mlp", "imitation policy of the wrong sizes accepted");
  });
  return 0;
}
