#include "cassie_irl/rl/sac.h"

#include <ATen/CPUGeneratorImpl.h>
#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/yaml_config.h"
#include "nn/networks.h"
#include "rl/sac_fused.h"
#include "rl/sac_hooks.h"

namespace cassie_irl::rl {
namespace {

nn::MlpConfig mlp(const NetworkSizes& s) { return nn::MlpConfig{s.hidden, s.activation}; }

torch::Tensor rows(const ReplayBuffer& b, const std::vector<long>& idx, int width,
                   const float* (ReplayBuffer::*row)(long) const) {
  torch::Tensor t = torch::empty({static_cast<long>(idx.size()), width});
  float* out = t.data_ptr<float>();
  for (std::size_t i = 0; i < idx.size(); ++i) std::copy_n((b.*row)(idx[i]), width, out + i * width);
  return t;
}

// the hidden widths of policy then critic: what a checkpoint must match to be loaded
std::vector<int64_t> hiddenShape(const SacConfig& c) {
  std::vector<int64_t> shape(c.policy.hidden.begin(), c.policy.hidden.end());
  shape.insert(shape.end(), c.critic.hidden.begin(), c.critic.hidden.end());
  return shape;
}

torch::Tensor bytesToTensor(const std::string& s) {
  torch::Tensor t = torch::empty({static_cast<long>(s.size())}, torch::kUInt8);
  std::copy(s.begin(), s.end(), t.data_ptr<std::uint8_t>());
  return t;
}
std::string tensorToBytes(const torch::Tensor& t) {
  const auto* p = t.data_ptr<std::uint8_t>();
  return std::string(p, p + t.numel());
}

}  // namespace

struct Sac::Impl {
  Impl(int obs_dim, int act_dim, const SacConfig& c)
      : config(c),
        obs_dim(obs_dim),
        act_dim(act_dim),
        device(c.device == "cuda" && torch::cuda::is_available() ? torch::kCUDA : torch::kCPU),
        policy(obs_dim, act_dim, mlp(c.policy)),
        critic(obs_dim, act_dim, mlp(c.critic)),
        target(obs_dim, act_dim, mlp(c.critic)),
        log_alpha(torch::full({1}, std::log(c.init_alpha)).set_requires_grad(true)),
        policy_opt(policy->parameters(), torch::optim::AdamOptions(c.lr_policy)),
        critic_opt(critic->parameters(), torch::optim::AdamOptions(c.lr_critic)),
        alpha_opt(std::vector<torch::Tensor>{log_alpha}, torch::optim::AdamOptions(c.lr_alpha)),
        rng(c.seed) {
    if (c.device == "cuda" && device != torch::kCUDA) {
      throw ConfigError("device: cuda was asked for but this LibTorch build has no CUDA; use device: cpu");
    }
    nn::hardUpdate(*target, *critic);
    for (auto& p : target->parameters()) p.set_requires_grad(false);
    policy->to(device), critic->to(device), target->to(device);
    if (c.update != "fused" && c.update != "autograd") {
      throw ConfigError("sac.update '" + c.update + "' is unknown; use fused or autograd");
    }
    fused = c.update == "fused" && device == torch::kCPU;
    if (fused) bindFused();
  }

  // the fused update's views of the modules' layers, checked against the modules' parameter order
  // (the optimisers' and the checkpoints')
  void bindFused() {
    const fused::Activation act = fused::activationOf(config.policy.activation);
    pol = {policy->trunkLayers(), act};
    for (int i = 0; i < 2; ++i) {
      q[i] = {critic->layers(i), fused::activationOf(config.critic.activation)};
      tq[i] = {target->layers(i), q[i].activation};
    }
    auto same = [](const std::vector<torch::Tensor>& a, const std::vector<torch::Tensor>& b) {
      if (a.size() != b.size()) return false;
      for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].unsafeGetTensorImpl() != b[i].unsafeGetTensorImpl() || !a[i].is_contiguous() ||
            a[i].scalar_type() != torch::kFloat) {
          return false;
        }
      }
      return true;
    };
    std::vector<torch::Tensor> qs = fused::parameters(q[0]), q2 = fused::parameters(q[1]);
    qs.insert(qs.end(), q2.begin(), q2.end());
    if (!same(fused::parameters(pol), policy->parameters()) || !same(qs, critic->parameters())) {
      throw std::logic_error("the fused SAC update's layers do not match the modules' parameters");
    }
  }

  SacConfig config;
  int obs_dim, act_dim;
  torch::Device device;
  nn::SquashedGaussianPolicy policy;
  nn::TwinQ critic, target;
  torch::Tensor log_alpha;
  torch::optim::Adam policy_opt, critic_opt, alpha_opt;
  std::mt19937_64 rng;
  long updates = 0;
  nn::SquashedGaussianPolicy actor{nullptr};     // the acting copy (enableActorCopy)
  nn::SquashedGaussianPolicy previous{nullptr};  // pi_k of the mirror-descent term (UpdateHooks::mirror_eta)
  std::mutex actor_mutex;
  bool fused = false;           // SacConfig::update "fused" on the CPU
  fused::Mlp pol, q[2], tq[2];  // the fused update's views of policy, critics and targets
};

