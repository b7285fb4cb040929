// A fixed-capacity ring buffer of transitions (s, a, r, s', terminated), stored as float.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace cassie_irl::rl {

class ReplayBuffer {
 public:
  ReplayBuffer(long capacity, int obs_dim, int act_dim);

  // adds one transition; the action is the policy's output in [-1, 1]
  void add(const double* obs, const double* action, double reward, const double* next_obs, bool terminated);
  long size() const { return size_; }
  long capacity() const { return capacity_; }
  int obsDim() const { return obs_dim_; }
  int actDim() const { return act_dim_; }

  // rows of the stored arrays
  const float* obs(long i) const { return obs_.data() + i * obs_dim_; }
  const float* action(long i) const { return act_.data() + i * act_dim_; }
  const float* nextObs(long i) const { return next_.data() + i * obs_dim_; }
  float reward(long i) const { return rew_[i]; }
  float terminated(long i) const { return done_[i]; }

  // binary save/load (kept beside a checkpoint so a resumed run continues exactly); throws
  // ConfigError on a missing file or a buffer of other dimensions
  void save(const std::string& path) const;
  void load(const std::string& path);
  // a buffer of the file's own capacity and dimensions (demonstrations saved by
  // read_demonstrations --out); throws ConfigError on a missing, foreign or truncated file
  static ReplayBuffer fromFile(const std::string& path);

 private:
  long capacity_;
  int obs_dim_, act_dim_;
  long size_ = 0, head_ = 0;
  std::vector<float> obs_, act_, next_, rew_, done_;
};

}  // namespace cassie_irl::rl
