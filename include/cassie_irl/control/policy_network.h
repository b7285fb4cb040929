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
// A layer holds exactly these three keys; every other top-level key is metadata (action_scale,
// trained_by, ...), except one that looks like a misspelling of a key the loaders read
// (`input_means`, `actoin_scale`), which is refused.
//
// Precision (issue 16, item 5): a policy network is evaluated in float32 by default
// (MlpNetwork::Precision::kFloat): weights held as float32 in column panels, the first layer
// accumulated in double (it carries most of the rounding error), the later layers in float32,
// zero (ReLU-off) inputs skipped, the output layer's activation in double; about 2.5x faster. On
// observation-like inputs its outputs are within 1e-5 of the double evaluation (about 2e-6 on the
// shipped policies over walks and falls, which reach 21 and partly take the double path;
// test/test_policy_inference.cpp, bench/bench_policy.cpp); not on arbitrary inputs: every entry uniform in +-5 reaches
// ~3e-5 on the shipped policies. Float32 rounding grows with the size of the values (ReLU layers scale with their
// input), so an input whose normalised value exceeds kFloatInputRange in magnitude is evaluated in double instead, and
// a non-finite input gives all-NaN outputs (the controllers then command damping). A reward network (`kind: reward`:
// its values are compared and ranked to 1e-9) is evaluated in double (Precision::kDouble); evaluateDouble() is the
// double evaluation of any network.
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
  // kFloat: the float32 evaluation above; kDouble: evaluate() is evaluateDouble()
  enum class Precision { kFloat, kDouble };
  struct Layer {
    Eigen::MatrixXd weights;
    Eigen::VectorXd bias;
    Activation activation = Activation::kLinear;
  };
  // the largest |normalised input| evaluated in float32; beyond it, evaluate() uses double
  static constexpr double kFloatInputRange = 12.0;

  // throws InvalidArgument when consecutive layers' sizes do not chain or a value is not finite
  MlpNetwork(std::vector<Layer> layers, Eigen::VectorXd input_mean, Eigen::VectorXd input_std,
             Precision precision = Precision::kFloat);

  int inputSize() const override;
  int outputSize() const override;
  // in the network's precision (see the top of this file); no allocation after the first call
  // with a given out
  void evaluate(const Eigen::VectorXd& in, Eigen::VectorXd& out) const noexcept override;
  // the reference: plain Eigen in double precision (the evaluation before issue 16), for double
  // networks, the tests and bench/bench_policy.cpp
  void evaluateDouble(const Eigen::VectorXd& in, Eigen::VectorXd& out) const noexcept;
  Precision precision() const { return precision_; }
  std::string describe() const override;

 private:
  // a layer as the float32 evaluation reads it: rows padded to a multiple of 4, cut into panels of
  // up to 32 rows (16 for the first layer), each panel stored column after column
  struct PanelLayer {
    int rows = 0, padded_rows = 0, cols = 0;
    std::vector<float, Eigen::aligned_allocator<float>> weights;
    std::vector<float> bias;  // padded_rows entries (the first layer's in first_bias_)
    Activation activation = Activation::kLinear;
  };
  void evaluateFloat(const Eigen::VectorXd& in, Eigen::VectorXd& out) const noexcept;

  std::vector<Layer> layers_;
  Eigen::VectorXd input_mean_, input_std_;
  Precision precision_;
  mutable std::vector<Eigen::VectorXd> buffers_;
  // float32 evaluation: panels and scratch (normalised input, layer outputs, non-zero inputs)
  std::vector<PanelLayer> panels_;
  std::vector<double> first_bias_;
  mutable std::vector<double> z_, first_out_, nz_value_d_;
  mutable std::vector<float, Eigen::aligned_allocator<float>> act_[2];
  mutable std::vector<float> nz_value_f_;
  mutable std::vector<int> nz_index_;
};

// reads a network file (Precision::kDouble for `kind: reward`, kFloat otherwise); throws
// ConfigError naming the file and the problem (missing file, bad YAML, unknown format, a layer's
// unknown key or missing or unknown activation, sizes that do not chain)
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

// what an imitation policy file says about its outputs: action_scale as above, and `output`:
// tanh (the default: the network's outputs are the actions in [-1, 1]) or squashed_gaussian (the
// SAC actor whole: act_dim means then act_dim log standard deviations, before tanh, clamped to
// [kLogStdMin, kLogStdMax]; Sac::exportPolicyMlp(..., stochastic), which a trainer publishes for
// actor groups whose policy node explores). ConfigError names the file and the bad value.
struct PolicyMetadata {
  double action_scale = 0.0;
  bool stochastic = false;  // output: squashed_gaussian
};
constexpr double kLogStdMin = -5.0, kLogStdMax = 2.0;  // as the trained actor clamps (nn/networks.cpp)
PolicyMetadata loadPolicyMetadata(const std::string& path);
PolicyMetadata parsePolicyMetadata(const std::string& text, const std::string& source);

}  // namespace cassie_irl::control