Sac::Sac(int obs_dim, int act_dim, const SacConfig& config) {
  torch::manual_seed(config.seed);
  at::set_num_threads(config.torch_threads);
  impl_ = std::make_unique<Impl>(obs_dim, act_dim, config);
}

Sac::~Sac() = default;
long Sac::updates() const { return impl_->updates; }
int Sac::obsDim() const { return impl_->obs_dim; }
int Sac::actDim() const { return impl_->act_dim; }

void Sac::enableActorCopy() {
  Impl& s = *impl_;
  std::lock_guard<std::mutex> lock(s.actor_mutex);
  s.actor = nn::SquashedGaussianPolicy(s.obs_dim, s.act_dim, mlp(s.config.policy));
  s.actor->to(s.device);
  nn::hardUpdate(*s.actor, *s.policy);
}

void Sac::syncActor() {
  Impl& s = *impl_;
  std::lock_guard<std::mutex> lock(s.actor_mutex);
  if (!s.actor.is_empty()) nn::hardUpdate(*s.actor, *s.policy);
}

void Sac::act(const double* obs, int n, double* actions, bool deterministic) {
  Impl& s = *impl_;
  torch::NoGradGuard no_grad;
  std::unique_lock<std::mutex> lock(s.actor_mutex, std::defer_lock);
  const bool copy = !s.actor.is_empty();
  if (copy) lock.lock();
  nn::SquashedGaussianPolicy& policy = copy ? s.actor : s.policy;
  torch::Tensor o = torch::empty({n, s.obs_dim});
  float* p = o.data_ptr<float>();
  for (long i = 0; i < static_cast<long>(n) * s.obs_dim; ++i) p[i] = static_cast<float>(obs[i]);
  o = o.to(s.device);
  torch::Tensor a = deterministic ? policy->deterministic(o) : policy->sample(o).first;
  a = a.to(torch::kCPU).contiguous();
  const float* q = a.data_ptr<float>();
  for (long i = 0; i < static_cast<long>(n) * s.act_dim; ++i) actions[i] = q[i];
}

torch::Tensor tdTarget(const torch::Tensor& reward, const torch::Tensor& next_value, const torch::Tensor& terminated,
                       bool average_reward, double gamma, double rho) {
  const torch::Tensor bootstrap = (1.0 - terminated) * next_value;
  return average_reward ? reward - rho + bootstrap : reward + gamma * bootstrap;
}

bool hooksHealthy(const UpdateHooks* hooks) { return !hooks || !hooks->healthy || hooks->healthy(); }

torch::Tensor gaussianKl(const torch::Tensor& mean1, const torch::Tensor& log_std1, const torch::Tensor& mean2,
                         const torch::Tensor& log_std2) {
  const torch::Tensor var1 = torch::exp(2 * log_std1), var2 = torch::exp(2 * log_std2);
  return (log_std2 - log_std1 + (var1 + (mean1 - mean2).pow(2)) / (2 * var2) - 0.5).sum(-1, true);
}

// pi_k of the mirror-descent term: a frozen copy of the policy, refreshed every mirror_period updates
nn::SquashedGaussianPolicy& previousPolicy(Sac::Impl& s, const UpdateHooks& hooks) {
  if (s.previous.is_empty() || s.updates % std::max(1, hooks.mirror_period) == 0) {
    if (s.previous.is_empty()) {
      s.previous = nn::SquashedGaussianPolicy(s.obs_dim, s.act_dim, mlp(s.config.policy));
      s.previous->to(s.device);
    }
    nn::hardUpdate(*s.previous, *s.policy);
  }
  return s.previous;
}

