// Soft Actor-Critic (Haarnoja et al. 2018) with twin critics, Polyak targets and automatic
// entropy temperature. The header is LibTorch-free (pimpl) so tools and nodes stay light.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "cassie_irl/rl/replay_buffer.h"

namespace cassie_irl::rl {

struct NetworkSizes {
  std::vector<int> hidden = {256, 256};
  std::string activation = "relu";
};

struct SacConfig {
  NetworkSizes policy, critic;
  double gamma = 0.99;
  double tau = 0.005;  // Polyak factor of the target critics
  double lr_policy = 3e-4, lr_critic = 3e-4, lr_alpha = 3e-4;
  int batch = 512;
  double init_alpha = 1.0;
  bool auto_alpha = true;  // target entropy -dim(A)
  int torch_threads = 1;
  std::string device = "cpu";  // cpu | cuda (where LibTorch has CUDA)
  // fused: the hand-derived update of src/rl/sac_fused.h (CPU; the same losses and parameters as
  // autograd's to float rounding, faster); autograd: LibTorch's autograd and optimisers (always
  // on CUDA). Checkpoints are the same files either way.
  std::string update = "fused";
  std::uint64_t seed = 0;
};

// reads the `sac:` keys of a YAML node file; every key optional; throws ConfigError
SacConfig loadSacConfig(const std::string& path, std::ostream* log = nullptr);

struct SacMetrics {
  double q_loss = 0.0, policy_loss = 0.0, alpha = 0.0, entropy = 0.0, q_mean = 0.0;
  double reward_mean = 0.0;  // of the batch's rewards (learned ones under IPMD)
  double rho = 0.0;          // the average-reward estimate used (average-reward criterion)
  double mirror_kl = 0.0;    // mean KL to the previous policy (mirror descent, eta > 0)
};

struct UpdateHooks;  // src/rl/sac_hooks.h (LibTorch, private to the learners and their tests)
// false when hooks report their own state went bad (UpdateHooks::healthy); true for none
bool hooksHealthy(const UpdateHooks* hooks);

class Sac {
 public:
  Sac(int obs_dim, int act_dim, const SacConfig& config);
  ~Sac();
  Sac(const Sac&) = delete;
  Sac& operator=(const Sac&) = delete;

  // actions in [-1, 1] for n observations (row-major), sampled or the mean
  void act(const double* obs, int n, double* actions, bool deterministic);
  // one gradient step of critics, policy and temperature on a batch drawn from the buffer; when
  // buffer_mutex is given it is held while the batch is gathered (an actor may be adding)
  SacMetrics update(const ReplayBuffer& buffer, std::mutex* buffer_mutex = nullptr, const UpdateHooks* hooks = nullptr);
  // for an actor on another thread: act() then reads a copy of the policy, refreshed by
  // syncActor(), so acting never races with an update
  void enableActorCopy();
  void syncActor();
  long updates() const;

  // everything a resumed run needs: networks, optimisers, temperature, update counter, RNG
  // states, and the config; written to path.tmp and renamed, so a crash never corrupts it.
  // Throws ConfigError when the file cannot be written, read, or holds other network shapes.
  void save(const std::string& path) const;
  void load(const std::string& path);
  // true when every weight of the policy, critics, targets and the temperature is finite
  bool finite() const;
  // the policy alone (LibTorch archive)
  void savePolicy(const std::string& path) const;
  // the deterministic policy, tanh(mean), as a cassie_irl_mlp_v1 YAML network the policy node
  // evaluates with Eigen, no LibTorch needed (control/policy_network.h); `metadata` entries are
  // written as top-level keys (e.g. observation, action_scale, provenance). Throws ConfigError
  // for an activation that format lacks (elu) or an unwritable file. With stochastic, the whole
  // actor instead: its last layer linear, the means then the raw log std (`output:
  // squashed_gaussian`), which an exploring policy node samples (actor groups, acting: local).
  void exportPolicyMlp(const std::string& path, const std::vector<std::pair<std::string, std::string>>& metadata = {},
                       bool stochastic = false) const;
  int obsDim() const;
  int actDim() const;

  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace cassie_irl::rl
