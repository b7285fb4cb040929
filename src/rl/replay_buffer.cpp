#include "cassie_irl/rl/replay_buffer.h"

#include <cstdio>
#include <fstream>

#include "cassie_irl/common/errors.h"

namespace cassie_irl::rl {

ReplayBuffer::ReplayBuffer(long capacity, int obs_dim, int act_dim)
    : capacity_(capacity), obs_dim_(obs_dim), act_dim_(act_dim) {
  if (capacity < 1 || obs_dim < 1 || act_dim < 1) {
    throw InvalidArgument("replay buffer needs a positive capacity and dimensions");
  }
  obs_.resize(static_cast<std::size_t>(capacity) * obs_dim);
  next_.resize(obs_.size());
  act_.resize(static_cast<std::size_t>(capacity) * act_dim);
  rew_.resize(capacity);
  done_.resize(capacity);
}

void ReplayBuffer::add(const double* obs, const double* action, double reward, const double* next_obs,
                       bool terminated) {
  const long i = head_;
  for (int k = 0; k < obs_dim_; ++k) {
    obs_[i * obs_dim_ + k] = static_cast<float>(obs[k]);
    next_[i * obs_dim_ + k] = static_cast<float>(next_obs[k]);
  }
  for (int k = 0; k < act_dim_; ++k) act_[i * act_dim_ + k] = static_cast<float>(action[k]);
  rew_[i] = static_cast<float>(reward);
  done_[i] = terminated ? 1.0f : 0.0f;
  head_ = (head_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
}

void ReplayBuffer::save(const std::string& path) const {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    const long header[5] = {capacity_, obs_dim_, act_dim_, size_, head_};
    f.write(reinterpret_cast<const char*>(header), sizeof(header));
    auto put = [&](const std::vector<float>& v) {
      f.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(float)));
    };
    put(obs_), put(act_), put(next_), put(rew_), put(done_);
    if (!f) throw ConfigError("cannot write replay buffer '" + tmp + "' (disk full?)");
  }
  std::rename(tmp.c_str(), path.c_str());
}

void ReplayBuffer::load(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw ConfigError("replay buffer file '" + path + "' does not exist or cannot be read");
  long header[5];
  f.read(reinterpret_cast<char*>(header), sizeof(header));
  if (!f || header[0] != capacity_ || header[1] != obs_dim_ || header[2] != act_dim_) {
    throw ConfigError("replay buffer file '" + path + "' holds a buffer of other dimensions");
  }
  size_ = header[3];
  head_ = header[4];
  auto get = [&](std::vector<float>& v) {
    f.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(float)));
  };
  get(obs_), get(act_), get(next_), get(rew_), get(done_);
  if (!f) throw ConfigError("replay buffer file '" + path + "' is truncated");
}

ReplayBuffer ReplayBuffer::fromFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw ConfigError("transition file '" + path + "' does not exist or cannot be read (write one with read_demonstrations BAG --out FILE)");
  long header[5];
  f.read(reinterpret_cast<char*>(header), sizeof(header));
  if (!f || header[0] <= 0 || header[1] <= 0 || header[2] <= 0 || header[3] < 0 || header[3] > header[0] ||
      header[0] > (1L << 32)) {
    throw ConfigError("transition file '" + path + "' is not a cassie_irl replay buffer (bad header)");
  }
  ReplayBuffer b(header[0], static_cast<int>(header[1]), static_cast<int>(header[2]));
  b.load(path);
  return b;
}

}  // namespace cassie_irl::rl