namespace {

constexpr float kLogStdMin = -5.0f, kLogStdMax = 2.0f;  // SquashedGaussianPolicy's clamp

// the batch's elementwise work below as Eigen array expressions: one vectorised pass each (the
// scalar loops spent most of their time in libm's tanhf, log1pf and expf)
using Array = Eigen::Array<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using ConstHalf = Eigen::Map<const Array, 0, Eigen::OuterStride<>>;  // means or raw log-stds of a trunk output
using Half = Eigen::Map<Array, 0, Eigen::OuterStride<>>;
using ConstBlock = Eigen::Map<const Array>;

ConstHalf means(const torch::Tensor& out, int act_dim) {
  return {out.data_ptr<float>(), out.size(0), act_dim, Eigen::OuterStride<>(2 * act_dim)};
}
ConstHalf rawLogStds(const torch::Tensor& out, int act_dim) {
  return {out.data_ptr<float>() + act_dim, out.size(0), act_dim, Eigen::OuterStride<>(2 * act_dim)};
}
ConstBlock block(const torch::Tensor& t) { return {t.data_ptr<float>(), t.size(0), t.size(1)}; }
// the clamp of the log-stds, vectorised (Eigen 3.4's select() is not), with a NaN kept as
// torch's clamp keeps it
Array clampLogStd(const ConstHalf& raw) {
  Array l = raw.max(kLogStdMin).min(kLogStdMax);
  for (long i = 0; i < raw.rows(); ++i)
    for (long j = 0; j < raw.cols(); ++j)
      if (std::isnan(raw(i, j))) l(i, j) = raw(i, j);
  return l;
}
// softplus(x) = max(x, 0) + log1p(exp(-|x|)): above torch's threshold (20) that is x in float
template <class X>
auto softplus(const X& x) {
  return x.max(0.0f) + (-x.abs()).exp().log1p();
}

// a reparameterised sample of SquashedGaussianPolicy from its trunk's output (batch x 2 act: the
// means, then the raw log-stds): the same normal draws, in the same order, as its sample()
struct SquashedSample {
  torch::Tensor a, logp, eps;  // batch x act, batch x 1, batch x act
};

SquashedSample sampleSquashed(const torch::Tensor& out, int act_dim) {
  const long batch = out.size(0);
  SquashedSample r{torch::empty({batch, act_dim}), torch::empty({batch, 1}), torch::randn({batch, act_dim})};
  const float log2 = static_cast<float>(std::log(2.0)), half_log_2pi = static_cast<float>(0.5 * std::log(2.0 * M_PI));
  const Array m = means(out, act_dim), l = clampLogStd(rawLogStds(out, act_dim));
  const Array u = m + l.exp() * block(r.eps);
  const Array z = (u - m) * (-l).exp();
  const Array gauss = -0.5f * z.square() - l - half_log_2pi;
  const Array log_det = 2.0f * (log2 - u - softplus((-2.0f * u).eval()));
  Eigen::Map<Eigen::ArrayXf>(r.logp.data_ptr<float>(), batch) = (gauss - log_det).rowwise().sum();
  Eigen::Map<Array>(r.a.data_ptr<float>(), batch, act_dim) = u.tanh();
  return r;
}

// dL/d(trunk output) of L = mean_b [alpha log pi(a_b|s_b) - min(Q1, Q2)(s_b, a_b)] + eta mean_b KL_b,
// given dL/da (the critics' part, already over the batch) and, for eta > 0, pi_k's trunk output
torch::Tensor policyOutputGrad(const torch::Tensor& out, const SquashedSample& smp, const torch::Tensor& grad_a,
                               float alpha, float eta, const torch::Tensor& previous_out) {
  const long batch = out.size(0);
  const int act_dim = static_cast<int>(smp.a.size(1));
  torch::Tensor d = torch::empty_like(out);
  const float k = alpha / static_cast<float>(batch), kl_k = eta / static_cast<float>(batch);
  const ConstHalf raw = rawLogStds(out, act_dim);
  const Array m = means(out, act_dim), l = clampLogStd(raw), sd = l.exp(), inv_sd = (-l).exp();
  const ConstBlock e = block(smp.eps), a = block(smp.a);
  const Array u = m + sd * e, z = (u - m) * inv_sd;
  // d softplus(x) / dx at x = -2u, the logistic function (1 in float above torch's threshold)
  const Array softplus_grad = 1.0f / (1.0f + (2.0f * u).exp());
  // through u: the critics via tanh, the squashing's log-determinant and the Gaussian's density
  const Array du = block(grad_a) * (1.0f - a.square()) + k * ((2.0f - 4.0f * softplus_grad) - z * inv_sd);
  Array dm = du + k * z * inv_sd;
  Array dl = du * sd * e + k * (z.square() - 1.0f);
  if (eta > 0.0f) {
    const Array m2 = means(previous_out, act_dim);
    const Array var1 = (2.0f * l).exp(), var2 = (2.0f * clampLogStd(rawLogStds(previous_out, act_dim))).exp();
    dm += kl_k * (m - m2) / var2;
    dl += kl_k * (var1 / var2 - 1.0f);
  }
  Half(d.data_ptr<float>(), batch, act_dim, Eigen::OuterStride<>(2 * act_dim)) = dm;
  Half dl_out(d.data_ptr<float>() + act_dim, batch, act_dim, Eigen::OuterStride<>(2 * act_dim));
  for (long b = 0; b < batch; ++b)  // no gradient through the clamp where it holds
    for (int j = 0; j < act_dim; ++j)
      dl_out(b, j) = raw(b, j) >= kLogStdMin && raw(b, j) <= kLogStdMax ? dl(b, j) : 0.0f;
  return d;
}

// the mean over the batch of KL(pi || pi_k) from the two trunks' outputs (gaussianKl's value)
double klFromOutputs(const torch::Tensor& out, const torch::Tensor& previous_out, int act_dim) {
  const Eigen::ArrayXXd l1 = clampLogStd(rawLogStds(out, act_dim)).cast<double>();
  const Eigen::ArrayXXd l2 = clampLogStd(rawLogStds(previous_out, act_dim)).cast<double>();
  const Eigen::ArrayXXd dm = (means(out, act_dim) - means(previous_out, act_dim)).cast<double>();
  return (l2 - l1 + ((2.0 * l1).exp() + dm.square()) / (2.0 * (2.0 * l2).exp()) - 0.5).sum() /
         static_cast<double>(out.size(0));
}

}  // namespace

