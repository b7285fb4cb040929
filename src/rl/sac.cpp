#include "cassie_irl/rl/sac.h"

#include <ATen/CPUGeneratorImpl.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/yaml_config.h"
#include "nn/networks.h"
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

  // critics: soft Bellman target with the twin minimum (discounted, or average reward)
  torch::Tensor target;
  SacMetrics m;
  {
    torch::NoGradGuard no_grad;
    if (hooks && hooks->reward) rew = hooks->reward(obs, act).detach();
    const bool average = hooks && hooks->average_reward;
    m.rho = average ? (hooks->rho ? hooks->rho(rew) : rew.mean().item<double>()) : 0.0;
    m.reward_mean = rew.mean().item<double>();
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
    if (s.previous.is_empty() || s.updates % std::max(1, hooks->mirror_period) == 0) {
      if (s.previous.is_empty()) {
        s.previous = nn::SquashedGaussianPolicy(s.obs_dim, s.act_dim, mlp(c.policy));
        s.previous->to(s.device);
      }
      nn::hardUpdate(*s.previous, *s.policy);
    }
    torch::Tensor prev_mean, prev_log_std;
    {
      torch::NoGradGuard no_grad;
      std::tie(prev_mean, prev_log_std) = s.previous->forward(obs);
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
  if (hooks && hooks->after_update) hooks->after_update(obs, act);
  ++s.updates;
  m.q_loss = q_loss.item<double>();
  m.policy_loss = policy_loss.item<double>();
  m.alpha = s.log_alpha.exp().item<double>();
  m.entropy = -logp.mean().item<double>();
  m.q_mean = q1.mean().item<double>();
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

void Sac::exportPolicyMlp(const std::string& path,
                          const std::vector<std::pair<std::string, std::string>>& metadata) const {
  nn::exportMlpYaml(path, impl_->policy->meanLayers(), impl_->policy->activation(), "tanh", metadata);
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
