// A monotonic value decomposition of a reward over feature groups (the paper's "VDN"):
//
//   r(x) ~ mix(u_1(x_1), ..., u_G(x_G); x)
//
// with one utility network u_g per feature group g (an MLP on that group's dimensions alone) and
// a mixer that is non-decreasing in every utility:
//   VDN   (Sunehag et al. 2017): mix = sum_g u_g, plus a learned constant.
//   QMIX  (Rashid et al. 2018):  mix = w2(x) . elu(W1(x)^T u + b1(x)) + V(x), where W1 (G x embed)
//         and w2 (embed) are hypernetwork outputs (Linear-act-Linear on the whole feature vector
//         x) made non-negative, so that d mix / d u_g >= 0; b1 is a linear hypernetwork of x and
//         V a Linear-act-Linear state-dependent bias.
//         Two departures from the QMIX code, both options, chosen by default for the attribution:
//         Integrated Gradients integrates dF/dx along a straight path, and abs() makes that
//         integrand jump wherever one of the ~400 hypernetwork outputs changes sign on the path;
//         Gauss-Legendre converges slowly across jumps. Measured on this layout (45 features,
//         200 samples, 50 steps), |delta| / |F(x) - F(x')|: abs median 2e-3, 90th percentile
//         2e-2 (the 1% completeness bar fails for ~1 sample in 5); softplus median 3e-5, 90th
//         percentile 3e-4. So mixing_weights defaults to softplus (abs = Rashid et al.), and
//         act to ELU (relu = the QMIX code's).
// The mixer is monotonic in the utilities, not in the raw features: each utility is a free
// function of its group, so Integrated Gradients (integrated_gradients.h) attributes the output
// to each feature through its own group's utility and through the hypernetworks.
//
// Inputs are standardised with the training set's mean and standard deviation, and the target
// likewise; both are part of the model (saved with it), so evaluate() and the attributions take
// and give raw feature values and reward units.
//
// LibTorch stays behind the pimpl: this header compiles without it.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "cassie_irl/analysis/features.h"

namespace cassie_irl::analysis {

enum class MixerType { kQmix, kVdn };

// "qmix" | "vdn"; throws ConfigError naming the choices
MixerType parseMixerType(const std::string& name);
std::string toString(MixerType type);

struct ValueDecompositionConfig {
  MixerType mixer = MixerType::kQmix;
  std::vector<int> utility_hidden = {64, 64};  // per-group utility MLP widths
  std::string utility_activation = "elu";      // elu | relu | tanh
  int embed = 32;                              // QMIX mixing width (Rashid et al.: 32)
  int hypernet_hidden = 64;                    // QMIX hypernetwork hidden width (Rashid et al.: 64)
  std::string hypernet_activation = "elu";     // elu | relu (the QMIX code's) | tanh
  // how the hypernetwork outputs are made non-negative: softplus (smooth, see above) | abs
  // (Rashid et al.)
  std::string mixing_weights = "softplus";
  std::uint64_t seed = 0;  // initial weights
  // throws ConfigError naming the value
  void validate() const;
};

struct FitConfig {
  double lr = 3e-4;  // Adam, as in the paper
  int batch = 256;
  int epochs = 100;             // passes over the training split
  double holdout = 0.2;         // fraction of the samples held out for the report (0 < h < 1)
  std::uint64_t seed = 0;       // split and minibatch order
  int torch_threads = 1;        // > 0: sets LibTorch's (process-wide) thread count
  std::ostream* log = nullptr;  // one line per log_every epochs when given
  int log_every = 10;
};

struct FitMetrics {
  double r2 = 0.0;    // 1 - SSE / SST about the split's own mean
  double rmse = 0.0;  // reward units
};

struct FitReport {
  FitMetrics holdout, train;
  int train_samples = 0, holdout_samples = 0;
  int epochs = 0;
  double seconds = 0.0;
};

// one sample's decomposition: the utilities, the output, and how much a unit change of each
// utility moves the output (d mix / d u_g; 1 for VDN, >= 0 for QMIX)
struct Decomposition {
  std::vector<double> utilities;      // n x G, row-major
  std::vector<double> mixer_weights;  // n x G: d output / d utility
  std::vector<double> output;         // n
};

class ValueDecomposition {
 public:
  // one utility per group, over the group's [offset, offset + dim) slice of the feature vector;
  // the groups must tile [0, input_dim) in order (FeatureSet::groups() does). Throws
  // ConfigError on an empty or non-tiling layout or a bad config.
  ValueDecomposition(const std::vector<FeatureGroup>& groups, const ValueDecompositionConfig& config = {});
  ~ValueDecomposition();
  ValueDecomposition(ValueDecomposition&&) noexcept;
  ValueDecomposition& operator=(ValueDecomposition&&) noexcept;
  ValueDecomposition(const ValueDecomposition&) = delete;
  ValueDecomposition& operator=(const ValueDecomposition&) = delete;

  // fits the model to targets (n values) on features (n x inputDim(), row-major) by MSE with
  // Adam: sets the standardisation from the training split, holds out config.holdout of the
  // samples (shuffled) and reports R^2 and RMSE on them. Throws InvalidArgument on sizes that do
  // not match, non-finite values, or fewer than 10 samples.
  FitReport fit(const std::vector<double>& features, const std::vector<double>& targets, const FitConfig& config = {});
  // R^2 and RMSE of the model on given samples (no training)
  FitMetrics score(const std::vector<double>& features, const std::vector<double>& targets) const;

  // the model's output for n samples (features n x inputDim()); throws InvalidArgument when the
  // size is not a multiple of inputDim()
  std::vector<double> evaluate(const std::vector<double>& features) const;
  double evaluateOne(const std::vector<double>& x) const;
  Decomposition decompose(const std::vector<double>& features) const;
  // the mixer alone on given utilities (n x G) and features (n x inputDim()): for checking its
  // monotonicity; returns n outputs, and d output / d utility (n x G) when gradient is given
  std::vector<double> mix(const std::vector<double>& utilities, const std::vector<double>& features,
                          std::vector<double>* gradient = nullptr) const;

  // a binary LibTorch archive with the layout, config, standardisation and weights; written to
  // path.tmp and renamed so that a crash never leaves half a file. Throws ConfigError.
  void save(const std::string& path) const;
  // loads weights into this model; throws ConfigError when the file is missing, corrupt, not a
  // value-decomposition model, or holds another layout or network shape (naming both)
  void load(const std::string& path);
  // a model of the layout and config stored in the file
  static ValueDecomposition fromFile(const std::string& path);

  int inputDim() const;
  int numGroups() const;
  const std::vector<FeatureGroup>& groups() const;
  const ValueDecompositionConfig& config() const;
  // the training split's feature mean (a natural IG baseline: "the average reading")
  std::vector<double> featureMean() const;

  struct Impl;  // src/analysis/value_decomposition_impl.h (LibTorch)
  Impl& impl() { return *impl_; }
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace cassie_irl::analysis
