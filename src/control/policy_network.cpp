#include "cassie_irl/control/policy_network.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/yaml_config.h"
#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl::control {

namespace {

// panel heights: float accumulators fill 8 SSE registers at 32 rows, double ones at 16
constexpr int kFloatPanel = 32;
constexpr int kDoublePanel = 16;

// the height of the next panel with `left` (a multiple of 4) rows left
int panelHeight(int left, int largest) {
  int h = largest;
  while (h > 4 && h > left) h /= 2;
  return h;
}

// y[0, H) = bias + sum_k w[idx[k]] val[k], w one panel stored column after column (H floats each)
template <int H>
void floatPanel(const float* w, const int* idx, const float* val, int nnz, const float* bias, float* y) {
  using V = Eigen::Matrix<float, H, 1>;
  V acc = Eigen::Map<const V>(bias);
  for (int k = 0; k < nnz; ++k) {
    acc.noalias() += Eigen::Map<const V, Eigen::Aligned16>(w + static_cast<std::size_t>(idx[k]) * H) * val[k];
  }
  Eigen::Map<V> dst(y);
  dst = acc;
}

// the same with float weights and double inputs and accumulators (the first layer)
template <int H>
void mixedPanel(const float* w, const int* idx, const double* val, int nnz, const double* bias, double* y) {
#if defined(__SSE2__)
  __m128d acc[H / 2];
  for (int r = 0; r < H / 2; ++r) acc[r] = _mm_loadu_pd(bias + 2 * r);
  for (int k = 0; k < nnz; ++k) {
    const float* c = w + static_cast<std::size_t>(idx[k]) * H;
    const __m128d v = _mm_set1_pd(val[k]);
    for (int r = 0; r < H / 2; ++r) {
      // two floats widened to two doubles
      const __m128d wd = _mm_cvtps_pd(_mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(c + 2 * r))));
      acc[r] = _mm_add_pd(acc[r], _mm_mul_pd(wd, v));
    }
  }
  for (int r = 0; r < H / 2; ++r) _mm_storeu_pd(y + 2 * r, acc[r]);
#else
  double acc[H];
  for (int r = 0; r < H; ++r) acc[r] = bias[r];
  for (int k = 0; k < nnz; ++k) {
    const float* c = w + static_cast<std::size_t>(idx[k]) * H;
    for (int r = 0; r < H; ++r) acc[r] += static_cast<double>(c[r]) * val[k];
  }
  for (int r = 0; r < H; ++r) y[r] = acc[r];
#endif
}

// the non-zero entries of x[0, n) (ReLU zeros contribute nothing), without a branch per entry
template <typename T>
int nonZeros(const T* x, int n, int* idx, T* val) {
  int nnz = 0;
  for (int j = 0; j < n; ++j) {
    idx[nnz] = j;
    val[nnz] = x[j];
    nnz += x[j] != T(0);
  }
  return nnz;
}

}  // namespace

