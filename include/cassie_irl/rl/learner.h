// The learner loop shared by SAC and IPMD: samples from a SampleSource into a replay
// buffer, updates at a configured update-to-data ratio, evaluates, logs metrics to CSV and the
// console (progress bar, ETA), checkpoints in whole generations and resumes from the newest
// complete one. Every write is checked: a full disk or an unwritable folder stops the run with
// the path (IoError), the previous checkpoints intact.
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "cassie_irl/env/vec_env.h"
#include "cassie_irl/rl/sac.h"

namespace cassie_irl::rl {

// where transitions come from: in-process environments (VecEnvSource) or, through the ROS
// graph, a stream of states and PD targets (the sac_trainer node)
class SampleSource {
 public:
  virtual ~SampleSource() = default;
  virtual int numEnvs() const = 0;
  virtual int obsDim() const = 0;
  virtual int actDim() const = 0;
  virtual void reset() = 0;
  // policy outputs in [-1, 1], numEnvs x actDim
  virtual void step(const std::vector<double>& actions) = 0;
  virtual const std::vector<double>& obs() const = 0;
  virtual const std::vector<double>& finalObs() const = 0;
  virtual const std::vector<double>& rewards() const = 0;
  virtual const std::vector<char>& terminated() const = 0;
  virtual const std::vector<char>& truncated() const = 0;
  // which environments' transitions of the last step are real (1) and go into the buffer: a
  // source whose environments come and go (graph::GroupsSource: actor groups that die and rejoin)
  // marks the others 0, and the learner skips them and does not count them as samples.
  // nullptr (the default): every environment's transition is real
  virtual const std::vector<char>* valid() const { return nullptr; }
  // the actions the environments really took in the last step (numEnvs x actDim, in [-1, 1]) when
  // they are not the learner's: actors that act for themselves (graph::GroupsSource with acting
  // local: each group's policy node samples the published actor); the learner stores these.
  // nullptr (the default): the learner's own actions were taken
  virtual const std::vector<double>* actionsTaken() const { return nullptr; }
};

// the fast path: a VecEnv on worker threads, actions scaled to each env's units
class VecEnvSource : public SampleSource {
 public:
  explicit VecEnvSource(env::VecEnv& vec);
  int numEnvs() const override { return vec_.size(); }
  int obsDim() const override { return vec_.obsDim(); }
  int actDim() const override { return vec_.actDim(); }
  void reset() override { vec_.reset(); }
  void step(const std::vector<double>& actions) override;
  const std::vector<double>& obs() const override { return vec_.obs(); }
  const std::vector<double>& finalObs() const override { return vec_.finalObs(); }
  const std::vector<double>& rewards() const override { return vec_.rewards(); }
  const std::vector<char>& terminated() const override { return vec_.terminated(); }
  const std::vector<char>& truncated() const override { return vec_.truncated(); }

