#include "cassie_irl/rl/replay_buffer.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/files.h"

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
  AtomicFileWriter w(path, std::ios::binary);
  std::ofstream& f = w.stream();
  const long header[5] = {capacity_, obs_dim_, act_dim_, size_, head_};
  f.write(reinterpret_cast<const char*>(header), sizeof(header));
  auto put = [&](const std::vector<float>& v) {
    f.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(float)));
  };
  put(obs_), put(act_), put(next_), put(rew_), put(done_);
  w.commit();  // throws IoError naming the path (disk full, file-size limit, ...)
}

void ReplayBuffer::load(const std::string& path) {
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  if (!f) throw ConfigError("replay buffer file '" + path + "' does not exist or cannot be read");
  const std::uint64_t length = static_cast<std::uint64_t>(f.tellg());
  f.seekg(0);
  long header[5];
  const std::string bad = "replay buffer file '" + path + "' ";
  if (length < sizeof(header))
    throw ConfigError(bad + "is shorter than its header (" + std::to_string(length) + " bytes)");
  f.read(reinterpret_cast<char*>(header), sizeof(header));
  if (!f || header[0] != capacity_ || header[1] != obs_dim_ || header[2] != act_dim_) {
    throw ConfigError(bad + "holds a buffer of other dimensions (capacity " + std::to_string(header[0]) + ", obs " +
                      std::to_string(header[1]) + ", act " + std::to_string(header[2]) + "; this run needs " +
                      std::to_string(capacity_) + ", " + std::to_string(obs_dim_) + ", " + std::to_string(act_dim_) +
                      ")");
  }
  const long size = header[3], head = header[4];
  if (size < 0 || size > capacity_) {
    throw ConfigError(bad + "is corrupt: field 'size' = " + std::to_string(size) + " is outside [0, capacity " +
                      std::to_string(capacity_) + "]");
  }
  if (head < 0 || head >= capacity_ || (size < capacity_ && head != size)) {
    throw ConfigError(bad + "is corrupt: field 'head' = " + std::to_string(head) + " does not fit size " +
                      std::to_string(size) + " and capacity " + std::to_string(capacity_));
  }
  const std::uint64_t expected =
      sizeof(header) + sizeof(float) * (obs_.size() + act_.size() + next_.size() + rew_.size() + done_.size());
  if (length != expected) {
    throw ConfigError(bad + "has " + std::to_string(length) + " bytes where a buffer of this shape has " +
                      std::to_string(expected) + " (truncated or foreign)");
  }
  // read into new arrays: a refused file leaves this buffer as it was
  std::vector<float> obs(obs_.size()), act(act_.size()), next(next_.size()), rew(rew_.size()), done(done_.size());
  auto get = [&](std::vector<float>& v) {
    f.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(float)));
  };
  get(obs), get(act), get(next), get(rew), get(done);
  if (!f) throw ConfigError(bad + "cannot be read to its end");
  auto checkRows = [&](const std::vector<float>& v, int width, const char* field) {
    for (long i = 0; i < size; ++i) {
      for (int k = 0; k < width; ++k) {
        if (!std::isfinite(v[static_cast<std::size_t>(i) * width + k])) {
          throw ConfigError(bad + "holds a non-finite " + field + " in transition " + std::to_string(i) +
                            " (corrupt, or recorded from a diverged run); start the run again with --restart");
        }
      }
    }
  };
  checkRows(obs, obs_dim_, "observation");
  checkRows(act, act_dim_, "action");
  checkRows(next, obs_dim_, "next observation");
  checkRows(rew, 1, "reward");
  for (long i = 0; i < size; ++i) {
    if (done[i] != 0.0f && done[i] != 1.0f) {
      throw ConfigError(bad + "is corrupt: 'terminated' of transition " + std::to_string(i) + " is " +
                        std::to_string(done[i]) + ", not 0 or 1");
    }
  }
  obs_.swap(obs), act_.swap(act), next_.swap(next), rew_.swap(rew), done_.swap(done);
  size_ = size;
  head_ = head;
}

ReplayBuffer ReplayBuffer::fromFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f)
    throw ConfigError("transition file '" + path +
                      "' does not exist or cannot be read (write one with read_demonstrations BAG --out FILE)");
  long header[5];
  f.read(reinterpret_cast<char*>(header), sizeof(header));
  if (!f || header[0] <= 0 || header[1] <= 0 || header[2] <= 0 || header[3] < 0 || header[3] > header[0] ||
      header[0] > (1L << 32) || header[1] > (1 << 20) || header[2] > (1 << 20)) {
    throw ConfigError("transition file '" + path + "' is not a cassie_irl replay buffer (bad header)");
  }
  // the file's length before allocating: a corrupt header must not ask for terabytes
  const std::uint64_t rows = static_cast<std::uint64_t>(header[0]);
  const std::uint64_t expected =
      sizeof(header) + sizeof(float) * rows * (2 * static_cast<std::uint64_t>(header[1]) + header[2] + 2);
  const std::uint64_t length = std::filesystem::file_size(path);
  if (length != expected) {
    throw ConfigError("transition file '" + path + "' has " + std::to_string(length) + " bytes where its header (" +
                      std::to_string(header[0]) + " transitions of obs " + std::to_string(header[1]) + ", act " +
                      std::to_string(header[2]) + ") needs " + std::to_string(expected) +
                      " (truncated or corrupt; write it again with read_demonstrations BAG --out FILE)");
  }
  ReplayBuffer b(header[0], static_cast<int>(header[1]), static_cast<int>(header[2]));
  b.load(path);
  return b;
}

}  // namespace cassie_irl::rl
