#include "cassie_irl/analysis/integrated_gradients.h"

#include <algorithm>
#include <cmath>

#include "analysis/integrated_gradients_torch.h"
#include "cassie_irl/common/errors.h"
#include "value_decomposition_impl.h"

namespace cassie_irl::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<double> toVector(const torch::Tensor& t) {
  const torch::Tensor c = t.detach().to(torch::kFloat64).contiguous();
  return std::vector<double>(c.data_ptr<double>(), c.data_ptr<double>() + c.numel());
}

}  // namespace

IgMethod parseIgMethod(const std::string& name) {
  if (name == "gausslegendre") return IgMethod::kGaussLegendre;
  if (name == "riemann_left") return IgMethod::kRiemannLeft;
  if (name == "riemann_right") return IgMethod::kRiemannRight;
  if (name == "riemann_middle") return IgMethod::kRiemannMiddle;
  if (name == "riemann_trapezoid") return IgMethod::kRiemannTrapezoid;
  throw ConfigError("unknown integration method '" + name +
                    "'; use gausslegendre, riemann_left, riemann_right, "
                    "riemann_middle or riemann_trapezoid");
}

std::string toString(IgMethod method) {
  switch (method) {
    case IgMethod::kGaussLegendre:
      return "gausslegendre";
    case IgMethod::kRiemannLeft:
      return "riemann_left";
    case IgMethod::kRiemannRight:
      return "riemann_right";
    case IgMethod::kRiemannMiddle:
      return "riemann_middle";
    case IgMethod::kRiemannTrapezoid:
      return "riemann_trapezoid";
  }
  return "?";
}