// the same steps as autogradSteps without autograd (SacConfig::update "fused", src/rl/sac_fused.h)
void fusedSteps(Sac::Impl& s, const torch::Tensor& obs, const torch::Tensor& next, const torch::Tensor& act,
                const torch::Tensor& rew, const torch::Tensor& done, const torch::Tensor& alpha_t,
                const UpdateHooks* hooks, SacMetrics& m) {
  const SacConfig& c = s.config;
  torch::NoGradGuard no_grad;
  const long batch = obs.size(0);
  const int A = s.act_dim, O = s.obs_dim;
  const float alpha = alpha_t.item<float>();

  // Independent passes run as tasks on torch's threads (fused::tasks): the policy on the next and
  // on the current observations, then the two critics (targets, critic step, policy step) side by
  // side. The normal draws keep their order: the next actions', then the policy step's.
  torch::Tensor next_out, out;
  fused::Trace policy_trace;
  fused::tasks(2, [&](int i) {
    if (i == 0)
      next_out = fused::forward(s.pol, next);
    else
      out = fused::forward(s.pol, obs, &policy_trace);
  });

  // critics: soft Bellman target with the twin minimum (discounted, or average reward)
  const SquashedSample next_s = sampleSquashed(next_out, A);
  const torch::Tensor next_x = torch::cat({next, next_s.a}, -1);
  torch::Tensor t[2];
  fused::tasks(2, [&](int i) { t[i] = fused::forward(s.tq[i], next_x); });
  const torch::Tensor target = tdTarget(rew, torch::min(t[0], t[1]) - alpha_t * next_s.logp, done,
                                        hooks && hooks->average_reward, c.gamma, m.rho);
  const torch::Tensor x = torch::cat({obs, act}, -1);
  fused::Trace trace[2];
  torch::Tensor q[2];
  std::vector<torch::Tensor> grads[2];
  fused::tasks(2, [&](int i) {
    q[i] = fused::forward(s.q[i], x, &trace[i]);
    grads[i].resize(2 * s.q[i].layers.size());
    fused::backward(s.q[i], trace[i], (q[i] - target) * (2.0 / batch), &grads[i]);
  });
  m.q_loss = (torch::mse_loss(q[0], target) + torch::mse_loss(q[1], target)).item<double>();
  m.q_mean = q[0].mean().item<double>();
  std::vector<torch::Tensor> critic_grads = grads[0];
  critic_grads.insert(critic_grads.end(), grads[1].begin(), grads[1].end());
  std::vector<torch::Tensor> critic_params = fused::parameters(s.q[0]), q2_params = fused::parameters(s.q[1]);
  critic_params.insert(critic_params.end(), q2_params.begin(), q2_params.end());
  fused::adamStep(s.critic_opt, critic_params, critic_grads);

  // policy: maximise the soft value through the updated critics (plus, for mirror descent, a KL
  // to the previous policy); the critics' weight gradients are not formed
  const SquashedSample smp = sampleSquashed(out, A);
  const torch::Tensor xa = torch::cat({obs, smp.a}, -1);
  torch::Tensor p[2];
  fused::tasks(2, [&](int i) { p[i] = fused::forward(s.q[i], xa, &trace[i]); });
  const torch::Tensor &p1 = p[0], &p2 = p[1];
  // min(p1, p2)'s gradient as torch::min's: to the smaller, halved on a tie
  torch::Tensor dq[2] = {torch::empty({batch, 1}), torch::empty({batch, 1})};
  {
    const float* v1 = p1.data_ptr<float>();
    const float* v2 = p2.data_ptr<float>();
    float* g1 = dq[0].data_ptr<float>();
    float* g2 = dq[1].data_ptr<float>();
    const float share = -1.0f / static_cast<float>(batch);
    for (long b = 0; b < batch; ++b) {
      g1[b] = v1[b] < v2[b] ? share : (v1[b] == v2[b] ? 0.5f * share : 0.0f);
      g2[b] = v2[b] < v1[b] ? share : (v1[b] == v2[b] ? 0.5f * share : 0.0f);
    }
  }
  torch::Tensor ga[2];
  fused::tasks(2, [&](int i) { ga[i] = fused::backward(s.q[i], trace[i], dq[i], nullptr, O, O + A); });
  const torch::Tensor grad_a = ga[0] + ga[1];
  double policy_loss = (alpha_t * smp.logp - torch::min(p1, p2)).mean().item<double>();
  float eta = 0.0f;
  torch::Tensor previous_out;
  if (hooks && hooks->mirror_eta > 0) {
    nn::SquashedGaussianPolicy& previous = previousPolicy(s, *hooks);
    previous_out = fused::forward({previous->trunkLayers(), s.pol.activation}, obs);
    eta = static_cast<float>(hooks->mirror_eta);
    m.mirror_kl = klFromOutputs(out, previous_out, A);
    policy_loss += hooks->mirror_eta * m.mirror_kl;
  }
  std::vector<torch::Tensor> policy_grads(2 * s.pol.layers.size());
  fused::backward(s.pol, policy_trace, policyOutputGrad(out, smp, grad_a, alpha, eta, previous_out), &policy_grads);
  fused::adamStep(s.policy_opt, fused::parameters(s.pol), policy_grads);
  m.policy_loss = policy_loss;

  // temperature: d/d log(alpha) of -log(alpha) mean(log pi - dim(A))
  if (c.auto_alpha) {
    const torch::Tensor grad = -(smp.logp - static_cast<double>(A)).mean().reshape({1});
    fused::adamStep(s.alpha_opt, {s.log_alpha}, {grad});
  }
  std::vector<torch::Tensor> target_params = fused::parameters(s.tq[0]), t2_params = fused::parameters(s.tq[1]);
  target_params.insert(target_params.end(), t2_params.begin(), t2_params.end());
  fused::polyak(target_params, critic_params, c.tau);
  m.alpha = s.log_alpha.exp().item<double>();
  m.entropy = -smp.logp.mean().item<double>();
}
// the critic, policy and temperature steps and the target averaging through LibTorch's autograd
// and optimisers (SacConfig::update "autograd")
void autogradSteps(Sac::Impl& s, const torch::Tensor& obs, const torch::Tensor& next, const torch::Tensor& act,
                   const torch::Tensor& rew, const torch::Tensor& done, const torch::Tensor& alpha,
                   const UpdateHooks* hooks, SacMetrics& m) {
  const SacConfig& c = s.config;
  // critics: soft Bellman target with the twin minimum (discounted, or average reward)
  torch::Tensor target;
  {
    torch::NoGradGuard no_grad;
    const bool average = hooks && hooks->average_reward;
    auto [next_a, next_logp] = s.policy->sample(next);
    auto [t1, t2] = s.target->forward(next, next_a);
    target = tdTarget(rew, torch::min(t1, t2) - alpha * next_logp, done, average, c.gamma, m.rho);
  }
  auto [q1, q2] = s.critic->forward(obs, act);
  const torch::Tensor q_loss = torch::mse_loss(q1, target) + torch::mse_loss(q2, target);
  s.critic_opt.zero_grad();
  q_loss.backward();
  s.critic_opt.step();

  // policy: maximise the soft value (plus, for mirror descent, a KL to the previous policy)
  auto [a, logp] = s.policy->sample(obs);
  auto [p1, p2] = s.critic->forward(obs, a);
  torch::Tensor policy_loss = (alpha * logp - torch::min(p1, p2)).mean();
  if (hooks && hooks->mirror_eta > 0) {
    torch::Tensor prev_mean, prev_log_std;
    {
      torch::NoGradGuard no_grad;
      std::tie(prev_mean, prev_log_std) = previousPolicy(s, *hooks)->forward(obs);
    }
    auto [mean, log_std] = s.policy->forward(obs);
    const torch::Tensor kl = gaussianKl(mean, log_std, prev_mean, prev_log_std).mean();
    m.mirror_kl = kl.item<double>();
    policy_loss = policy_loss + hooks->mirror_eta * kl;
  }
  s.policy_opt.zero_grad();
  policy_loss.backward();
  s.policy_opt.step();

  // temperature: match the target entropy -dim(A)
  if (c.auto_alpha) {
    const torch::Tensor alpha_loss =
        -(s.log_alpha.to(s.device) * (logp.detach() - static_cast<double>(s.act_dim))).mean();
    s.alpha_opt.zero_grad();
    alpha_loss.backward();
    s.alpha_opt.step();
  }
  nn::polyakUpdate(*s.target, *s.critic, c.tau);
  m.q_loss = q_loss.item<double>();
  m.policy_loss = policy_loss.item<double>();
  m.alpha = s.log_alpha.exp().item<double>();
  m.entropy = -logp.mean().item<double>();
  m.q_mean = q1.mean().item<double>();
}

