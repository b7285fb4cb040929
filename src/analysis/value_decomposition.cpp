#include "cassie_irl/analysis/value_decomposition.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <ostream>
#include <sstream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/files.h"
#include "value_decomposition_impl.h"

namespace cassie_irl::analysis {
namespace {

constexpr const char* kFormat = "cassie_irl_value_decomposition_v1";

// fills t (float) uniformly in [-bound, bound] from rng: the weights depend on the seed alone,
// not on LibTorch's global generator that other learners in the process also draw from
void fillUniform(torch::Tensor t, double bound, std::mt19937_64& rng) {
  std::uniform_real_distribution<float> u(static_cast<float>(-bound), static_cast<float>(bound));
  torch::NoGradGuard no_grad;
  torch::Tensor c = t.contiguous();
  float* p = c.data_ptr<float>();
  for (int64_t i = 0; i < c.numel(); ++i) p[i] = u(rng);
  t.copy_(c);
}

void initLinear(torch::nn::Linear& l, std::mt19937_64& rng) {
  const double bound = 1.0 / std::sqrt(static_cast<double>(l->weight.size(1)));
  fillUniform(l->weight, bound, rng);
  fillUniform(l->bias, bound, rng);
}

torch::Tensor activate(const torch::Tensor& x, const std::string& a) {
  if (a == "relu") return torch::relu(x);
  if (a == "tanh") return torch::tanh(x);
  return torch::elu(x);
}

torch::Tensor bytesToTensor(const std::string& s) {
  torch::Tensor t = torch::empty({static_cast<long>(s.size())}, torch::kUInt8);
  std::copy(s.begin(), s.end(), t.data_ptr<std::uint8_t>());
  return t;
}
std::string tensorToBytes(const torch::Tensor& t) {
  const torch::Tensor c = t.contiguous();
  const auto* p = c.data_ptr<std::uint8_t>();
  return std::string(p, p + c.numel());
}

std::vector<double> toVector(const torch::Tensor& t) {
  const torch::Tensor c = t.detach().to(torch::kFloat64).contiguous();
  return std::vector<double>(c.data_ptr<double>(), c.data_ptr<double>() + c.numel());
}

std::string describeLayout(const std::vector<FeatureGroup>& groups) {
  std::string s;
  int dim = 0;
  for (const FeatureGroup& g : groups) {
    s += (s.empty() ? "" : ", ") + g.name + "(" + std::to_string(g.dim) + ")";
    dim += g.dim;
  }
  return std::to_string(dim) + " inputs: " + s;
}

// groups as text, one per line: name, unit, components separated by commas (tab-separated)
std::string encodeGroups(const std::vector<FeatureGroup>& groups) {
  std::string s;
  for (const FeatureGroup& g : groups) {
    s += g.name + "\t" + g.unit + "\t";
    for (std::size_t c = 0; c < g.components.size(); ++c) s += (c ? "," : "") + g.components[c];
    s += "\n";
  }
  return s;
}
std::vector<FeatureGroup> decodeGroups(const std::string& text, const std::vector<int64_t>& dims) {
  std::vector<FeatureGroup> groups;
  std::istringstream in(text);
  std::string line;
  int offset = 0;
  for (std::size_t i = 0; i < dims.size(); ++i) {
    FeatureGroup g;
    if (!std::getline(in, line)) break;
    std::istringstream l(line);
    std::string comps;
    std::getline(l, g.name, '\t');
    std::getline(l, g.unit, '\t');
    std::getline(l, comps);
    std::istringstream c(comps);
    for (std::string part; std::getline(c, part, ',');) g.components.push_back(part);
    g.dim = static_cast<int>(dims[i]);
    g.offset = offset;
    offset += g.dim;
    groups.push_back(std::move(g));
  }
  return groups;
}

// the network shape a checkpoint must match: mixer, embed, hypernet width, utility widths
std::vector<int64_t> shapeOf(const ValueDecompositionConfig& c) {
  std::vector<int64_t> s = {c.mixer == MixerType::kQmix ? 0 : 1, c.embed, c.hypernet_hidden};
  s.insert(s.end(), c.utility_hidden.begin(), c.utility_hidden.end());
  return s;
}

// "utility/hypernet/mixing weights" activations, what a checkpoint must match besides the shape
std::string activationsOf(const ValueDecompositionConfig& c) {
  return c.utility_activation + "/" + c.hypernet_activation + "/" + c.mixing_weights;
}

std::string describeShape(const std::vector<int64_t>& s) {
  if (s.size() < 3) return "?";
  std::string r = std::string(s[0] == 0 ? "qmix" : "vdn") + " (embed " + std::to_string(s[1]) + ", hypernet " +
                  std::to_string(s[2]) + ", utility hidden [";
  for (std::size_t i = 3; i < s.size(); ++i) r += (i > 3 ? ", " : "") + std::to_string(s[i]);
  return r + "])";
}

std::vector<int64_t> toInts(const torch::Tensor& t) {
  const torch::Tensor c = t.to(torch::kInt64).contiguous();
  return std::vector<int64_t>(c.data_ptr<int64_t>(), c.data_ptr<int64_t>() + c.numel());
}

FitMetrics metrics(const torch::Tensor& prediction, const torch::Tensor& target) {
  const torch::Tensor p = prediction.to(torch::kFloat64), y = target.to(torch::kFloat64);
  const double sse = (p - y).pow(2).sum().item<double>();
  const double sst = (y - y.mean()).pow(2).sum().item<double>();
  FitMetrics m;
  m.rmse = std::sqrt(sse / std::max<int64_t>(1, y.numel()));
  // a constant target is fitted perfectly only by a zero error
  m.r2 = sst > 0.0 ? 1.0 - sse / sst : (sse == 0.0 ? 1.0 : 0.0);
  return m;
}

// the standardisation of a feature: a (near-)constant one is left unscaled, as dividing by its
// tiny spread would blow up any other value it takes later
double safeStd(double s) { return s > 1e-6 ? s : 1.0; }

}  // namespace

// ------------------------------------------------------------------ names and config

MixerType parseMixerType(const std::string& name) {
  if (name == "qmix") return MixerType::kQmix;
  if (name == "vdn") return MixerType::kVdn;
  throw ConfigError("unknown mixer '" + name + "'; use qmix (monotonic hypernetwork mixer) or vdn (sum)");
}

std::string toString(MixerType type) { return type == MixerType::kQmix ? "qmix" : "vdn"; }

void ValueDecompositionConfig::validate() const {
  if (utility_hidden.empty()) throw ConfigError("value decomposition: utility_hidden needs at least one layer width");
  for (int w : utility_hidden) {
    if (w < 1)
      throw ConfigError("value decomposition: utility_hidden widths must be >= 1 (got " + std::to_string(w) + ")");
  }
  for (const std::string* a : {&utility_activation, &hypernet_activation}) {
    if (*a != "elu" && *a != "relu" && *a != "tanh") {
      throw ConfigError("value decomposition: unknown activation '" + *a +
                        "' (utility_activation / "
                        "hypernet_activation); use elu, relu or tanh");
    }
  }
  if (mixing_weights != "abs" && mixing_weights != "softplus") {
    throw ConfigError("value decomposition: unknown mixing_weights '" + mixing_weights + "'; use abs or softplus");
  }
  if (embed < 1 || hypernet_hidden < 1) {
    throw ConfigError("value decomposition: embed and hypernet_hidden must be >= 1 (got " + std::to_string(embed) +
                      ", " + std::to_string(hypernet_hidden) + ")");
  }
}

// ------------------------------------------------------------------ grouped utilities

GroupedUtilitiesImpl::GroupedUtilitiesImpl(const std::vector<FeatureGroup>& groups, const std::vector<int>& hidden,
                                           const std::string& activation)
    : groups_(static_cast<int>(groups.size())), activation_(activation) {
  for (const FeatureGroup& g : groups) {
    group_dims_.push_back(g.dim);
    width_ = std::max(width_, g.dim);
  }
  std::vector<int64_t> index(groups_ * width_, 0);
  torch::Tensor mask = torch::zeros({1, groups_, width_});
  for (int g = 0; g < groups_; ++g) {
    for (int k = 0; k < groups[g].dim; ++k) {
      index[g * width_ + k] = groups[g].offset + k;
      mask[0][g][k] = 1.0f;
    }
  }
  index_ = torch::tensor(index, torch::kInt64);
  mask_ = mask;
  std::vector<int> widths = {width_};
  widths.insert(widths.end(), hidden.begin(), hidden.end());
  widths.push_back(1);
  for (std::size_t l = 0; l + 1 < widths.size(); ++l) {
    weights_.push_back(register_parameter("w" + std::to_string(l), torch::zeros({groups_, widths[l], widths[l + 1]})));
    biases_.push_back(register_parameter("b" + std::to_string(l), torch::zeros({groups_, 1, widths[l + 1]})));
  }
}

void GroupedUtilitiesImpl::initialise(std::mt19937_64& rng) {
  torch::NoGradGuard no_grad;
  for (std::size_t l = 0; l < weights_.size(); ++l) {
    for (int g = 0; g < groups_; ++g) {
      const int fan_in = l == 0 ? group_dims_[g] : static_cast<int>(weights_[l].size(1));
      const double bound = 1.0 / std::sqrt(static_cast<double>(fan_in));
      torch::Tensor w = weights_[l][g];
      fillUniform(w, bound, rng);
      if (l == 0) w.slice(0, group_dims_[g]).zero_();  // padding slots carry nothing
      fillUniform(biases_[l][g], bound, rng);
    }
  }
}

torch::Tensor GroupedUtilitiesImpl::forward(const torch::Tensor& x) {
  const int64_t n = x.size(0);
  // (N, G, d_max) -> (G, N, d_max): one batched product per layer over the groups
  torch::Tensor h = x.index_select(1, index_).view({n, groups_, width_}).mul(mask_).transpose(0, 1);
  for (std::size_t l = 0; l < weights_.size(); ++l) {
    h = torch::baddbmm(biases_[l], h, weights_[l]);
    if (l + 1 < weights_.size()) h = activate(h, activation_);
  }
  return h.squeeze(2).transpose(0, 1);  // (N, G)
}

// ------------------------------------------------------------------ mixer

MixerImpl::MixerImpl(int input_dim, int groups, const ValueDecompositionConfig& c)
    : type_(c.mixer),
      groups_(groups),
      embed_(c.embed),
      activation_(c.hypernet_activation),
      softplus_(c.mixing_weights == "softplus") {
  if (type_ == MixerType::kVdn) {
    vdn_bias_ = register_parameter("vdn_bias", torch::zeros({1}));
    return;
  }
  const int hh = c.hypernet_hidden;
  hyper_w1_a_ = register_module("hyper_w1_a", torch::nn::Linear(input_dim, hh));
  hyper_w1_b_ = register_module("hyper_w1_b", torch::nn::Linear(hh, groups * embed_));
  hyper_w2_a_ = register_module("hyper_w2_a", torch::nn::Linear(input_dim, hh));
  hyper_w2_b_ = register_module("hyper_w2_b", torch::nn::Linear(hh, embed_));
  hyper_b1_ = register_module("hyper_b1", torch::nn::Linear(input_dim, embed_));
  value_a_ = register_module("value_a", torch::nn::Linear(input_dim, embed_));
  value_b_ = register_module("value_b", torch::nn::Linear(embed_, 1));
}

void MixerImpl::initialise(std::mt19937_64& rng) {
  if (type_ == MixerType::kVdn) return;
  for (torch::nn::Linear* l :
       {&hyper_w1_a_, &hyper_w1_b_, &hyper_w2_a_, &hyper_w2_b_, &hyper_b1_, &value_a_, &value_b_}) {
    initLinear(*l, rng);
  }
}

torch::Tensor MixerImpl::forward(const torch::Tensor& u, const torch::Tensor& x) {
  if (type_ == MixerType::kVdn) return u.sum(1) + vdn_bias_;
  const int64_t n = u.size(0);
  // abs() keeps every mixing weight >= 0, so the output is monotonic in each utility
  auto nonNegative = [this](const torch::Tensor& h) { return softplus_ ? torch::softplus(h) : torch::abs(h); };
  const torch::Tensor w1 = nonNegative(hyper_w1_b_(activate(hyper_w1_a_(x), activation_))).view({n, groups_, embed_});
  const torch::Tensor b1 = hyper_b1_(x);
  const torch::Tensor hidden = torch::elu(torch::bmm(u.unsqueeze(1), w1).squeeze(1) + b1);
  const torch::Tensor w2 = nonNegative(hyper_w2_b_(activate(hyper_w2_a_(x), activation_)));
  const torch::Tensor v = value_b_(activate(value_a_(x), activation_)).squeeze(1);
  return (hidden * w2).sum(1) + v;
}

// ------------------------------------------------------------------ the model

ValueDecomposition::Impl::NetImpl::NetImpl(const std::vector<FeatureGroup>& groups, int input_dim,
                                           const ValueDecompositionConfig& c) {
  utilities = register_module("utilities", GroupedUtilities(groups, c.utility_hidden, c.utility_activation));
  mixer = register_module("mixer", Mixer(input_dim, static_cast<int>(groups.size()), c));
  x_mean = register_buffer("x_mean", torch::zeros({input_dim}));
  x_std = register_buffer("x_std", torch::ones({input_dim}));
  y_mean = register_buffer("y_mean", torch::zeros({1}));
  y_std = register_buffer("y_std", torch::ones({1}));
}

ValueDecomposition::Impl::Impl(const std::vector<FeatureGroup>& g, const ValueDecompositionConfig& c)
    : groups(g), config(c) {
  config.validate();
  if (groups.empty()) throw ConfigError("value decomposition: no feature groups given; pass FeatureSet::groups()");
  for (const FeatureGroup& fg : groups) {
    if (fg.dim < 1 || fg.offset != input_dim) {
      throw ConfigError("value decomposition: feature group '" + fg.name + "' (offset " + std::to_string(fg.offset) +
                        ", dim " + std::to_string(fg.dim) + ") does not follow the previous group at " +
                        std::to_string(input_dim) +
                        "; groups must tile the feature vector in order, as "
                        "FeatureSet::groups() does");
    }
    input_dim += fg.dim;
  }
  net = std::make_shared<NetImpl>(groups, input_dim, config);
  std::mt19937_64 rng(config.seed);
  net->utilities->initialise(rng);
  net->mixer->initialise(rng);
}

torch::Tensor ValueDecomposition::Impl::standardise(const torch::Tensor& x_raw) const {
  return (x_raw - net->x_mean) / net->x_std;
}

torch::Tensor ValueDecomposition::Impl::forward(const torch::Tensor& x_raw) const {
  const torch::Tensor xs = standardise(x_raw);
  return net->y_mean + net->y_std * net->mixer->forward(net->utilities->forward(xs), xs);
}

torch::Tensor ValueDecomposition::Impl::featureTensor(const std::vector<double>& features, const char* what) const {
  if (features.empty() || features.size() % input_dim != 0) {
    throw InvalidArgument(std::string(what) + ": the feature vector has " + std::to_string(features.size()) +
                          " values, not a positive multiple of the model's " + std::to_string(input_dim) + " inputs (" +
                          describeLayout(groups) + "); compute features with the FeatureSet the model was built for");
  }
  for (double v : features) {
    if (!std::isfinite(v)) throw InvalidArgument(std::string(what) + ": the features hold a non-finite value");
  }
  const int64_t n = static_cast<int64_t>(features.size()) / input_dim;
  return torch::tensor(features, torch::kFloat64).view({n, input_dim}).to(torch::kFloat32);
}

ValueDecomposition::ValueDecomposition(const std::vector<FeatureGroup>& groups, const ValueDecompositionConfig& config)
    : impl_(std::make_unique<Impl>(groups, config)) {}
ValueDecomposition::~ValueDecomposition() = default;
ValueDecomposition::ValueDecomposition(ValueDecomposition&&) noexcept = default;
ValueDecomposition& ValueDecomposition::operator=(ValueDecomposition&&) noexcept = default;

int ValueDecomposition::inputDim() const { return impl_->input_dim; }
int ValueDecomposition::numGroups() const { return static_cast<int>(impl_->groups.size()); }
const std::vector<FeatureGroup>& ValueDecomposition::groups() const { return impl_->groups; }
const ValueDecompositionConfig& ValueDecomposition::config() const { return impl_->config; }
std::vector<double> ValueDecomposition::featureMean() const { return toVector(impl_->net->x_mean); }

FitReport ValueDecomposition::fit(const std::vector<double>& features, const std::vector<double>& targets,
                                  const FitConfig& config) {
  const auto t0 = std::chrono::steady_clock::now();
  Impl& s = *impl_;
  const torch::Tensor x = s.featureTensor(features, "ValueDecomposition::fit");
  const int64_t n = x.size(0);
  if (static_cast<int64_t>(targets.size()) != n) {
    throw InvalidArgument("ValueDecomposition::fit: " + std::to_string(n) + " feature rows but " +
                          std::to_string(targets.size()) + " targets; give one reward per sample");
  }
  for (double v : targets) {
    if (!std::isfinite(v)) throw InvalidArgument("ValueDecomposition::fit: the targets hold a non-finite reward");
  }
  if (n < 10) throw InvalidArgument("ValueDecomposition::fit: " + std::to_string(n) + " samples; give at least 10");
  if (!(config.holdout > 0.0 && config.holdout < 1.0) || config.batch < 1 || config.epochs < 0 || !(config.lr > 0.0)) {
    throw InvalidArgument("ValueDecomposition::fit: needs 0 < holdout < 1, batch >= 1, epochs >= 0 and lr > 0");
  }
  if (config.torch_threads > 0) torch::set_num_threads(config.torch_threads);
  const torch::Tensor y = torch::tensor(targets, torch::kFloat64).to(torch::kFloat32);

  // shuffled split: the held-out samples never touch the standardisation or the weights
  std::mt19937_64 rng(config.seed);
  std::vector<int64_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  const int64_t n_hold = std::clamp<int64_t>(std::llround(config.holdout * n), 1, n - 1);
  const torch::Tensor hold_idx = torch::tensor(std::vector<int64_t>(order.begin(), order.begin() + n_hold));
  std::vector<int64_t> train(order.begin() + n_hold, order.end());
  const torch::Tensor train_idx = torch::tensor(train);
  const torch::Tensor x_train = x.index_select(0, train_idx), y_train = y.index_select(0, train_idx);
  {
    torch::NoGradGuard no_grad;
    const torch::Tensor xd = x_train.to(torch::kFloat64), yd = y_train.to(torch::kFloat64);
    const torch::Tensor mean = xd.mean(0);
    torch::Tensor std = xd.std(0, false);
    std::vector<double> sd = toVector(std);
    for (double& v : sd) v = safeStd(v);
    s.net->x_mean.copy_(mean);
    s.net->x_std.copy_(torch::tensor(sd));
    s.net->y_mean.fill_(yd.mean().item<double>());
    s.net->y_std.fill_(safeStd(yd.std(0, false).item<double>()));
  }
  const torch::Tensor xs_train = s.standardise(x_train).detach();
  const torch::Tensor ys_train = ((y_train - s.net->y_mean) / s.net->y_std).detach();

  torch::optim::Adam opt(s.net->parameters(), torch::optim::AdamOptions(config.lr));
  const int64_t n_train = static_cast<int64_t>(train.size());
  std::vector<int64_t> perm(n_train);
  std::iota(perm.begin(), perm.end(), 0);
  for (int epoch = 0; epoch < config.epochs; ++epoch) {
    std::shuffle(perm.begin(), perm.end(), rng);
    double loss_sum = 0.0;
    int batches = 0;
    for (int64_t b = 0; b < n_train; b += config.batch) {
      const int64_t e = std::min<int64_t>(n_train, b + config.batch);
      const torch::Tensor idx = torch::tensor(std::vector<int64_t>(perm.begin() + b, perm.begin() + e));
      const torch::Tensor xb = xs_train.index_select(0, idx), yb = ys_train.index_select(0, idx);
      const torch::Tensor pred = s.net->mixer->forward(s.net->utilities->forward(xb), xb);
      const torch::Tensor loss = torch::mse_loss(pred, yb);
      opt.zero_grad();
      loss.backward();
      opt.step();
      loss_sum += loss.item<double>();
      ++batches;
    }
    if (config.log && config.log_every > 0 && ((epoch + 1) % config.log_every == 0 || epoch + 1 == config.epochs)) {
      *config.log << "value decomposition: epoch " << epoch + 1 << "/" << config.epochs << ", train MSE (standardised) "
                  << loss_sum / std::max(1, batches) << "\n";
    }
  }

  FitReport r;
  r.train_samples = static_cast<int>(n_train);
  r.holdout_samples = static_cast<int>(n_hold);
  r.epochs = config.epochs;
  {
    torch::NoGradGuard no_grad;
    r.train = metrics(s.forward(x_train), y_train);
    r.holdout = metrics(s.forward(x.index_select(0, hold_idx)), y.index_select(0, hold_idx));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

FitMetrics ValueDecomposition::score(const std::vector<double>& features, const std::vector<double>& targets) const {
  const torch::Tensor x = impl_->featureTensor(features, "ValueDecomposition::score");
  if (static_cast<int64_t>(targets.size()) != x.size(0)) {
    throw InvalidArgument("ValueDecomposition::score: " + std::to_string(x.size(0)) + " feature rows but " +
                          std::to_string(targets.size()) + " targets");
  }
  torch::NoGradGuard no_grad;
  return metrics(impl_->forward(x), torch::tensor(targets, torch::kFloat64));
}

std::vector<double> ValueDecomposition::evaluate(const std::vector<double>& features) const {
  const torch::Tensor x = impl_->featureTensor(features, "ValueDecomposition::evaluate");
  torch::NoGradGuard no_grad;
  return toVector(impl_->forward(x));
}

double ValueDecomposition::evaluateOne(const std::vector<double>& x) const {
  if (static_cast<int>(x.size()) != inputDim()) {
    throw InvalidArgument("ValueDecomposition::evaluateOne: " + std::to_string(x.size()) +
                          " features, the model takes " + std::to_string(inputDim()) + " (" +
                          describeLayout(impl_->groups) + ")");
  }
  return evaluate(x)[0];
}

std::vector<double> ValueDecomposition::mix(const std::vector<double>& utilities, const std::vector<double>& features,
                                            std::vector<double>* gradient) const {
  const Impl& s = *impl_;
  const torch::Tensor x = s.featureTensor(features, "ValueDecomposition::mix");
  const int64_t n = x.size(0), g = numGroups();
  if (static_cast<int64_t>(utilities.size()) != n * g) {
    throw InvalidArgument("ValueDecomposition::mix: " + std::to_string(utilities.size()) + " utilities for " +
                          std::to_string(n) + " samples of " + std::to_string(g) + " groups; give n x G values");
  }
  // utilities are in reward units (as decompose() reports them): u = utility / y_std
  torch::Tensor u = (torch::tensor(utilities, torch::kFloat64).view({n, g}).to(torch::kFloat32) / s.net->y_std)
                        .detach()
                        .set_requires_grad(gradient != nullptr);
  const torch::Tensor xs = s.standardise(x).detach();
  const torch::Tensor out = s.net->y_mean + s.net->y_std * s.net->mixer->forward(u, xs);
  if (gradient) {
    const torch::Tensor du = torch::autograd::grad({out.sum()}, {u})[0];
    // d out / d utility = (d out / d u) / y_std
    *gradient = toVector(du / s.net->y_std);
  }
  return toVector(out);
}

Decomposition ValueDecomposition::decompose(const std::vector<double>& features) const {
  const Impl& s = *impl_;
  const torch::Tensor xs = s.standardise(s.featureTensor(features, "ValueDecomposition::decompose")).detach();
  torch::Tensor u;
  {
    torch::NoGradGuard no_grad;
    u = s.net->utilities->forward(xs);
  }
  u.set_requires_grad(true);
  const torch::Tensor out = s.net->y_mean + s.net->y_std * s.net->mixer->forward(u, xs);
  const torch::Tensor du = torch::autograd::grad({out.sum()}, {u})[0];
  Decomposition d;
  d.utilities = toVector(u * s.net->y_std);
  d.mixer_weights = toVector(du / s.net->y_std);
  d.output = toVector(out);
  return d;
}

// ------------------------------------------------------------------ files

void ValueDecomposition::save(const std::string& path) const {
  const Impl& s = *impl_;
  torch::serialize::OutputArchive ar;
  ar.write("format", bytesToTensor(kFormat));
  std::vector<int64_t> dims;
  for (const FeatureGroup& g : s.groups) dims.push_back(g.dim);
  ar.write("layout", torch::tensor(dims));
  ar.write("groups", bytesToTensor(encodeGroups(s.groups)));
  ar.write("shape", torch::tensor(shapeOf(s.config)));
  ar.write("activation", bytesToTensor(activationsOf(s.config)));
  torch::serialize::OutputArchive net;
  s.net->save(net);
  ar.write("net", net);
  std::ostringstream bytes;  // in memory first: a full disk then fails in writeFileAtomic, with the path
  ar.save_to(bytes);
  writeFileAtomic(path, bytes.str());
}

namespace {

struct StoredModel {
  std::vector<int64_t> layout, shape;
  std::string groups, activation;
};

StoredModel readHeader(torch::serialize::InputArchive& ar, const std::string& path) {
  try {
    ar.load_from(path);
  } catch (const std::exception&) {
    throw ConfigError("cannot read value-decomposition model '" + path +
                      "': missing, truncated or not a LibTorch archive; write one with ValueDecomposition::save");
  }
  StoredModel m;
  try {
    torch::Tensor format, layout, groups, shape, activation;
    ar.read("format", format);
    if (tensorToBytes(format) != kFormat) throw std::runtime_error("format");
    ar.read("layout", layout);
    ar.read("groups", groups);
    ar.read("shape", shape);
    ar.read("activation", activation);
    m.layout = toInts(layout);
    m.shape = toInts(shape);
    m.groups = tensorToBytes(groups);
    m.activation = tensorToBytes(activation);
  } catch (const std::exception&) {
    throw ConfigError("'" + path + "' is a LibTorch archive but not a cassie_irl value-decomposition model (" +
                      kFormat + "); write one with ValueDecomposition::save");
  }
  if (m.shape.size() < 4) throw ConfigError("value-decomposition model '" + path + "' has a corrupt shape record");
  return m;
}

}  // namespace

void ValueDecomposition::load(const std::string& path) {
  Impl& s = *impl_;
  torch::serialize::InputArchive ar;
  const StoredModel m = readHeader(ar, path);
  const std::vector<FeatureGroup> stored = decodeGroups(m.groups, m.layout);
  std::vector<int64_t> dims;
  for (const FeatureGroup& g : s.groups) dims.push_back(g.dim);
  if (m.layout != dims) {
    throw ConfigError("value-decomposition model '" + path + "' was fitted on " + describeLayout(stored) +
                      ", but this model takes " + describeLayout(s.groups) +
                      "; build the FeatureSet with the groups the model was fitted on, or refit it");
  }
  if (m.shape != shapeOf(s.config) || m.activation != activationsOf(s.config)) {
    throw ConfigError("value-decomposition model '" + path + "' holds networks of shape " + describeShape(m.shape) +
                      " with " + m.activation + " (utility/hypernet/mixing weights) activations, this model is " +
                      describeShape(shapeOf(s.config)) + " with " + activationsOf(s.config) +
                      "; load it with the config it was fitted with (or use ValueDecomposition::fromFile)");
  }
  try {
    torch::serialize::InputArchive net;
    ar.read("net", net);
    s.net->load(net);
  } catch (const std::exception& e) {
    throw ConfigError("value-decomposition model '" + path +
                      "' has corrupt or missing weights: " + std::string(e.what()).substr(0, 200));
  }
}

ValueDecomposition ValueDecomposition::fromFile(const std::string& path) {
  torch::serialize::InputArchive ar;
  const StoredModel m = readHeader(ar, path);
  ValueDecompositionConfig c;
  c.mixer = m.shape[0] == 0 ? MixerType::kQmix : MixerType::kVdn;
  c.embed = static_cast<int>(m.shape[1]);
  c.hypernet_hidden = static_cast<int>(m.shape[2]);
  c.utility_hidden.assign(m.shape.begin() + 3, m.shape.end());
  std::vector<std::string> parts;
  std::istringstream acts(m.activation);
  for (std::string part; std::getline(acts, part, '/');) parts.push_back(part);
  if (parts.size() != 3) throw ConfigError("value-decomposition model '" + path + "' has a corrupt activation record");
  c.utility_activation = parts[0];
  c.hypernet_activation = parts[1];
  c.mixing_weights = parts[2];
  const std::vector<FeatureGroup> groups = decodeGroups(m.groups, m.layout);
  if (groups.size() != m.layout.size()) {
    throw ConfigError("value-decomposition model '" + path + "' has a corrupt group record");
  }
  ValueDecomposition model(groups, c);
  model.load(path);
  return model;
}

}  // namespace cassie_irl::analysis
