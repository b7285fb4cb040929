#include "cassie_irl/env/vec_env.h"

#include <algorithm>
#include <cmath>

#include "cassie_irl/common/errors.h"

namespace cassie_irl::env {

VecEnv::VecEnv(std::vector<std::unique_ptr<Env>> envs, int threads) : envs_(std::move(envs)) { init(threads); }

VecEnv::VecEnv(const ImitationEnvConfig& config, int num_envs, int threads) {
  if (num_envs < 1) throw InvalidArgument("VecEnv needs at least one environment");
  auto reference = std::make_shared<const gait::ReferenceTrajectory>(
      gait::ReferenceTrajectory::load(sim::resolvePath(config.trajectory)));
  for (int i = 0; i < num_envs; ++i) {
    ImitationEnvConfig c = config;
    c.seed = config.seed + static_cast<std::uint64_t>(i);
    envs_.push_back(std::make_unique<ImitationEnv>(c, reference));
  }
  init(threads);
}

void VecEnv::init(int threads) {
  if (envs_.empty()) throw InvalidArgument("VecEnv needs at least one environment");
  obs_dim_ = envs_[0]->obsDim();
  act_dim_ = envs_[0]->actDim();
  for (const auto& e : envs_) {
    if (e->obsDim() != obs_dim_ || e->actDim() != act_dim_) {
      throw InvalidArgument("VecEnv: all environments must have the same observation and action sizes");
    }
  }
  const int num_envs = size();
  obs_.assign(static_cast<std::size_t>(num_envs) * obs_dim_, 0.0);
  final_obs_ = obs_;
  rewards_.assign(num_envs, 0.0);
  terminated_.assign(num_envs, 0);
  truncated_.assign(num_envs, 0);
  actions_.assign(static_cast<std::size_t>(num_envs) * act_dim_, 0.0);
  const int n_workers = std::min(threads, num_envs);
  for (int w = 0; n_workers > 1 && w < n_workers; ++w) workers_.emplace_back([this, w] { workerLoop(w); });
}

VecEnv::~VecEnv() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_cv_.notify_all();
  for (auto& t : workers_) t.join();
}

void VecEnv::workerLoop(int worker) {
  long seen = 0;
  const int n = size();
  for (;;) {
    const std::function<void(int)>* job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_cv_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      job = job_;
    }
    const int workers = static_cast<int>(workers_.size());
    const int begin = worker * n / workers, end = (worker + 1) * n / workers;
    for (int i = begin; i < end; ++i) (*job)(i);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (--pending_ == 0) done_cv_.notify_one();
    }
  }
}

void VecEnv::runParallel(const std::function<void(int)>& job) {
  if (workers_.empty()) {
    for (int i = 0; i < size(); ++i) job(i);
    return;
  }
  std::unique_lock<std::mutex> lock(mutex_);
  job_ = &job;
  pending_ = static_cast<int>(workers_.size());
  ++generation_;
  start_cv_.notify_all();
  done_cv_.wait(lock, [&] { return pending_ == 0; });
}

void VecEnv::reset() {
  runParallel([this](int i) {
    envs_[i]->reset(obs_.data() + static_cast<std::size_t>(i) * obs_dim_);
    terminated_[i] = truncated_[i] = 0;
    rewards_[i] = 0.0;
  });
}

void VecEnv::stepOne(int i) {
  double* obs = obs_.data() + static_cast<std::size_t>(i) * obs_dim_;
  const StepResult r = envs_[i]->step(actions_.data() + static_cast<std::size_t>(i) * act_dim_, obs);
  rewards_[i] = r.reward;
  terminated_[i] = r.terminated;
  truncated_[i] = r.truncated;
  if (r.terminated || r.truncated) {
    std::copy_n(obs, obs_dim_, final_obs_.begin() + static_cast<std::ptrdiff_t>(i) * obs_dim_);
    envs_[i]->reset(obs);
  }
}

void VecEnv::step(const std::vector<double>& actions) {
  if (actions.size() != actions_.size()) {
    throw InvalidArgument("VecEnv::step needs " + std::to_string(actions_.size()) + " actions (" +
                          std::to_string(size()) + " envs x " + std::to_string(act_dim_) + "), got " +
                          std::to_string(actions.size()));
  }
  for (double v : actions) {
    if (!std::isfinite(v)) throw InvalidArgument("VecEnv::step: an action is not finite");
  }
  std::copy(actions.begin(), actions.end(), actions_.begin());
  runParallel([this](int i) { stepOne(i); });
}

}  // namespace cassie_irl::env
