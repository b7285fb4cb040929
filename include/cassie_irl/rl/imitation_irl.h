// Stage two on Cassie: IPMD on the imitation MDP from the stage-1 expert's demonstrations, shared
// by the `train_ipmd` command (demonstrations from a transition file) and the `ipmd_trainer`
// node (from a bag, publishing the weights). ROS-free; LibTorch stays inside the .cpp.
//
// Config (config/ipmd_cassie.yaml): env_config, num_envs, env_threads, and the sac:, ipmd:,
// learner: sections of rl/sac.h, rl/ipmd.h, rl/learner.h. The agent's environment reward is
// the true r_I (never used for learning: the critics see r_theta); evaluations report it.
//
// out_dir gets, besides the learner's files: reward.pt (LibTorch, for resuming) in every
// checkpoint generation (checkpoints/<step>/), reward_mlp.yaml and policy_mlp.yaml (cassie_irl_mlp_v1, rewritten at
// every checkpoint with an increasing `version`), provenance.yaml at the end.
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>

#include "cassie_irl/rl/ipmd.h"
#include "cassie_irl/rl/learner.h"
#include "cassie_irl/rl/replay_buffer.h"
#include "cassie_irl/rl/sac.h"

namespace cassie_irl::rl {

struct ImitationIrlConfig {
  std::string config_path;
  std::string env_config = "config/imitation.yaml";
  int num_envs = 4;
  int env_threads = 1;
  SacConfig sac;
  IpmdConfig ipmd;
  LearnerConfig learner;
};

// throws ConfigError naming the file and key
ImitationIrlConfig loadImitationIrlConfig(const std::string& path, std::ostream* log = nullptr);

// one set of weights written at a checkpoint
struct IrlCheckpoint {
  long steps = 0;
  std::uint32_t version = 0;
  std::string reward_file, policy_file;  // cassie_irl_mlp_v1
};

struct ImitationIrlResult {
  TrainResult train;
  EvalResult final_eval;  // 10 episodes, true r_I
  long demonstrations = 0;
};

// trains (resuming from out_dir when the config says so); on_checkpoint is called after each set
// of weights is written. `command` goes into provenance.yaml. Throws ConfigError / InvalidArgument
// for unusable demonstrations (empty, other sizes, non-finite), SimulationError when training
// diverges (the last good checkpoint and weights are kept).
// `source`: where the agent's samples come from; nullptr = num_envs in-process environments (a
// graph::GraphSource plays the same MDP through the ROS graph).
ImitationIrlResult trainImitationIrl(const ImitationIrlConfig& config, const ReplayBuffer& demonstrations,
                                     const std::string& command,
                                     const std::function<void(const IrlCheckpoint&)>& on_checkpoint = {},
                                     SampleSource* source = nullptr);

}  // namespace cassie_irl::rl
