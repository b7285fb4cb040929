#include "cassie_irl/rl/ipmd.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <random>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/yaml_config.h"
#include "nn/networks.h"
#include "rl/sac_fused.h"
#include "rl/sac_hooks.h"

namespace cassie_irl::rl {

struct Ipmd::Impl {
  Impl(int obs_dim, int act_dim, const IpmdConfig& c, const ReplayBuffer& e)
      : config(c),
        obs_dim(obs_dim),
        act_dim(act_dim),
        expert(e),
        net(c.state_only ? obs_dim : obs_dim + act_dim, 1, nn::MlpConfig{c.reward_net.hidden, c.reward_net.activation}),
        opt(net->parameters(), torch::optim::AdamOptions(c.lr_reward)),
        rng(c.seed) {
    if (c.update != "fused" && c.update != "autograd") {
      throw ConfigError("ipmd.update '" + c.update + "' is unknown; use fused or autograd");
    }
    fused = c.update == "fused";
    if (fused) view = {net->linearLayers(), fused::activationOf(c.reward_net.activation)};
  }

  torch::Tensor input(const torch::Tensor& obs, const torch::Tensor& act) const {
    return config.state_only ? obs.contiguous() : torch::cat({obs, act}, -1);
  }
  torch::Tensor r(const torch::Tensor& obs, const torch::Tensor& act) {
    if (fused) {
      torch::NoGradGuard no_grad;
      return fused::forward(view, input(obs, act));
    }
    return net->forward(input(obs, act));
  }

  // the loss's gradient by hand (update "fused"): the agent's na rows and the expert's after them
  // in x go through r_theta in one pass, so each layer is one GEMM forward and one backward for both
  // batches, and the backward sums their weight gradients; one Adam pass. False (and broken set,
  // the weights kept) when the loss is not finite
  bool fusedStep(const torch::Tensor& x, long na) {
    torch::NoGradGuard no_grad;
    fused::Trace trace;
    fused::forward(view, x, &trace);
    return fusedStep(trace, na);
  }
  // the same from the pass of r_theta over the step's rows
  bool fusedStep(const fused::Trace& trace, long na) {
    torch::NoGradGuard no_grad;
    const torch::Tensor r = trace.out.back().contiguous();
    const long n_all = r.size(0), ne = n_all - na;
    const float* pr = r.data_ptr<float>();
    double sum_agent = 0.0, sum_expert = 0.0, square_sum = 0.0;
    for (long i = 0; i < n_all; ++i) {
      (i < na ? sum_agent : sum_expert) += pr[i];
      square_sum += static_cast<double>(pr[i]) * pr[i];
    }
    const double n = static_cast<double>(n_all);
    const double square = square_sum / n;
    const bool rms = config.reward_penalty != "square";
    const double penalty = rms ? std::sqrt(square) : square;
    last_loss = sum_agent / na - sum_expert / ne + config.reward_l2 * penalty;
    if (!std::isfinite(last_loss)) {  // keep the last good weights; the learner stops (hooks.healthy)
      broken = true;
      return false;
    }
    // dL/dr_k = +1/na (agent) or -1/ne (expert), plus d penalty / d r_k = r_k / (n sqrt(mean r^2))
    // (rms) or 2 r_k / n (square)
    const double k = config.reward_l2 * (rms ? 1.0 / (n * std::sqrt(square)) : 2.0 / n);
    torch::Tensor dy = torch::empty_like(r);
    float* pd = dy.data_ptr<float>();
    const float kf = static_cast<float>(k), up = static_cast<float>(1.0 / na), down = static_cast<float>(-1.0 / ne);
    for (long i = 0; i < n_all; ++i) pd[i] = pr[i] * kf + (i < na ? up : down);
    std::vector<torch::Tensor> grads(2 * view.layers.size());
    fused::backward(view, trace, dy, &grads);
    fused::adamStep(opt, fused::parameters(view), grads);
    return true;
  }

