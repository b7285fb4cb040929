// Integrated Gradients (Sundararajan et al. 2017) of the value-decomposition model, on LibTorch
// autograd, with Captum's defaults (zero baseline, 50 steps, Gauss-Legendre):
//
//   IG_i(x) = (x_i - x'_i) * integral_0^1 dF/dx_i (x' + a (x - x')) da
//           ~ (x_i - x'_i) * sum_k w_k dF/dx_i (x' + a_k (x - x'))
//
// with quadrature nodes a_k and weights w_k on [0, 1] (sum w_k = 1). All steps of a sample (and
// several samples) go through the model as one batch. Completeness says sum_i IG_i = F(x) -
// F(x'); the returned delta = sum_i IG_i - (F(x) - F(x')) measures the quadrature error.
// Attributions are in the model's output units (reward), per input dimension and summed over
// each feature group.
//
// LibTorch stays out of this header; src/analysis/integrated_gradients_torch.h has the tensor-level function
// for any differentiable function (tests, other models).
#pragma once

#include <string>
#include <vector>

#include "cassie_irl/analysis/features.h"

namespace cassie_irl::analysis {

class ValueDecomposition;

enum class IgMethod { kGaussLegendre, kRiemannLeft, kRiemannRight, kRiemannMiddle, kRiemannTrapezoid };

// "gausslegendre" | "riemann_left" | "riemann_right" | "riemann_middle" | "riemann_trapezoid"
// (Captum's names); throws ConfigError naming the choices
IgMethod parseIgMethod(const std::string& name);
std::string toString(IgMethod method);

// n-point Gauss-Legendre rule on [-1, 1]: nodes ascending, weights summing to 2; exact for
// polynomials of degree <= 2n - 1. Nodes by Newton's method on the Legendre polynomial P_n
// (three-term recurrence) from the Chebyshev-like first guess cos(pi (i - 1/4) / (n + 1/2)).
// Throws InvalidArgument for n < 1.
void gaussLegendre(int n, std::vector<double>* nodes, std::vector<double>* weights);

// interpolation points a_k in [0, 1] and weights w_k (sum 1) of a method with `steps` points.
// Riemann left k/n, right (k+1)/n, middle (k+1/2)/n with w = 1/n; trapezoid a = k/(n-1) with
// w = 1/(n-1), halved at the ends (needs n >= 2). Throws InvalidArgument on a bad step count.
struct QuadratureRule {
  std::vector<double> alphas, weights;
};
QuadratureRule quadratureRule(IgMethod method, int steps);

struct IgConfig {
  int steps = 50;
  IgMethod method = IgMethod::kGaussLegendre;
  // the reference input x': empty = all zeros (Captum's default); otherwise one value per input
  // dimension (e.g. ValueDecomposition::featureMean(), "the average reading")
  std::vector<double> baseline;
  // rows (samples x steps) per forward/backward pass. Bounds memory on long sequences, and is
  // faster too: on the development machine passes of 2048 rows ran 1560 attributions/s, passes
  // of 8192 rows 200/s (each pass allocates fresh tensors of some MB)
  int max_batch_rows = 2048;
  // throws ConfigError naming the value
  void validate() const;
};

struct Attributions {
  int samples = 0, dim = 0, groups = 0;
  std::vector<double> features;         // samples x dim, row-major
  std::vector<double> group;            // samples x groups: the sum over each group's dimensions
  std::vector<double> output;           // F(x), per sample
  std::vector<double> baseline_output;  // F(x'), per sample
  std::vector<double> delta;            // sum_i IG_i - (F(x) - F(x')), per sample

  double feature(int sample, int i) const { return features[static_cast<std::size_t>(sample) * dim + i]; }
  double groupValue(int sample, int g) const { return group[static_cast<std::size_t>(sample) * groups + g]; }
};

// attributions of the model's output for n samples (features: n x model.inputDim(), row-major).
// Throws InvalidArgument on a feature or baseline size that does not match the model.
Attributions integratedGradients(const ValueDecomposition& model, const std::vector<double>& features,
                                 const IgConfig& config = {});

// importance over a sequence: mean |attribution| per group / per dimension, largest first
struct RankedFeature {
  int index = 0;  // group or dimension index
  std::string name;
  double mean_abs = 0.0;
  double mean = 0.0;  // signed mean: whether the feature raised or lowered the reward on average
};
std::vector<RankedFeature> rankGroups(const Attributions& a, const std::vector<FeatureGroup>& groups);
std::vector<RankedFeature> rankDimensions(const Attributions& a, const std::vector<std::string>& names);

}  // namespace cassie_irl::analysis
