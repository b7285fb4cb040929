// A policy network behind an interface, so the file format can change (a later issue brings
// LibTorch checkpoints) without touching the controller or the policy node.
//
// The format read now, `cassie_irl_mlp_v1` (YAML): a multilayer perceptron
//   format: cassie_irl_mlp_v1
//   input_mean: [...]            # optional, input_size entries (default 0)
//   input_std: [...]             # optional, input_size entries > 0 (default 1)
//   layers:                      # applied in order: y = act(W x + b)
//     - weights: [[...], ...]    # out x in, row-major (one list per output)
//       bias: [...]              # out
//       activation: tanh         # tanh | relu | linear (required)
// evaluated in double precision with Eigen. A layer holds exactly these three keys; every other
// top-level key is metadata (action_scale, trained_by, ...), except one that looks like a
// misspelling of a key the loaders read (`input_means`, `actoin_scale`), which is refused.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace cassie_irl::control {

class PolicyNetwork {
 public:
  virtual ~PolicyNetwork() = default;
  virtual int inputSize() const = 0;
  virtual int outputSize() const = 0;
  // out = f(in); in has inputSize() entries, out is resized to outputSize(); no allocation after
  // the first call with a given out
  virtual void evaluate(const Eigen::VectorXd& in, Eigen::VectorXd& out) const noexcept = 0;
  virtual std::string describe() const = 0;
};

class MlpNetwork : public PolicyNetwork {
 public:
  enum class Activation { kTanh, kRelu, kLinear };
  struct Layer {
    Eigen::MatrixXd weights;
    Eigen::VectorXd bias;
    Activation activation = Activation::kLinear;
  };

  // throws InvalidArgument when consecutive layers' sizes do not chain or a value is not finite
  MlpNetwork(std::vector<Layer> layers, Eigen::VectorXd input_mean, Eigen::VectorXd input_std);

  int inputSize() const override;
  int outputSize() const override;
  void evaluate(const Eigen::VectorXd& in, Eigen::VectorXd& out) const noexcept override;
  std::string describe() const override;

 private:
  std::vector<Layer> layers_;
  Eigen::VectorXd input_mean_, input_std_;
  mutable std::vector<Eigen::VectorXd> buffers_;
};

// reads a network file; throws ConfigError naming the file and the problem (missing file, bad
// YAML, unknown format, a layer's unknown key or missing or unknown activation, sizes that do
// not chain)
std::unique_ptr<PolicyNetwork> loadPolicyNetwork(const std::string& path);
// the same from the file's text (e.g. weights received on a topic); `source` names it in errors
std::unique_ptr<PolicyNetwork> parsePolicyNetwork(const std::string& text, const std::string& source);

// a deployed policy of the reference-tracking MDP (train_sac's policy_mlp.yaml): the network and
// its top-level action_scale (rad per unit of output)
struct ImitationPolicyFile {
  std::unique_ptr<PolicyNetwork> network;
  double action_scale = 0.0;
};
// throws ConfigError naming the file: no action_scale, or a network of sizes other than
// obs_dim -> act_dim
ImitationPolicyFile loadImitationPolicyFile(const std::string& path, int obs_dim, int act_dim);

// the largest action_scale accepted (rad of residual per unit of policy output), in policy files
// and env configs alike
constexpr double kMaxActionScale = 2.0;
// the top-level action_scale of a policy file (or of its text, e.g. weights on a topic);
// throws ConfigError naming the file when it is missing, not a number, or outside (0, 2]
double loadActionScale(const std::string& path);
double parseActionScale(const std::string& text, const std::string& source);

}  // namespace cassie_irl::control
