// LibTorch side of ValueDecomposition, shared by value_decomposition.cpp and
// integrated_gradients.cpp (private to src/analysis: it includes <torch/torch.h>).
#pragma once

#include <torch/torch.h>

#include <random>
#include <string>
#include <vector>

#include "cassie_irl/analysis/value_decomposition.h"

namespace cassie_irl::analysis {

// The G utility MLPs evaluated together: the feature vector is gathered into a G x d_max block
// (each group's slice, zero-padded to the widest group) and every layer is one batched matrix
// product over the groups. One small MLP per group would cost G times the per-operation
// overhead, which dominates at these sizes (a 50-step attribution is a batch of 50 rows).
class GroupedUtilitiesImpl : public torch::nn::Module {
 public:
  GroupedUtilitiesImpl(const std::vector<FeatureGroup>& groups, const std::vector<int>& hidden,
                       const std::string& activation);
  // standardised features (N x D) -> utilities (N x G)
  torch::Tensor forward(const torch::Tensor& x);
  // weights uniform in +-1/sqrt(fan-in), fan-in counting the group's real inputs only
  void initialise(std::mt19937_64& rng);

 private:
  int groups_ = 0, width_ = 0;
  std::vector<int> group_dims_;
  torch::Tensor index_;                          // (G * d_max) long: which input feeds each padded slot
  torch::Tensor mask_;                           // (1, G, d_max): 1 for a real input, 0 for padding
  std::vector<torch::Tensor> weights_, biases_;  // (G, in, out), (G, 1, out)
  std::string activation_;
};
TORCH_MODULE(GroupedUtilities);

// QMIX mixer (Rashid et al. 2018) with hypernetworks on the features, or the VDN sum
class MixerImpl : public torch::nn::Module {
 public:
  MixerImpl(int input_dim, int groups, const ValueDecompositionConfig& config);
  // utilities (N x G), standardised features (N x D) -> (N)
  torch::Tensor forward(const torch::Tensor& u, const torch::Tensor& x);
  void initialise(std::mt19937_64& rng);

 private:
  MixerType type_;
  int groups_, embed_;
  std::string activation_;  // of the hypernetworks and the state-dependent bias
  bool softplus_ = false;   // non-negative mixing weights by softplus instead of abs
  torch::nn::Linear hyper_w1_a_{nullptr}, hyper_w1_b_{nullptr};
  torch::nn::Linear hyper_w2_a_{nullptr}, hyper_w2_b_{nullptr};
  torch::nn::Linear hyper_b1_{nullptr};
  torch::nn::Linear value_a_{nullptr}, value_b_{nullptr};
  torch::Tensor vdn_bias_;
};
TORCH_MODULE(Mixer);

struct ValueDecomposition::Impl {
  Impl(const std::vector<FeatureGroup>& groups, const ValueDecompositionConfig& config);

  // standardised features, reward units out: y_mean + y_std * mix(u(xs), xs)
  torch::Tensor forward(const torch::Tensor& x_raw) const;
  torch::Tensor standardise(const torch::Tensor& x_raw) const;
  // the raw feature vector (row-major, n x D) as a float tensor; throws InvalidArgument
  torch::Tensor featureTensor(const std::vector<double>& features, const char* what) const;

  std::vector<FeatureGroup> groups;
  ValueDecompositionConfig config;
  int input_dim = 0;
  // all trainable and saved state lives in `net` (utilities, mixer, standardisation buffers)
  struct NetImpl : torch::nn::Module {
    NetImpl(const std::vector<FeatureGroup>& groups, int input_dim, const ValueDecompositionConfig& c);
    GroupedUtilities utilities{nullptr};
    Mixer mixer{nullptr};
    torch::Tensor x_mean, x_std, y_mean, y_std;  // buffers
  };
  std::shared_ptr<NetImpl> net;
};

}  // namespace cassie_irl::analysis
