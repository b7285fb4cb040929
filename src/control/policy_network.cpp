#include "cassie_irl/control/policy_network.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/yaml_config.h"
#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl::control {

MlpNetwork::MlpNetwork(std::vector<Layer> layers, Eigen::VectorXd input_mean,
                       Eigen::VectorXd input_std)
    : layers_(std::move(layers)), input_mean_(std::move(input_mean)),
      input_std_(std::move(input_std)) {
  if (layers_.empty()) throw InvalidArgument("an MLP needs at least one layer");
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    const Layer& l = layers_[i];
    if (l.bias.size() != l.weights.rows()) {
      throw InvalidArgument("layer " + std::to_string(i) + ": bias has " +
                            std::to_string(l.bias.size()) + " entries, weights have " +
                            std::to_string(l.weights.rows()) + " rows");
    }
    if (i > 0 && l.weights.cols() != layers_[i - 1].weights.rows()) {
      throw InvalidArgument("layer " + std::to_string(i) + " takes " +
                            std::to_string(l.weights.cols()) + " inputs but layer " +
                            std::to_string(i - 1) + " gives " +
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
}

int MlpNetwork::inputSize() const { return static_cast<int>(layers_.front().weights.cols()); }
int MlpNetwork::outputSize() const { return static_cast<int>(layers_.back().weights.rows()); }

void MlpNetwork::evaluate(const Eigen::VectorXd& in, Eigen::VectorXd& out) const noexcept {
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
      case Activation::kTanh: y = y.array().tanh().matrix(); break;
      case Activation::kRelu: y = y.cwiseMax(0.0); break;
      case Activation::kLinear: break;
    }
    x = &y;
  }
  out = *x;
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
      throw ConfigError("policy file '" + file + "': " + what + "[" + std::to_string(i) +
                        "] is not a number");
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
const std::vector<std::string> kReadTopKeys = {"format", "layers",  "input_mean", "input_std", "action_scale",
                                               "kind",   "input",   "obs_dim",    "act_dim",   "version",
                                               "observation"};

std::unique_ptr<PolicyNetwork> loadPolicyNetwork(const std::string& path) {
  if (!std::filesystem::exists(path)) {
    throw ConfigError("policy file '" + path +
                      "' does not exist; set the policy node's ~policy_file parameter to a "
                      "cassie_irl_mlp_v1 YAML file (see config/policies/; " + sim::pathLookupRule() + ")");
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError("policy file '" + path + "' is not valid YAML: " + e.what());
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
    return std::make_unique<MlpNetwork>(std::move(layers), std::move(mean), std::move(stddev));
  } catch (const InvalidArgument& e) {
    throw ConfigError("policy file '" + path + "': " + e.what());
  }
}

namespace {

double actionScaleOf(const std::string& text, const std::string& source, bool is_file) {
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
  double scale = 0.0;
  readKey(meta, "action_scale", scale, source);
  requireAbove(scale, 0.0, kMaxActionScale, source, "action_scale", "rad per unit of policy output");
  return scale;
}

}  // namespace

}  // namespace cassie_irl::control

namespace cassie_irl::control {

double loadActionScale(const std::string& path) { return actionScaleOf(path, path, true); }
double parseActionScale(const std::string& text, const std::string& source) {
  return actionScaleOf(text, source, false);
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