MlpNetwork::MlpNetwork(std::vector<Layer> layers, Eigen::VectorXd input_mean, Eigen::VectorXd input_std,
                       Precision precision)
    : layers_(std::move(layers)),
      input_mean_(std::move(input_mean)),
      input_std_(std::move(input_std)),
      precision_(precision) {
  if (layers_.empty()) throw InvalidArgument("an MLP needs at least one layer");
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    const Layer& l = layers_[i];
    if (l.bias.size() != l.weights.rows()) {
      throw InvalidArgument("layer " + std::to_string(i) + ": bias has " + std::to_string(l.bias.size()) +
                            " entries, weights have " + std::to_string(l.weights.rows()) + " rows");
    }
    if (i > 0 && l.weights.cols() != layers_[i - 1].weights.rows()) {
      throw InvalidArgument("layer " + std::to_string(i) + " takes " + std::to_string(l.weights.cols()) +
                            " inputs but layer " + std::to_string(i - 1) + " gives " +
                            std::to_string(layers_[i - 1].weights.rows()));
    }
    if (!l.weights.allFinite() || !l.bias.allFinite()) {
      throw InvalidArgument("layer " + std::to_string(i) + " holds a non-finite value");
    }
  }
  const int n = inputSize();
  if (input_mean_.size() == 0) input_mean_ = Eigen::VectorXd::Zero(n);
  if (input_std_.size() == 0) input_std_ = Eigen::VectorXd::Ones(n);
  if (input_mean_.size() != n || input_std_.size() != n) {
    throw InvalidArgument("input_mean/input_std need " + std::to_string(n) + " entries");
  }
  if (!(input_std_.array() > 0.0).all() || !input_mean_.allFinite() || !input_std_.allFinite()) {
    throw InvalidArgument("input_std must be finite and > 0, input_mean finite");
  }
  buffers_.resize(layers_.size());
  for (std::size_t i = 0; i < layers_.size(); ++i) buffers_[i].resize(layers_[i].bias.size());
  // a weight beyond float32's range stays in double
  constexpr double kFloatWeightRange = 1e30;
  for (const Layer& l : layers_) {
    if (l.weights.cwiseAbs().maxCoeff() > kFloatWeightRange || l.bias.cwiseAbs().maxCoeff() > kFloatWeightRange) {
      precision_ = Precision::kDouble;
    }
  }

  // the float32 panels
  int widest = n;
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    const Layer& l = layers_[i];
    PanelLayer p;
    p.rows = static_cast<int>(l.weights.rows());
    p.cols = static_cast<int>(l.weights.cols());
    p.padded_rows = (p.rows + 3) / 4 * 4;
    p.activation = l.activation;
    p.weights.assign(static_cast<std::size_t>(p.padded_rows) * p.cols, 0.0f);
    p.bias.assign(static_cast<std::size_t>(p.padded_rows), 0.0f);
    const int largest = i == 0 ? kDoublePanel : kFloatPanel;
    for (int r0 = 0; r0 < p.padded_rows; r0 += panelHeight(p.padded_rows - r0, largest)) {
      const int h = panelHeight(p.padded_rows - r0, largest);
      float* panel = p.weights.data() + static_cast<std::size_t>(r0) * p.cols;
      for (int c = 0; c < p.cols; ++c) {
        for (int r = 0; r < h && r0 + r < p.rows; ++r) panel[c * h + r] = static_cast<float>(l.weights(r0 + r, c));
      }
    }
    for (int r = 0; r < p.rows; ++r) p.bias[static_cast<std::size_t>(r)] = static_cast<float>(l.bias(r));
    if (i == 0) {
      first_bias_.assign(static_cast<std::size_t>(p.padded_rows), 0.0);
      for (int r = 0; r < p.rows; ++r) first_bias_[static_cast<std::size_t>(r)] = l.bias(r);
      first_out_.assign(static_cast<std::size_t>(p.padded_rows), 0.0);
    }
    widest = std::max(widest, p.padded_rows);
    panels_.push_back(std::move(p));
  }
  z_.assign(static_cast<std::size_t>(n), 0.0);
  nz_value_d_.assign(static_cast<std::size_t>(n), 0.0);
  nz_value_f_.assign(static_cast<std::size_t>(widest), 0.0f);
  nz_index_.assign(static_cast<std::size_t>(widest), 0);
  act_[0].assign(static_cast<std::size_t>(widest), 0.0f);
  act_[1].assign(static_cast<std::size_t>(widest), 0.0f);
}

int MlpNetwork::inputSize() const { return static_cast<int>(layers_.front().weights.cols()); }
int MlpNetwork::outputSize() const { return static_cast<int>(layers_.back().weights.rows()); }

void MlpNetwork::evaluate(const Eigen::VectorXd& in, Eigen::VectorXd& out) const noexcept {
  if (precision_ == Precision::kDouble) {
    evaluateDouble(in, out);
  } else {
    evaluateFloat(in, out);
  }
}

void MlpNetwork::evaluateDouble(const Eigen::VectorXd& in, Eigen::VectorXd& out) const noexcept {
  out.resize(outputSize());
  const Eigen::VectorXd* x = nullptr;
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    const Layer& l = layers_[i];
    Eigen::VectorXd& y = buffers_[i];
    if (i == 0) {
      y.noalias() = l.weights * ((in - input_mean_).cwiseQuotient(input_std_));
    } else {
      y.noalias() = l.weights * (*x);
    }
    y += l.bias;
    switch (l.activation) {
      case Activation::kTanh:
        y = y.array().tanh().matrix();
        break;
      case Activation::kRelu:
        y = y.cwiseMax(0.0);
        break;
      case Activation::kLinear:
        break;
    }
    x = &y;
  }
  out = *x;
}