 private:
  env::VecEnv& vec_;
  std::vector<double> scale_, scaled_;
};

struct LearnerConfig {
  long total_steps = 100000;      // environment transitions
  long start_steps = 5000;        // uniform random actions before the policy acts
  long update_after = 1000;       // transitions in the buffer before the first update
  double updates_per_step = 1.0;  // update-to-data ratio
  long replay_capacity = 1000000;
  long eval_every = 10000;
  int eval_episodes = 5;
  long checkpoint_every = 50000;
  long log_every = 2000;
  // metrics.csv, policy.pt and checkpoints/<step>/ (checkpoint.pt, replay.bin, learner_state.yaml
  // and MANIFEST.yaml, the newest two generations kept; common/checkpoint_store.h)
  std::string out_dir;
  // continue from out_dir's newest complete checkpoint (falling back to the previous generation
  // when the newest is damaged). A folder holding a run with nothing to resume from, or any run
  // with resume off, is refused unless restart is set, which removes the run's files first.
  bool resume = true;
  bool restart = false;
  bool progress = true;  // progress bar on stderr
  // updates on their own thread while the environments step (sampling never waits for a
  // gradient step); the update-to-data ratio is kept within max_lag updates. Not bit-
  // reproducible; false runs sampling and updates in turn, deterministically.
  bool concurrent = false;
  long max_lag = 200;
  std::uint64_t seed = 0;
  // polled once per iteration (not from YAML): true ends the run early with a checkpoint, as
  // the end of total_steps does (Ctrl-C in train_sac / train_ipmd / ipmd_trainer)
  std::function<bool()> stop_requested;
  // more state kept in each checkpoint generation (not from YAML; IPMD: its reward network):
  // save_extra writes its files into the generation's folder, load_extra reads them back on resume
  // and throws ConfigError when they are unusable (the previous generation is tried then)
  std::function<void(const std::string&dir)> save_extra, load_extra;
  // called before the first sample and every publish_every samples (not from YAML; 0: only then)
  // with the updates paused, so that it may read the networks: sac_trainer publishes the actor for
  // actor groups that act themselves
  long publish_every = 0;
  std::function<void(const Sac& sac, long steps)> on_publish;
};

// reads the `learner:` keys of a YAML file; every key optional; throws ConfigError
LearnerConfig loadLearnerConfig(const std::string& path, std::ostream* log = nullptr);

struct EvalResult {
  long step = 0;
  double mean_return = 0.0, std_return = 0.0, mean_length = 0.0;
};

// runs `episodes` episodes of the policy (mean action when deterministic) on env
EvalResult evaluatePolicy(Sac& sac, env::Env& env, int episodes, bool deterministic = true);

struct TrainResult {
  long steps = 0;
  long updates = 0;
  double wall_seconds = 0.0;        // this sitting
  double total_wall_seconds = 0.0;  // every sitting of the run (resumes included)
  std::vector<EvalResult> evals;
  bool resumed = false;
};

// the `version` of a network a run exported before (policy_mlp.yaml, reward_mlp.yaml), so that the
// versions a trainer publishes keep rising over the sittings of a run; 0 when the file is missing,
// and 0 with a warning on log when it cannot be read
std::uint32_t exportedVersion(const std::string& exported_yaml, std::ostream* log);

// One training run: transitions from a SampleSource into a replay buffer, SAC updates (with the
// hooks IPMD adds) at the configured update-to-data ratio, an evaluation every eval_every steps,
// a metrics log and checkpoints. Used by train_sac, sac_trainer, IPMD (rl/imitation_irl.h,
// rl/pendulum_irl.h) and the adaptation runs. Its parts (learner.cpp): the Checkpointer (a run
// folder's generations: refuse, restart or resume from the newest good one; write one), the
// MetricsLog (metrics.csv, cut back to the checkpoint on resume; the progress line) and the
// Updater (the updates inline, or on their own thread within max_lag; divergence reported once).
class Learner {
 public:
  using Evaluate = std::function<EvalResult(Sac&)>;
  using OnCheckpoint = std::function<void(long steps)>;

  // source, sac and hooks must outlive the learner
  Learner(SampleSource& source, Sac& sac, LearnerConfig config, const UpdateHooks* hooks = nullptr);

  // trains until config.total_steps transitions (or stop_requested); `eval` is called every
  // eval_every steps and `on_checkpoint` after each checkpoint is written (with the updates
  // paused). Throws SimulationError, keeping the last good checkpoint, when an update produces
  // non-finite values or the weights (or the hooks' own state) are not finite when a checkpoint
  // is due; IoError naming the path when a write fails; ConfigError when the out folder holds a
  // run it may not resume.
  TrainResult run(const Evaluate& eval, const OnCheckpoint& on_checkpoint = {});

  const LearnerConfig& config() const { return config_; }

 private:
  SampleSource& source_;
  Sac& sac_;
  LearnerConfig config_;
  const UpdateHooks* hooks_;
};

}  // namespace cassie_irl::rl
