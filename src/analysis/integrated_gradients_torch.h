// Tensor-level Integrated Gradients for any differentiable function (tests, other models).
// Includes <torch/torch.h>: use only from sources that already build with LibTorch.
#pragma once

#include <torch/torch.h>

#include <functional>

#include "cassie_irl/analysis/integrated_gradients.h"

namespace cassie_irl::analysis {

// (M x D) -> M outputs (shape (M) or (M, 1)), differentiable in its input, row by row
using DifferentiableFunction = std::function<torch::Tensor(const torch::Tensor&)>;

struct TensorAttributions {
  torch::Tensor attributions;     // (B, D)
  torch::Tensor output;           // (B) F(x)
  torch::Tensor baseline_output;  // (B) F(x')
  torch::Tensor delta;            // (B) sum_i IG_i - (F(x) - F(x'))
};

// inputs (B, D); baselines (B, D), (D) or (1, D), or undefined for zeros (config.baseline, when
// not empty, is used when baselines is undefined). Computes in the inputs' dtype (double for an
// exact check). Throws InvalidArgument on mismatched shapes or a function that does not return
// one value per row.
TensorAttributions integratedGradients(const DifferentiableFunction& f, const torch::Tensor& inputs,
                                       const torch::Tensor& baselines, const IgConfig& config = {});

}  // namespace cassie_irl::analysis