SacMetrics Sac::update(const ReplayBuffer& buffer, std::mutex* buffer_mutex, const UpdateHooks* hooks) {
  Impl& s = *impl_;
  const SacConfig& c = s.config;
  std::unique_lock<std::mutex> gather;
  if (buffer_mutex) gather = std::unique_lock<std::mutex>(*buffer_mutex);
  std::uniform_int_distribution<long> pick(0, buffer.size() - 1);
  std::vector<long> idx(c.batch);
  for (long& i : idx) i = pick(s.rng);
  const torch::Tensor obs = rows(buffer, idx, s.obs_dim, &ReplayBuffer::obs).to(s.device);
  const torch::Tensor next = rows(buffer, idx, s.obs_dim, &ReplayBuffer::nextObs).to(s.device);
  const torch::Tensor act = rows(buffer, idx, s.act_dim, &ReplayBuffer::action).to(s.device);
  torch::Tensor rew = torch::empty({c.batch, 1}), done = torch::empty({c.batch, 1});
  float* rp = rew.data_ptr<float>();
  float* dp = done.data_ptr<float>();
  for (int i = 0; i < c.batch; ++i) {
    rp[i] = buffer.reward(idx[i]);
    dp[i] = buffer.terminated(idx[i]);
  }
  if (gather.owns_lock()) gather.unlock();
  rew = rew.to(s.device), done = done.to(s.device);
  const torch::Tensor alpha = s.log_alpha.exp().detach().to(s.device);

  SacMetrics m;
  {
    torch::NoGradGuard no_grad;
    if (hooks && hooks->reward) rew = hooks->reward(obs, act).detach();
    const bool average = hooks && hooks->average_reward;
    m.rho = average ? (hooks->rho ? hooks->rho(rew) : rew.mean().item<double>()) : 0.0;
    m.reward_mean = rew.mean().item<double>();
  }
  if (s.fused)
    fusedSteps(s, obs, next, act, rew, done, alpha, hooks, m);
  else
    autogradSteps(s, obs, next, act, rew, done, alpha, hooks, m);
  if (hooks && hooks->after_update) hooks->after_update(obs, act);
  ++s.updates;
  return m;
}