void MlpNetwork::evaluateFloat(const Eigen::VectorXd& in, Eigen::VectorXd& out) const noexcept {
  out.resize(outputSize());
  // normalise; a non-finite input is flagged, a large one evaluated in double
  const int n = inputSize();
  bool finite = true, in_range = true;
  for (int j = 0; j < n; ++j) {
    const double z = (in[j] - input_mean_[j]) / input_std_[j];
    z_[static_cast<std::size_t>(j)] = z;
    finite = finite && std::isfinite(in[j]);
    in_range = in_range && std::abs(z) <= kFloatInputRange;
  }
  if (!finite) {
    out.setConstant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  if (!in_range) {
    evaluateDouble(in, out);
    return;
  }
  const std::size_t last = panels_.size() - 1;
  // first layer: float weights, double accumulators
  const PanelLayer& first = panels_[0];
  int nnz = nonZeros(z_.data(), n, nz_index_.data(), nz_value_d_.data());
  for (int r0 = 0; r0 < first.padded_rows;) {
    const int h = panelHeight(first.padded_rows - r0, kDoublePanel);
    const float* w = first.weights.data() + static_cast<std::size_t>(r0) * first.cols;
    const double* b = first_bias_.data() + r0;
    double* y = first_out_.data() + r0;
    switch (h) {
      case 16:
        mixedPanel<16>(w, nz_index_.data(), nz_value_d_.data(), nnz, b, y);
        break;
      case 8:
        mixedPanel<8>(w, nz_index_.data(), nz_value_d_.data(), nnz, b, y);
        break;
      default:
        mixedPanel<4>(w, nz_index_.data(), nz_value_d_.data(), nnz, b, y);
        break;
    }
    r0 += h;
  }
  // the output layer's activation in double
  auto finish = [&](auto value, Activation act) {
    for (int r = 0; r < static_cast<int>(out.size()); ++r) {
      const double v = value(r);
      out[r] = act == Activation::kTanh ? std::tanh(v) : act == Activation::kRelu ? std::max(v, 0.0) : v;
    }
  };
  if (last == 0) {
    finish([&](int r) { return first_out_[static_cast<std::size_t>(r)]; }, first.activation);
    return;
  }
  // hidden activations in float32
  auto activate = [](float* y, int rows, Activation act) {
    if (act == Activation::kRelu) {
      for (int r = 0; r < rows; ++r) y[r] = std::max(y[r], 0.0f);
    } else if (act == Activation::kTanh) {
      Eigen::Map<Eigen::ArrayXf> a(y, rows);
      a = a.tanh();
    }
  };
  float* x = act_[0].data();
  for (int r = 0; r < first.rows; ++r) x[r] = static_cast<float>(first_out_[static_cast<std::size_t>(r)]);
  activate(x, first.rows, first.activation);
  int width = first.rows;
  for (std::size_t i = 1; i <= last; ++i) {
    const PanelLayer& l = panels_[i];
    float* y = act_[i % 2].data();
    nnz = nonZeros(x, width, nz_index_.data(), nz_value_f_.data());
    for (int r0 = 0; r0 < l.padded_rows;) {
      const int h = panelHeight(l.padded_rows - r0, kFloatPanel);
      const float* w = l.weights.data() + static_cast<std::size_t>(r0) * l.cols;
      const float* b = l.bias.data() + r0;
      switch (h) {
        case 32:
          floatPanel<32>(w, nz_index_.data(), nz_value_f_.data(), nnz, b, y + r0);
          break;
        case 16:
          floatPanel<16>(w, nz_index_.data(), nz_value_f_.data(), nnz, b, y + r0);
          break;
        case 8:
          floatPanel<8>(w, nz_index_.data(), nz_value_f_.data(), nnz, b, y + r0);
          break;
        default:
          floatPanel<4>(w, nz_index_.data(), nz_value_f_.data(), nnz, b, y + r0);
          break;
      }
      r0 += h;
    }
    if (i == last) {
      finish([&](int r) { return static_cast<double>(y[r]); }, l.activation);
      return;
    }
    activate(y, l.rows, l.activation);
    x = y;
    width = l.rows;
  }
}

std::string MlpNetwork::describe() const {
  std::ostringstream s;
  s << "mlp " << inputSize();
  for (const Layer& l : layers_) s << "->" << l.bias.size();
  return s.str();
}

namespace {

Eigen::VectorXd readVector(const YAML::Node& n, const std::string& file, const std::string& what) {
  if (!n.IsSequence()) throw ConfigError("policy file '" + file + "': " + what + " must be a list");
  Eigen::VectorXd v(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    try {
      v[static_cast<Eigen::Index>(i)] = n[i].as<double>();
    } catch (const YAML::Exception&) {
      throw ConfigError("policy file '" + file + "': " + what + "[" + std::to_string(i) + "] is not a number");
    }
  }
  return v;
}

}  // namespace

std::unique_ptr<PolicyNetwork> networkFromYaml(const YAML::Node& root, const std::string& path);

namespace {

// any yaml-cpp error left (a node of an unexpected kind) names the file too
std::unique_ptr<PolicyNetwork> readNetwork(const YAML::Node& root, const std::string& path) {
  try {
    return networkFromYaml(root, path);
  } catch (const YAML::Exception& e) {
    throw ConfigError("policy file '" + path + "': " + e.what() + " (see the format in control/policy_network.h)");
  }
}

}  // namespace

// the top-level keys the loaders read; every other top-level key is metadata (trained_by, ...)
const std::vector<std::string> kReadTopKeys = {"format",       "layers",  "input_mean",  "input_std",
                                               "action_scale", "kind",    "input",       "obs_dim",
                                               "act_dim",      "version", "observation", "output"};

std::unique_ptr<PolicyNetwork> loadPolicyNetwork(const std::string& path) {
  if (!std::filesystem::exists(path)) {
    throw ConfigError("policy file '" + path +
                      "' does not exist; set the policy node's ~policy_file parameter to a "
                      "cassie_irl_mlp_v1 YAML file (see config/policies/; " +
                      sim::pathLookupRule() + ")");
  }
  if (std::filesystem::is_directory(path)) {
    throw ConfigError("policy file '" + path + "' is a directory; give the path of a cassie_irl_mlp_v1 YAML file");
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError("policy file '" + path + "' is not valid YAML: " + e.what());
  } catch (const std::ios_base::failure& e) {
    throw ConfigError("policy file '" + path + "' cannot be read (" + e.what() + ")");
  }
  return readNetwork(root, path);
}

std::unique_ptr<PolicyNetwork> parsePolicyNetwork(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError("policy file '" + source + "' is not valid YAML: " + e.what());
  }
  return readNetwork(root, source);
}

