#include "nn/networks.h"

#include <sstream>

#include "cassie_irl/common/files.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "cassie_irl/common/errors.h"

namespace cassie_irl::nn {

void validate(const MlpConfig& config) {
  if (config.activation != "relu" && config.activation != "tanh" && config.activation != "elu") {
    throw ConfigError("unknown activation '" + config.activation + "'; use relu, tanh or elu");
  }
  for (int h : config.hidden) {
    if (h < 1) throw ConfigError("hidden layer sizes must be >= 1, got " + std::to_string(h));
  }
}

MlpImpl::MlpImpl(int in, int out, const MlpConfig& config) : activation_(config.activation), in_(in), out_(out) {
  validate(config);
  int width = in;
  for (int h : config.hidden) {
    net_->push_back(torch::nn::Linear(width, h));
    if (config.activation == "relu")
      net_->push_back(torch::nn::ReLU());
    else if (config.activation == "tanh")
      net_->push_back(torch::nn::Tanh());
    else
      net_->push_back(torch::nn::ELU());
    width = h;
  }
  net_->push_back(torch::nn::Linear(width, out));
  register_module("net", net_);
}

torch::Tensor MlpImpl::forward(torch::Tensor x) { return net_->forward(x); }

std::vector<std::pair<torch::Tensor, torch::Tensor>> MlpImpl::linearLayers() const {
  std::vector<std::pair<torch::Tensor, torch::Tensor>> out;
  for (const auto& m : net_->children()) {
    if (auto lin = std::dynamic_pointer_cast<torch::nn::LinearImpl>(m)) out.emplace_back(lin->weight, lin->bias);
  }
  return out;
}

SquashedGaussianPolicyImpl::SquashedGaussianPolicyImpl(int obs_dim, int act_dim, const MlpConfig& config)
    : obs_dim_(obs_dim), act_dim_(act_dim) {
  trunk_ = register_module("trunk", Mlp(obs_dim, 2 * act_dim, config));
}

std::pair<torch::Tensor, torch::Tensor> SquashedGaussianPolicyImpl::forward(torch::Tensor obs) {
  const torch::Tensor out = trunk_->forward(obs);
  auto parts = out.chunk(2, -1);
  return {parts[0], torch::clamp(parts[1], -5.0, 2.0)};
}

namespace {
// log |d tanh(u)/du| = 2 (log 2 - u - softplus(-2u)), stable for large |u|
torch::Tensor tanhLogDet(const torch::Tensor& u) {
  return 2.0 * (std::log(2.0) - u - torch::nn::functional::softplus(-2.0 * u));
}
torch::Tensor gaussianLogProb(const torch::Tensor& u, const torch::Tensor& mean, const torch::Tensor& log_std) {
  const torch::Tensor z = (u - mean) * torch::exp(-log_std);
  return -0.5 * z.pow(2) - log_std - 0.5 * std::log(2.0 * M_PI);
}
}  // namespace

std::pair<torch::Tensor, torch::Tensor> SquashedGaussianPolicyImpl::sample(torch::Tensor obs) {
  auto [mean, log_std] = forward(obs);
  const torch::Tensor u = mean + torch::exp(log_std) * torch::randn_like(mean);
  const torch::Tensor logp = (gaussianLogProb(u, mean, log_std) - tanhLogDet(u)).sum(-1, true);
  return {torch::tanh(u), logp};
}

torch::Tensor SquashedGaussianPolicyImpl::logProb(torch::Tensor obs, torch::Tensor action) {
  auto [mean, log_std] = forward(obs);
  const torch::Tensor a = torch::clamp(action, -1.0 + 1e-6, 1.0 - 1e-6);
  const torch::Tensor u = torch::atanh(a);
  return (gaussianLogProb(u, mean, log_std) - tanhLogDet(u)).sum(-1, true);
}

std::vector<std::pair<torch::Tensor, torch::Tensor>> SquashedGaussianPolicyImpl::meanLayers() const {
  auto layers = trunk_->linearLayers();
  auto& last = layers.back();
  last = {last.first.slice(0, 0, act_dim_), last.second.slice(0, 0, act_dim_)};
  return layers;
}

torch::Tensor SquashedGaussianPolicyImpl::deterministic(torch::Tensor obs) { return torch::tanh(forward(obs).first); }

TwinQImpl::TwinQImpl(int obs_dim, int act_dim, const MlpConfig& config) {
  q1_ = register_module("q1", Mlp(obs_dim + act_dim, 1, config));
  q2_ = register_module("q2", Mlp(obs_dim + act_dim, 1, config));
}

std::pair<torch::Tensor, torch::Tensor> TwinQImpl::forward(torch::Tensor obs, torch::Tensor action) {
  const torch::Tensor x = torch::cat({obs, action}, -1);
  return {q1_->forward(x), q2_->forward(x)};
}

void polyakUpdate(torch::nn::Module& target, const torch::nn::Module& source, double tau) {
  torch::NoGradGuard no_grad;
  auto t = target.parameters();
  auto s = source.parameters();
  for (std::size_t i = 0; i < t.size(); ++i) t[i].mul_(1.0 - tau).add_(s[i], tau);
}

void hardUpdate(torch::nn::Module& target, const torch::nn::Module& source) { polyakUpdate(target, source, 1.0); }

bool allFinite(const torch::nn::Module& module) {
  for (const auto& p : module.parameters()) {
    if (!torch::isfinite(p).all().item<bool>()) return false;
  }
  return true;
}

torch::Tensor parameterShape(const torch::nn::Module& module) {
  std::vector<int64_t> sizes;
  for (const torch::Tensor& p : module.parameters()) {
    sizes.push_back(p.dim());
    for (int64_t d : p.sizes()) sizes.push_back(d);
  }
  return torch::tensor(sizes);
}

void exportMlpYaml(const std::string& path, const std::vector<std::pair<torch::Tensor, torch::Tensor>>& layers,
                   const std::string& hidden_activation, const std::string& output_activation,
                   const std::vector<std::pair<std::string, std::string>>& metadata) {
  if (hidden_activation != "relu" && hidden_activation != "tanh") {
    throw ConfigError("cannot export '" + hidden_activation + "' hidden layers to cassie_irl_mlp_v1 (relu | tanh)");
  }
  std::ostringstream y;
  y.precision(9);
  y << "format: cassie_irl_mlp_v1\n";
  for (const auto& [k, v] : metadata) y << k << ": " << v << "\n";
  y << "layers:\n";
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const torch::Tensor w = layers[l].first.detach().to(torch::kCPU).to(torch::kFloat).contiguous();
    const torch::Tensor b = layers[l].second.detach().to(torch::kCPU).to(torch::kFloat).contiguous();
    y << "  - activation: " << (l + 1 == layers.size() ? output_activation : hidden_activation) << "\n    bias: [";
    const float* bp = b.data_ptr<float>();
    for (long i = 0; i < b.size(0); ++i) y << (i ? ", " : "") << bp[i];
    y << "]\n    weights:\n";
    const float* wp = w.data_ptr<float>();
    for (long r = 0; r < w.size(0); ++r) {
      y << "      - [";
      for (long c = 0; c < w.size(1); ++c) y << (c ? ", " : "") << wp[r * w.size(1) + c];
      y << "]\n";
    }
  }
  writeFileAtomic(path, y.str());
}

void saveArchive(torch::serialize::OutputArchive& archive, const std::string& path) {
  std::ostringstream bytes;
  try {
    archive.save_to(bytes);
  } catch (const std::exception& e) {
    throw IoError("cannot serialise '" + path + "': " + e.what());
  }
  writeFileAtomic(path, bytes.str());
}

}  // namespace cassie_irl::nn
