// LibTorch networks of the learners. Include only from nn/ and rl/ sources: <torch/torch.h> is
// heavy to compile, so no widely included header pulls it in.
#pragma once

#include <torch/torch.h>

#include <string>
#include <utility>
#include <vector>

namespace cassie_irl::nn {

struct MlpConfig {
  std::vector<int> hidden = {256, 256};
  std::string activation = "relu";  // relu | tanh | elu
};

// throws ConfigError naming the value when the activation is unknown or a layer is empty
void validate(const MlpConfig& config);

class MlpImpl : public torch::nn::Module {
 public:
  MlpImpl(int in, int out, const MlpConfig& config);
  torch::Tensor forward(torch::Tensor x);
  int inputSize() const { return in_; }
  int outputSize() const { return out_; }
  // weights (out x in) and biases of the linear layers, in order
  std::vector<std::pair<torch::Tensor, torch::Tensor>> linearLayers() const;
  const std::string& activation() const { return activation_; }

 private:
  torch::nn::Sequential net_;
  std::string activation_;
  int in_, out_;
};
TORCH_MODULE(Mlp);

// tanh-squashed Gaussian: a = tanh(u), u ~ N(mean(s), std(s))
class SquashedGaussianPolicyImpl : public torch::nn::Module {
 public:
  SquashedGaussianPolicyImpl(int obs_dim, int act_dim, const MlpConfig& config);
  // mean and log-std of u (log-std clamped to [-5, 2])
  std::pair<torch::Tensor, torch::Tensor> forward(torch::Tensor obs);
  // a reparameterised sample and its log-probability (batch x 1)
  std::pair<torch::Tensor, torch::Tensor> sample(torch::Tensor obs);
  // log-probability of given squashed actions in (-1, 1) (batch x 1)
  torch::Tensor logProb(torch::Tensor obs, torch::Tensor action);
  torch::Tensor deterministic(torch::Tensor obs);
  // the layers computing the mean of u (the last layer's log-std rows dropped); tanh of their
  // output is the deterministic action
  std::vector<std::pair<torch::Tensor, torch::Tensor>> meanLayers() const;
  const std::string& activation() const { return trunk_->activation(); }
  // every linear layer of the trunk (the last one's rows: the mean, then the raw log-std)
  std::vector<std::pair<torch::Tensor, torch::Tensor>> trunkLayers() const { return trunk_->linearLayers(); }
  int obsDim() const { return obs_dim_; }
  int actDim() const { return act_dim_; }

 private:
  Mlp trunk_{nullptr};
  int obs_dim_, act_dim_;
};
TORCH_MODULE(SquashedGaussianPolicy);

// two independent Q(s, a) networks
class TwinQImpl : public torch::nn::Module {
 public:
  TwinQImpl(int obs_dim, int act_dim, const MlpConfig& config);
  std::pair<torch::Tensor, torch::Tensor> forward(torch::Tensor obs, torch::Tensor action);
  // the linear layers of Q1 (index 0) or Q2 (1); parameters() lists Q1's then Q2's in this order
  std::vector<std::pair<torch::Tensor, torch::Tensor>> layers(int index) const {
    return (index == 0 ? q1_ : q2_)->linearLayers();
  }

 private:
  Mlp q1_{nullptr}, q2_{nullptr};
};
TORCH_MODULE(TwinQ);

// target <- (1 - tau) target + tau source, parameter by parameter
void polyakUpdate(torch::nn::Module& target, const torch::nn::Module& source, double tau);
// target <- source
void hardUpdate(torch::nn::Module& target, const torch::nn::Module& source);
// true when every parameter is finite
bool allFinite(const torch::nn::Module& module);
// the sizes of every parameter, in order, as one tensor (stored beside a checkpoint: LibTorch's
// load replaces a parameter of another size silently)
torch::Tensor parameterShape(const torch::nn::Module& module);

// writes linear layers (weight, bias) as a cassie_irl_mlp_v1 YAML network (control/policy_network.h)
// for Eigen evaluation without LibTorch: hidden layers use `hidden_activation` (relu | tanh), the
// last `output_activation` (tanh | linear); `metadata` entries become top-level keys. Written
// atomically; throws ConfigError for an activation the format lacks or an unwritable file.
// serialises an archive in memory and writes it with writeFileAtomic (common/files.h): a full disk
// or a file-size limit throws IoError naming the path and keeps the previous file
void saveArchive(torch::serialize::OutputArchive& archive, const std::string& path);

void exportMlpYaml(const std::string& path, const std::vector<std::pair<torch::Tensor, torch::Tensor>>& layers,
                   const std::string& hidden_activation, const std::string& output_activation,
                   const std::vector<std::pair<std::string, std::string>>& metadata);

}  // namespace cassie_irl::nn