  // r_theta's input rows for one reward step: the agent's first na, then reward_batch expert
  // transitions drawn at random, each row (s) or (s, a), written in place
  torch::Tensor stepInput(const torch::Tensor& agent_obs, const torch::Tensor& agent_act, long na) {
    std::uniform_int_distribution<long> pick(0, expert.size() - 1);
    const int b = config.reward_batch;
    const int in = config.state_only ? obs_dim : obs_dim + act_dim;
    torch::Tensor x = torch::empty({na + b, in});
    float* px = x.data_ptr<float>();
    const torch::Tensor ao = agent_obs.slice(0, 0, na).cpu().contiguous();
    const torch::Tensor aa = agent_act.slice(0, 0, na).cpu().contiguous();
    const float* pao = ao.data_ptr<float>();
    const float* paa = aa.data_ptr<float>();
    for (long i = 0; i < na; ++i) {
      float* row = px + i * in;
      std::copy_n(pao + i * obs_dim, obs_dim, row);
      if (!config.state_only) std::copy_n(paa + i * act_dim, act_dim, row + obs_dim);
    }
    for (int i = 0; i < b; ++i) {
      const long e = pick(rng);
      float* row = px + (na + i) * in;
      std::copy_n(expert.obs(e), obs_dim, row);
      if (!config.state_only) std::copy_n(expert.action(e), act_dim, row + obs_dim);
    }
    return x;
  }

  // r_theta of an update's batch for its TD target. With update "fused", when the update ends in
  // a reward step and its batch is the step's whole agent batch, the pass also takes the step's
  // expert rows (drawn now: the same draws the step would make) and is kept, so the step does not
  // run the agent's rows through r_theta again (r_theta does not change in between)
  torch::Tensor batchReward(const torch::Tensor& obs, const torch::Tensor& act) {
    torch::NoGradGuard no_grad;
    kept.reset();
    if (!fused || !stepDue(calls + 1) || !obs.is_cpu() || obs.size(0) > config.reward_batch)
      return r(obs.cpu(), act.cpu()).to(obs.device());
    const long na = obs.size(0);
    Pass pass{obs, act, {}};
    fused::forward(view, stepInput(obs, act, na), &pass.trace);
    torch::Tensor batch_reward = pass.trace.out.back().slice(0, 0, na);
    kept = std::move(pass);
    return batch_reward;
  }

  // whether the update-th update (counting from 1) ends in a reward step
  bool stepDue(long update) const { return update % config.reward_every == 0; }

  // one reward step on the agent's batch and an expert batch
  void step(const torch::Tensor& agent_obs, const torch::Tensor& agent_act) {
    const long na = std::min<long>(agent_obs.size(0), config.reward_batch);
    const std::optional<Pass> pass = std::move(kept);  // only the fused update keeps one
    kept.reset();
    if (fused) {
      const bool reuse =
          pass && pass->obs.is_same(agent_obs) && pass->act.is_same(agent_act) && agent_obs.size(0) == na;
      if (!(reuse ? fusedStep(pass->trace, na) : fusedStep(stepInput(agent_obs, agent_act, na), na))) return;
      if (!nn::allFinite(*net)) broken = true;
      ++steps;
      return;
    }
    const torch::Tensor all = net->forward(stepInput(agent_obs, agent_act, na));
    const torch::Tensor r_agent = all.slice(0, 0, na), r_expert = all.slice(0, na);
    const torch::Tensor square = all.pow(2).mean();
    const torch::Tensor penalty = config.reward_penalty == "square" ? square : square.sqrt();
    const torch::Tensor loss = r_agent.mean() - r_expert.mean() + config.reward_l2 * penalty;
    last_loss = loss.item<double>();
    if (!std::isfinite(last_loss)) {  // keep the last good weights; the learner stops (hooks.healthy)
      broken = true;
      return;
    }
    opt.zero_grad();
    loss.backward();
    opt.step();
    if (!nn::allFinite(*net)) broken = true;
    ++steps;
  }