void Sac::save(const std::string& path) const {
  const Impl& s = *impl_;
  torch::serialize::OutputArchive ar;
  auto sub = [&](const char* key, auto&& saveable) {
    torch::serialize::OutputArchive a;
    saveable.save(a);
    ar.write(key, a);
  };
  sub("policy", *s.policy);
  sub("critic", *s.critic);
  sub("target", *s.target);
  sub("policy_opt", s.policy_opt);
  sub("critic_opt", s.critic_opt);
  sub("alpha_opt", s.alpha_opt);
  ar.write("log_alpha", s.log_alpha.detach().clone());
  ar.write("updates", torch::tensor({static_cast<int64_t>(s.updates)}));
  ar.write("dims", torch::tensor({static_cast<int64_t>(s.obs_dim), static_cast<int64_t>(s.act_dim)}));
  const std::vector<int64_t> shape = hiddenShape(s.config);
  ar.write("hidden", torch::tensor(shape));
  std::ostringstream rng;
  rng << s.rng;
  ar.write("rng", bytesToTensor(rng.str()));
  {
    auto gen = at::detail::getDefaultCPUGenerator();
    std::lock_guard<std::mutex> lock(gen.mutex());
    ar.write("torch_rng", gen.get_state());
  }
  nn::saveArchive(ar, path);
}