void gaussLegendre(int n, std::vector<double>* nodes, std::vector<double>* weights) {
  if (n < 1) throw InvalidArgument("gaussLegendre: needs at least 1 point (got " + std::to_string(n) + ")");
  nodes->assign(n, 0.0);
  weights->assign(n, 0.0);
  // the roots are symmetric about 0: find the positive half (and the middle one for odd n)
  for (int i = 1; i <= (n + 1) / 2; ++i) {
    double x = std::cos(kPi * (i - 0.25) / (n + 0.5));
    double dp = 1.0;
    for (int iter = 0; iter < 100; ++iter) {
      // P_n(x) and P_{n-1}(x) by (k+1) P_{k+1} = (2k+1) x P_k - k P_{k-1}
      double p0 = 1.0, p1 = x;
      for (int k = 1; k < n; ++k) {
        const double p2 = ((2.0 * k + 1.0) * x * p1 - k * p0) / (k + 1.0);
        p0 = p1;
        p1 = p2;
      }
      const double pn = n == 1 ? x : p1, pn1 = n == 1 ? 1.0 : p0;
      // P_n'(x) = n (x P_n - P_{n-1}) / (x^2 - 1); the nodes never reach +-1
      dp = n * (x * pn - pn1) / (x * x - 1.0);
      const double step = pn / dp;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    // final derivative at the converged root (one more evaluation keeps the weight accurate)
    double p0 = 1.0, p1 = x;
    for (int k = 1; k < n; ++k) {
      const double p2 = ((2.0 * k + 1.0) * x * p1 - k * p0) / (k + 1.0);
      p0 = p1;
      p1 = p2;
    }
    const double pn = n == 1 ? x : p1, pn1 = n == 1 ? 1.0 : p0;
    dp = n * (x * pn - pn1) / (x * x - 1.0);
    const double w = 2.0 / ((1.0 - x * x) * dp * dp);
    (*nodes)[i - 1] = -x;  // ascending: cos of the first guess is the largest root
    (*nodes)[n - i] = x;
    (*weights)[i - 1] = w;
    (*weights)[n - i] = w;
  }
  if (n % 2 == 1) (*nodes)[n / 2] = 0.0;  // exact zero for the middle node
}

QuadratureRule quadratureRule(IgMethod method, int steps) {
  if (steps < 1 || (method == IgMethod::kRiemannTrapezoid && steps < 2)) {
    throw InvalidArgument("integrated gradients: " + std::to_string(steps) + " steps is too few for " +
                          toString(method) + " (at least " + (method == IgMethod::kRiemannTrapezoid ? "2" : "1") + ")");
  }
  QuadratureRule r;
  r.alphas.resize(steps);
  r.weights.assign(steps, 1.0 / steps);
  switch (method) {
    case IgMethod::kGaussLegendre: {
      std::vector<double> x, w;
      gaussLegendre(steps, &x, &w);
      for (int k = 0; k < steps; ++k) {
        r.alphas[k] = 0.5 * (x[k] + 1.0);  // [-1, 1] -> [0, 1]
        r.weights[k] = 0.5 * w[k];
      }
      break;
    }
    case IgMethod::kRiemannLeft:
      for (int k = 0; k < steps; ++k) r.alphas[k] = static_cast<double>(k) / steps;
      break;
    case IgMethod::kRiemannRight:
      for (int k = 0; k < steps; ++k) r.alphas[k] = static_cast<double>(k + 1) / steps;
      break;
    case IgMethod::kRiemannMiddle:
      for (int k = 0; k < steps; ++k) r.alphas[k] = (k + 0.5) / steps;
      break;
    case IgMethod::kRiemannTrapezoid:
      for (int k = 0; k < steps; ++k) {
        r.alphas[k] = static_cast<double>(k) / (steps - 1);
        r.weights[k] = (k == 0 || k == steps - 1 ? 0.5 : 1.0) / (steps - 1);
      }
      break;
  }
  return r;
}

void IgConfig::validate() const {
  if (steps < 1) throw ConfigError("integrated gradients: steps must be >= 1 (got " + std::to_string(steps) + ")");
  if (max_batch_rows < 1) {
    throw ConfigError("integrated gradients: max_batch_rows must be >= 1 (got " + std::to_string(max_batch_rows) + ")");
  }
  for (double v : baseline) {
    if (!std::isfinite(v)) throw ConfigError("integrated gradients: the baseline holds a non-finite value");
  }
}

TensorAttributions integratedGradients(const DifferentiableFunction& f, const torch::Tensor& inputs,
                                       const torch::Tensor& baselines, const IgConfig& config) {
  config.validate();
  if (inputs.dim() != 2 || inputs.size(0) < 1) {
    throw InvalidArgument("integrated gradients: inputs must be a (samples, dims) tensor with at least one row");
  }
  const int64_t b = inputs.size(0), d = inputs.size(1);
  const torch::Tensor x = inputs.detach();
  torch::Tensor x0;
  if (baselines.defined()) {
    x0 = baselines.detach().to(x.dtype());
  } else if (!config.baseline.empty()) {
    x0 = torch::tensor(config.baseline, torch::kFloat64).to(x.dtype());
  } else {
    x0 = torch::zeros({1, d}, x.options());
  }
  if (x0.dim() == 1) x0 = x0.unsqueeze(0);
  if (x0.dim() != 2 || x0.size(1) != d || (x0.size(0) != 1 && x0.size(0) != b)) {
    throw InvalidArgument("integrated gradients: the baseline has " + std::to_string(x0.numel()) +
                          " values; give one per input dimension (" + std::to_string(d) +
                          ") or one row of them per sample");
  }
  x0 = x0.expand({b, d}).contiguous();

  const QuadratureRule rule = quadratureRule(config.method, config.steps);
  const int64_t s = config.steps;
  const torch::Tensor alphas = torch::tensor(rule.alphas, torch::kFloat64).to(x.dtype()).view({s, 1, 1});
  const torch::Tensor weights = torch::tensor(rule.weights, torch::kFloat64).to(x.dtype()).view({s, 1, 1});
  auto rows = [&](const torch::Tensor& out, int64_t expected) {
    if (out.numel() != expected) {
      throw InvalidArgument("integrated gradients: the function returned " + std::to_string(out.numel()) +
                            " values for " + std::to_string(expected) + " rows; it must return one value per row");
    }
    return out.reshape({expected});
  };

  TensorAttributions r;
  r.attributions = torch::empty({b, d}, x.options());
  r.output = torch::empty({b}, x.options());
  r.baseline_output = torch::empty({b}, x.options());
  // samples per pass so that samples x steps rows stay within max_batch_rows
  const int64_t chunk = std::max<int64_t>(1, config.max_batch_rows / s);
  for (int64_t c0 = 0; c0 < b; c0 += chunk) {
    const int64_t c1 = std::min(b, c0 + chunk), n = c1 - c0;
    const torch::Tensor xc = x.slice(0, c0, c1), x0c = x0.slice(0, c0, c1);
    const torch::Tensor diff = xc - x0c;
    // all steps of all samples of the chunk in one batch, (steps, n, d) -> (steps * n, d), with
    // the two end points appended: F(x) and F(x') come from the same pass (their gradient rows
    // are computed and dropped, cheaper than a second pass at these sizes)
    const torch::Tensor path = (x0c.unsqueeze(0) + alphas * diff.unsqueeze(0)).reshape({s * n, d});
    torch::Tensor points = torch::cat({path, xc, x0c}, 0).detach();
    points.set_requires_grad(true);
    const torch::Tensor out = rows(f(points), (s + 2) * n);
    const torch::Tensor grad = torch::autograd::grad({out.sum()}, {points})[0].slice(0, 0, s * n).view({s, n, d});
    r.attributions.slice(0, c0, c1).copy_((grad * weights).sum(0) * diff);
    r.output.slice(0, c0, c1).copy_(out.slice(0, s * n, (s + 1) * n).detach());
    r.baseline_output.slice(0, c0, c1).copy_(out.slice(0, (s + 1) * n, (s + 2) * n).detach());
  }
  r.delta = r.attributions.sum(1) - (r.output - r.baseline_output);
  return r;
}

Attributions integratedGradients(const ValueDecomposition& model, const std::vector<double>& features,
                                 const IgConfig& config) {
  const ValueDecomposition::Impl& impl = model.impl();
  const torch::Tensor x = impl.featureTensor(features, "integratedGradients");
  if (!config.baseline.empty() && static_cast<int>(config.baseline.size()) != model.inputDim()) {
    throw InvalidArgument("integratedGradients: the baseline has " + std::to_string(config.baseline.size()) +
                          " values, the model takes " + std::to_string(model.inputDim()) +
                          " features; give one per feature or leave it empty for zeros");
  }
  const TensorAttributions t =
      integratedGradients([&impl](const torch::Tensor& in) { return impl.forward(in); }, x, torch::Tensor(), config);
  Attributions a;
  a.samples = static_cast<int>(x.size(0));
  a.dim = model.inputDim();
  a.groups = model.numGroups();
  a.features = toVector(t.attributions);
  a.output = toVector(t.output);
  a.baseline_output = toVector(t.baseline_output);
  a.delta = toVector(t.delta);
  a.group.assign(static_cast<std::size_t>(a.samples) * a.groups, 0.0);
  for (int i = 0; i < a.samples; ++i) {
    for (int g = 0; g < a.groups; ++g) {
      const FeatureGroup& fg = model.groups()[g];
      double sum = 0.0;
      for (int k = 0; k < fg.dim; ++k) sum += a.feature(i, fg.offset + k);
      a.group[static_cast<std::size_t>(i) * a.groups + g] = sum;
    }
  }
  return a;
}

namespace {

std::vector<RankedFeature> rank(const std::vector<double>& values, int samples, int width,
                                const std::vector<std::string>& names) {
  std::vector<RankedFeature> r(width);
  for (int j = 0; j < width; ++j) {
    r[j].index = j;
    r[j].name = j < static_cast<int>(names.size()) ? names[j] : std::to_string(j);
    for (int i = 0; i < samples; ++i) {
      const double v = values[static_cast<std::size_t>(i) * width + j];
      r[j].mean_abs += std::abs(v);
      r[j].mean += v;
    }
    if (samples > 0) r[j].mean_abs /= samples, r[j].mean /= samples;
  }
  std::stable_sort(r.begin(), r.end(),
                   [](const RankedFeature& a, const RankedFeature& b) { return a.mean_abs > b.mean_abs; });
  return r;
}

}  // namespace

std::vector<RankedFeature> rankGroups(const Attributions& a, const std::vector<FeatureGroup>& groups) {
  std::vector<std::string> names;
  for (const FeatureGroup& g : groups) names.push_back(g.name);
  return rank(a.group, a.samples, a.groups, names);
}

std::vector<RankedFeature> rankDimensions(const Attributions& a, const std::vector<std::string>& names) {
  return rank(a.features, a.samples, a.dim, names);
}

}  // namespace cassie_irl::analysis