namespace {

MlpNetwork::Layer readLayer(const YAML::Node& ln, std::size_t i, const std::string& path) {
  const std::string where = "layers[" + std::to_string(i) + "]";
  auto fail = [&](const std::string& what) { throw ConfigError("policy file '" + path + "': " + where + what); };
  if (!ln.IsMap()) fail(" must be a mapping with weights, bias and activation");
  checkKeys(ln, {"weights", "bias", "activation"}, path, where + ".");
  MlpNetwork::Layer layer;
  const YAML::Node w = ln["weights"];
  if (!w) fail(" has no weights (a list of rows, one per output)");
  if (!w.IsSequence() || w.size() == 0) fail(".weights must be a list of rows");
  const std::size_t rows = w.size();
  const std::size_t cols = w[0].IsSequence() ? w[0].size() : 0;
  layer.weights.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  for (std::size_t r = 0; r < rows; ++r) {
    const Eigen::VectorXd row = readVector(w[r], path, where + ".weights[" + std::to_string(r) + "]");
    if (static_cast<std::size_t>(row.size()) != cols) fail(".weights rows differ in length");
    layer.weights.row(static_cast<Eigen::Index>(r)) = row.transpose();
  }
  if (!ln["bias"]) fail(" has no bias (a list of " + std::to_string(rows) + " entries, one per output)");
  layer.bias = readVector(ln["bias"], path, where + ".bias");
  // no default: a misspelt or forgotten activation must not make the layer linear unnoticed
  if (!ln["activation"]) fail(" has no activation; give one of tanh | relu | linear");
  std::string act;
  try {
    act = ln["activation"].as<std::string>();
  } catch (const YAML::Exception&) {
    fail(".activation must be one of tanh | relu | linear");
  }
  if (act == "tanh") {
    layer.activation = MlpNetwork::Activation::kTanh;
  } else if (act == "relu") {
    layer.activation = MlpNetwork::Activation::kRelu;
  } else if (act == "linear") {
    layer.activation = MlpNetwork::Activation::kLinear;
  } else {
    fail(".activation '" + act + "' is unknown (tanh | relu | linear)");
  }
  return layer;
}

}  // namespace