  IpmdConfig config;
  int obs_dim, act_dim;
  const ReplayBuffer& expert;
  nn::Mlp net;
  bool fused = false;
  fused::Mlp view;  // the fused update's view of net's layers
  torch::optim::Adam opt;
  std::mt19937_64 rng;
  // batchReward's pass over a batch and the next step's expert rows, until that step takes it
  struct Pass {
    torch::Tensor obs, act;  // the batch it was made for
    fused::Trace trace;
  };
  std::optional<Pass> kept;
  UpdateHooks hooks;
  double last_loss = 0.0, running_rho = 0.0;
  bool rho_started = false, broken = false;
  long steps = 0, calls = 0;
};

Ipmd::Ipmd(int obs_dim, int act_dim, const IpmdConfig& config, const ReplayBuffer& expert) {
  if (expert.size() == 0) throw InvalidArgument("IPMD needs expert transitions; the demonstration buffer is empty");
  if (expert.obsDim() != obs_dim || expert.actDim() != act_dim) {
    throw InvalidArgument("demonstrations have observations of " + std::to_string(expert.obsDim()) +
                          " and actions of " + std::to_string(expert.actDim()) + " values; the agent has " +
                          std::to_string(obs_dim) + " and " + std::to_string(act_dim));
  }
  for (long i = 0; i < expert.size(); ++i) {
    for (int k = 0; k < obs_dim; ++k) {
      if (!std::isfinite(expert.obs(i)[k]) || !std::isfinite(expert.nextObs(i)[k])) {
        throw InvalidArgument("demonstration " + std::to_string(i) + " holds a non-finite observation");
      }
    }
    for (int k = 0; k < act_dim; ++k) {
      if (!std::isfinite(expert.action(i)[k]))
        throw InvalidArgument("demonstration " + std::to_string(i) + " holds a non-finite action");
    }
  }
  torch::manual_seed(config.seed + 7);
  impl_ = std::make_unique<Impl>(obs_dim, act_dim, config, expert);
  Impl* s = impl_.get();
  s->hooks.average_reward = config.average_reward;
  s->hooks.mirror_eta = config.mirror_eta;
  s->hooks.mirror_period = config.mirror_period;
  s->hooks.reward = [s](const torch::Tensor& obs, const torch::Tensor& act) { return s->batchReward(obs, act); };
  s->hooks.rho = [s](const torch::Tensor& r) {
    const double mean = r.mean().item<double>();
    if (s->config.rho == "batch_mean") return mean;
    s->running_rho =
        s->rho_started ? s->config.rho_momentum * s->running_rho + (1 - s->config.rho_momentum) * mean : mean;
    s->rho_started = true;
    return s->running_rho;
  };
  s->hooks.healthy = [s] { return !s->broken; };
  s->hooks.after_update = [s](const torch::Tensor& obs, const torch::Tensor& act) {
    if (s->stepDue(++s->calls))
      s->step(obs, act);
    else
      s->kept.reset();
  };
}

Ipmd::~Ipmd() = default;
const UpdateHooks& Ipmd::hooks() const { return impl_->hooks; }
double Ipmd::lastRewardLoss() const { return impl_->last_loss; }
double Ipmd::rho() const { return impl_->running_rho; }
long Ipmd::rewardSteps() const { return impl_->steps; }

void Ipmd::reward(const double* obs, const double* act, int n, double* out) const {
  torch::NoGradGuard no_grad;
  torch::Tensor o = torch::empty({n, impl_->obs_dim}), a = torch::empty({n, impl_->act_dim});
  for (long i = 0; i < static_cast<long>(n) * impl_->obs_dim; ++i) o.data_ptr<float>()[i] = static_cast<float>(obs[i]);
  for (long i = 0; i < static_cast<long>(n) * impl_->act_dim; ++i) a.data_ptr<float>()[i] = static_cast<float>(act[i]);
  const torch::Tensor r = impl_->r(o, a).contiguous();
  for (int i = 0; i < n; ++i) out[i] = r.data_ptr<float>()[i];
}

void Ipmd::saveReward(const std::string& path) const {
  if (!healthy()) throw SimulationError("IPMD reward weights are not finite; not writing them to '" + path + "'");
  torch::serialize::OutputArchive ar;
  impl_->net->save(ar);
  ar.write("dims", torch::tensor({static_cast<int64_t>(impl_->obs_dim), static_cast<int64_t>(impl_->act_dim),
                                  static_cast<int64_t>(impl_->config.state_only)}));
  ar.write("shape", nn::parameterShape(*impl_->net));
  // what a resumed run needs to continue: the optimiser and the counters of the schedule
  torch::serialize::OutputArchive opt;
  impl_->opt.save(opt);
  ar.write("opt", opt);
  ar.write("counters", torch::tensor({static_cast<int64_t>(impl_->steps), static_cast<int64_t>(impl_->calls),
                                      static_cast<int64_t>(impl_->rho_started)}));
  ar.write("running_rho", torch::tensor({impl_->running_rho}, torch::kDouble));
  nn::saveArchive(ar, path);
}

void Ipmd::loadReward(const std::string& path) {
  torch::serialize::InputArchive ar;
  try {
    ar.load_from(path);
  } catch (const std::exception& e) {
    throw ConfigError("reward checkpoint '" + path +
                      "' cannot be read (missing, truncated or not a reward file): " + e.what());
  }
  torch::Tensor dims;
  if (!ar.try_read("dims", dims) || dims.numel() != 3 || dims[0].item<int64_t>() != impl_->obs_dim ||
      dims[1].item<int64_t>() != impl_->act_dim || dims[2].item<int64_t>() != impl_->config.state_only) {
    throw ConfigError("reward checkpoint '" + path + "' is for another input (observation/action sizes or state_only " +
                      "differ from this IPMD's " + std::to_string(impl_->obs_dim) + "/" +
                      std::to_string(impl_->act_dim) + ")");
  }
  torch::Tensor shape;
  if (!ar.try_read("shape", shape) || !torch::equal(shape, nn::parameterShape(*impl_->net))) {
    throw ConfigError("reward checkpoint '" + path + "' holds a network of another shape (ipmd.reward_hidden differs " +
                      "from the one it was trained with?)");
  }
  nn::Mlp loaded(impl_->config.state_only ? impl_->obs_dim : impl_->obs_dim + impl_->act_dim, 1,
                 nn::MlpConfig{impl_->config.reward_net.hidden, impl_->config.reward_net.activation});
  try {
    loaded->load(ar);
  } catch (const std::exception& e) {
    throw ConfigError("reward checkpoint '" + path + "' cannot be loaded: " + e.what());
  }
  nn::hardUpdate(*impl_->net, *loaded);
  torch::serialize::InputArchive opt;
  torch::Tensor counters, rho;
  if (ar.try_read("opt", opt) && ar.try_read("counters", counters) && ar.try_read("running_rho", rho)) {
    impl_->opt.load(opt);
    impl_->steps = counters[0].item<int64_t>();
    impl_->calls = counters[1].item<int64_t>();
    impl_->rho_started = counters[2].item<int64_t>() != 0;
    impl_->running_rho = rho[0].item<double>();
  }
}

bool Ipmd::healthy() const { return !impl_->broken && nn::allFinite(*impl_->net); }

void Ipmd::exportReward(const std::string& path,
                        const std::vector<std::pair<std::string, std::string>>& metadata) const {
  if (!healthy()) throw SimulationError("IPMD reward weights are not finite; not exporting them to '" + path + "'");
  std::vector<std::pair<std::string, std::string>> meta = {
      {"kind", "reward"},
      {"input", impl_->config.state_only ? "state" : "state_action"},
      {"obs_dim", std::to_string(impl_->obs_dim)},
      {"act_dim", std::to_string(impl_->act_dim)}};
  meta.insert(meta.end(), metadata.begin(), metadata.end());
  nn::exportMlpYaml(path, impl_->net->linearLayers(), impl_->net->activation(), "linear", meta);
}

}  // namespace cassie_irl::rl
