// N environments stepped together on worker threads (imitation: one CassieSim, own mjData, each).
// Buffers are preallocated; a step allocates nothing. An environment that ends an episode is
// reset at once; the observation that ended it is kept in final_obs for bootstrapping.
#pragma once

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "cassie_irl/env/imitation.h"

namespace cassie_irl::env {

class VecEnv {
 public:
  // takes ownership of the environments (all of the same dimensions); threads <= 1 steps on the
  // calling thread
  VecEnv(std::vector<std::unique_ptr<Env>> envs, int threads);
  // imitation environments sharing one reference; environment i gets seed config.seed + i
  VecEnv(const ImitationEnvConfig& config, int num_envs, int threads);
  ~VecEnv();
  VecEnv(const VecEnv&) = delete;
  VecEnv& operator=(const VecEnv&) = delete;

  int size() const { return static_cast<int>(envs_.size()); }
  int obsDim() const { return obs_dim_; }
  int actDim() const { return act_dim_; }
  void reset();
  // actions: num_envs x actDim, row-major, in the environments' units
  void step(const std::vector<double>& actions);

  // num_envs x obsDim, row-major: the observation to act on next (after an auto-reset, the
  // first observation of the new episode)
  const std::vector<double>& obs() const { return obs_; }
  const std::vector<double>& finalObs() const { return final_obs_; }  // valid where done
  const std::vector<double>& rewards() const { return rewards_; }
  const std::vector<char>& terminated() const { return terminated_; }
  const std::vector<char>& truncated() const { return truncated_; }
  Env& env(int i) { return *envs_[i]; }

 private:
  void stepOne(int i);
  void runParallel(const std::function<void(int)>& job);
  void workerLoop(int worker);

  void init(int threads);

  std::vector<std::unique_ptr<Env>> envs_;
  int obs_dim_ = 0, act_dim_ = 0;
  std::vector<double> obs_, final_obs_, rewards_, actions_;
  std::vector<char> terminated_, truncated_;
  // thread pool: workers take contiguous blocks of environments
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_cv_, done_cv_;
  const std::function<void(int)>* job_ = nullptr;
  long generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
};

}  // namespace cassie_irl::env
