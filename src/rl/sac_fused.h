// The SAC update without autograd (SacConfig::update "fused"): the gradients of the MLPs derived
// by hand, each GEMM one BLAS call on the modules' own parameter tensors (a 1-wide head Eigen's
// matrix-vector product), the elementwise work of a layer in one loop, Adam and Polyak averaging
// as one pass over each parameter, and the passes that do not depend on each other as tasks side
// by side on torch's threads (tasks(); the library is built with OpenMP for it). Only the
// gradients the update needs are computed: the policy step back-propagates through the critics to
// their action inputs without forming the critics' weight gradients (autograd forms and discards
// them). The optimiser states are torch::optim::Adam's own, so checkpoints are the same files
// whichever update wrote them. Includes LibTorch: only for rl/ sources.
#pragma once

#include <torch/torch.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace cassie_irl::rl::fused {

using Linear = std::pair<torch::Tensor, torch::Tensor>;  // weight (out x in), bias (out), contiguous

enum class Activation { relu, tanh, elu };
// throws std::invalid_argument for an activation the fused update lacks
Activation activationOf(const std::string& name);

struct Mlp {
  std::vector<Linear> layers;
  Activation activation = Activation::relu;
};

// every layer's output of one forward pass: out[0] the input, out[l + 1] layer l's (activated for
// the hidden layers)
struct Trace {
  std::vector<torch::Tensor> out;
};

// task(0), ..., task(n - 1) on torch's threads, one task per thread, each single-threaded inside
// (torch's ops and OpenMP OpenBLAS run serially within a parallel region); in order on this thread
// when there is one. The first exception a task throws is rethrown here.
void tasks(int n, const std::function<void(int)>& task);

// the MLP on a contiguous batch (batch x in); fills `trace` when given
torch::Tensor forward(const Mlp& net, const torch::Tensor& x, Trace* trace = nullptr);

// back-propagates dL/dy (batch x out) through the pass in `trace`. With `grads` (two entries per
// layer: weight, bias) it stores dL/dW and dL/db there; it returns dL/dx for the input columns
// [c0, c1), or an undefined tensor when c1 == c0 (the input gradient is not formed then). A layer's
// weight gradient and the gradient it passes down are two tasks (tasks())
torch::Tensor backward(const Mlp& net, const Trace& trace, const torch::Tensor& dy, std::vector<torch::Tensor>* grads,
                       int c0 = 0, int c1 = 0);

// one step of torch::optim::Adam (its options and per-parameter state, created as Adam creates it
// on a first step) on `params` with the given gradients (same order, same shapes)
void adamStep(torch::optim::Adam& optimizer, const std::vector<torch::Tensor>& params,
              const std::vector<torch::Tensor>& grads);

// one Adam step's constants (torch::optim::Adam's update, the bias corrections folded in): m <- b1 m
// + c1 g, v <- b2 v + c2 g^2, w <- w + step m / (sqrt(v) / sqrt_bias2 + eps), g with decay w added
struct AdamConstants {
  float b1, c1, b2, c2, sqrt_bias2, eps, step, decay;
};
// that step over n parameters: 8 wide with AVX2 and FMA (wide, only where kWide: this CPU has
// them), the portable vectorised pass otherwise. adamStep's kernel; the two agree to float rounding
void adamPass(float* w, float* m, float* v, const float* g, long n, const AdamConstants& k, bool wide);
extern const bool kWide;

// target <- (1 - tau) target + tau source for each pair
void polyak(const std::vector<torch::Tensor>& target, const std::vector<torch::Tensor>& source, double tau);

// the parameters of the layers in module order (weight, bias per layer)
std::vector<torch::Tensor> parameters(const Mlp& net);

}  // namespace cassie_irl::rl::fused