std::unique_ptr<PolicyNetwork> networkFromYaml(const YAML::Node& root, const std::string& path) {
  if (!root.IsMap()) {
    throw ConfigError("policy file '" + path + "': the top level must be a mapping (format, layers, ...)");
  }
  checkMisspeltKeys(root, kReadTopKeys, path);
  std::string format;
  try {
    format = root["format"] ? root["format"].as<std::string>() : "";
  } catch (const YAML::Exception&) {
    format = "(not a string)";
  }
  if (format != "cassie_irl_mlp_v1") {
    throw ConfigError("policy file '" + path + "': format '" + format +
                      "' is not supported (expected format: cassie_irl_mlp_v1)");
  }
  const YAML::Node layers_node = root["layers"];
  if (!layers_node || !layers_node.IsSequence() || layers_node.size() == 0) {
    throw ConfigError("policy file '" + path + "': 'layers' must be a non-empty list");
  }
  std::vector<MlpNetwork::Layer> layers;
  for (std::size_t i = 0; i < layers_node.size(); ++i) layers.push_back(readLayer(layers_node[i], i, path));
  Eigen::VectorXd mean, stddev;
  if (root["input_mean"]) mean = readVector(root["input_mean"], path, "input_mean");
  if (root["input_std"]) stddev = readVector(root["input_std"], path, "input_std");
  try {
    // a reward network's values are compared and ranked to 1e-9: double; a policy: float32
    const bool reward = root["kind"] && root["kind"].IsScalar() && root["kind"].Scalar() == "reward";
    return std::make_unique<MlpNetwork>(std::move(layers), std::move(mean), std::move(stddev),
                                        reward ? MlpNetwork::Precision::kDouble : MlpNetwork::Precision::kFloat);
  } catch (const InvalidArgument& e) {
    throw ConfigError("policy file '" + path + "': " + e.what());
  }
}

namespace {

PolicyMetadata metadataOf(const std::string& text, const std::string& source, bool is_file) {
  YAML::Node meta;
  try {
    meta = is_file ? YAML::LoadFile(text) : YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError("policy file '" + source + "' is not valid YAML: " + e.what());
  }
  if (!meta.IsMap() || !meta["action_scale"]) {
    throw ConfigError("policy file '" + source +
                      "' has no action_scale (rad per unit of output); export it with train_sac (policy_mlp.yaml) "
                      "or add action_scale: <the env config's action_scale>");
  }
  PolicyMetadata m;
  readKey(meta, "action_scale", m.action_scale, source);
  requireAbove(m.action_scale, 0.0, kMaxActionScale, source, "action_scale", "rad per unit of policy output");
  std::string output = "tanh";
  if (meta["output"]) readKey(meta, "output", output, source);
  if (output == "squashed_gaussian") {
    m.stochastic = true;
  } else if (output != "tanh") {
    throw ConfigError("policy file '" + source + "': output '" + output +
                      "' is not one of tanh (the actions themselves, the default) | squashed_gaussian (mean and "
                      "log std before tanh, as a trainer publishes for actors that explore)");
  }
  return m;
}

}  // namespace

}  // namespace cassie_irl::control

namespace cassie_irl::control {

double loadActionScale(const std::string& path) { return metadataOf(path, path, true).action_scale; }
double parseActionScale(const std::string& text, const std::string& source) {
  return metadataOf(text, source, false).action_scale;
}
PolicyMetadata loadPolicyMetadata(const std::string& path) { return metadataOf(path, path, true); }
PolicyMetadata parsePolicyMetadata(const std::string& text, const std::string& source) {
  return metadataOf(text, source, false);
}

ImitationPolicyFile loadImitationPolicyFile(const std::string& path, int obs_dim, int act_dim) {
  ImitationPolicyFile p;
  p.network = loadPolicyNetwork(path);
  p.action_scale = loadActionScale(path);
  if (p.network->inputSize() != obs_dim || p.network->outputSize() != act_dim) {
    throw ConfigError("policy file '" + path + "' maps " + std::to_string(p.network->inputSize()) + " -> " +
                      std::to_string(p.network->outputSize()) + "; the reference-tracking MDP needs " +
                      std::to_string(obs_dim) + " -> " + std::to_string(act_dim));
  }
  return p;
}

}  // namespace cassie_irl::control