void Sac::load(const std::string& path) {
  Impl& s = *impl_;
  torch::serialize::InputArchive ar;
  try {
    ar.load_from(path);
  } catch (const std::exception& e) {
    throw ConfigError("cannot read checkpoint '" + path + "' (missing or not a cassie_irl SAC checkpoint)");
  }
  torch::Tensor dims, hidden;
  ar.read("dims", dims);
  ar.read("hidden", hidden);
  const std::vector<int64_t> shape = hiddenShape(s.config);
  if (dims[0].item<int64_t>() != s.obs_dim || dims[1].item<int64_t>() != s.act_dim ||
      hidden.numel() != static_cast<int64_t>(shape.size()) || !torch::equal(hidden, torch::tensor(shape))) {
    throw ConfigError("checkpoint '" + path + "' holds networks of another shape (obs " +
                      std::to_string(dims[0].item<int64_t>()) + ", act " + std::to_string(dims[1].item<int64_t>()) +
                      "); load it with the config it was trained with");
  }
  auto sub = [&](const char* key, auto&& loadable) {
    torch::serialize::InputArchive a;
    ar.read(key, a);
    loadable.load(a);
  };
  sub("policy", *s.policy);
  sub("critic", *s.critic);
  sub("target", *s.target);
  sub("policy_opt", s.policy_opt);
  sub("critic_opt", s.critic_opt);
  sub("alpha_opt", s.alpha_opt);
  torch::Tensor la, upd, rng, trng;
  ar.read("log_alpha", la);
  {
    torch::NoGradGuard no_grad;
    s.log_alpha.copy_(la);
  }
  ar.read("updates", upd);
  s.updates = upd[0].item<int64_t>();
  ar.read("rng", rng);
  std::istringstream in(tensorToBytes(rng));
  in >> s.rng;
  ar.read("torch_rng", trng);
  {
    auto gen = at::detail::getDefaultCPUGenerator();
    std::lock_guard<std::mutex> lock(gen.mutex());
    gen.set_state(trng);
  }
  syncActor();
}

void Sac::exportPolicyMlp(const std::string& path, const std::vector<std::pair<std::string, std::string>>& metadata,
                          bool stochastic) const {
  if (!stochastic) {
    nn::exportMlpYaml(path, impl_->policy->meanLayers(), impl_->policy->activation(), "tanh", metadata);
    return;
  }
  auto meta = metadata;
  meta.emplace_back("output", "squashed_gaussian");
  nn::exportMlpYaml(path, impl_->policy->trunkLayers(), impl_->policy->activation(), "linear", meta);
}

bool Sac::finite() const {
  const Impl& s = *impl_;
  return nn::allFinite(*s.policy) && nn::allFinite(*s.critic) && nn::allFinite(*s.target) &&
         std::isfinite(s.log_alpha.item<double>());
}

void Sac::savePolicy(const std::string& path) const {
  torch::serialize::OutputArchive ar;
  impl_->policy->save(ar);
  ar.write("dims", torch::tensor({static_cast<int64_t>(impl_->obs_dim), static_cast<int64_t>(impl_->act_dim)}));
  nn::saveArchive(ar, path);
}

}  // namespace cassie_irl::rl
