#include "cassie_irl/rl/learner.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <numeric>
#include <random>
#include <sstream>
#include <thread>
#include <utility>

#include "cassie_irl/common/checkpoint_store.h"
#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/files.h"
#include "cassie_irl/common/yaml_config.h"

namespace fs = std::filesystem;

namespace cassie_irl::rl {

VecEnvSource::VecEnvSource(env::VecEnv& vec) : vec_(vec) {
  scale_.resize(vec.actDim());
  for (int k = 0; k < vec.actDim(); ++k) scale_[k] = vec.env(0).actionScale(k);
  scaled_.resize(static_cast<std::size_t>(vec.size()) * vec.actDim());
}

void VecEnvSource::step(const std::vector<double>& actions) {
  const int a = vec_.actDim();
  for (std::size_t i = 0; i < actions.size(); ++i) scaled_[i] = actions[i] * scale_[i % a];
  vec_.step(scaled_);
}

EvalResult evaluatePolicy(Sac& sac, env::Env& env, int episodes, bool deterministic) {
  std::vector<double> obs(env.obsDim()), a(env.actDim()), scaled(env.actDim());
  std::vector<double> returns;
  double length = 0.0;
  for (int e = 0; e < episodes; ++e) {
    env.reset(obs.data());
    double ret = 0.0;
    for (;;) {
      sac.act(obs.data(), 1, a.data(), deterministic);
      for (int k = 0; k < env.actDim(); ++k) scaled[k] = a[k] * env.actionScale(k);
      const env::StepResult r = env.step(scaled.data(), obs.data());
      ret += r.reward;
      length += 1.0;
      if (r.terminated || r.truncated) break;
    }
    returns.push_back(ret);
  }
  EvalResult out;
  out.mean_return = std::accumulate(returns.begin(), returns.end(), 0.0) / episodes;
  double var = 0.0;
  for (double r : returns) var += (r - out.mean_return) * (r - out.mean_return);
  out.std_return = std::sqrt(var / episodes);
  out.mean_length = length / episodes;
  return out;
}

namespace {

std::string duration(double s) {
  std::ostringstream o;
  const long t = static_cast<long>(s);
  if (t >= 3600)
    o << t / 3600 << "h" << std::setw(2) << std::setfill('0') << (t % 3600) / 60 << "m";
  else
    o << t / 60 << "m" << std::setw(2) << std::setfill('0') << t % 60 << "s";
  return o.str();
}

struct LearnerState {
  long steps = 0, episodes = 0;
  double wall_seconds = 0.0;  // over every sitting of the run, up to the last checkpoint
  std::vector<EvalResult> evals;
};

void saveState(const std::string& path, const LearnerState& st) {
  YAML::Emitter y;
  y << YAML::BeginMap << YAML::Key << "steps" << YAML::Value << st.steps << YAML::Key << "episodes" << YAML::Value
    << st.episodes << YAML::Key << "wall_seconds" << YAML::Value << st.wall_seconds << YAML::Key << "evals"
    << YAML::Value << YAML::BeginSeq;
  for (const EvalResult& e : st.evals) {
    y << YAML::Flow << std::vector<double>{double(e.step), e.mean_return, e.std_return, e.mean_length};
  }
  y << YAML::EndSeq << YAML::EndMap;
  writeFileAtomic(path, std::string(y.c_str()) + "\n");
}

// the learner's counters, every field checked (a hand-edited or foreign file is refused by name)
LearnerState loadState(const std::string& path) {
  const YAML::Node n = loadYamlFile(path, "learner state");
  auto bad = [&](const std::string& what) { return ConfigError("learner state '" + path + "': " + what); };
  auto count = [&](const char* key) {
    long v = 0;
    try {
      v = n[key].as<long>();
    } catch (const YAML::Exception&) {
      throw bad(std::string("'") + key + "' is missing or not an integer");
    }
    if (v < 0 || v > (1L << 40)) throw bad(std::string("'") + key + "' = " + std::to_string(v) + " is out of range");
    return v;
  };
  LearnerState st;
  st.steps = count("steps");
  st.episodes = count("episodes");
  if (n["wall_seconds"]) {
    try {
      st.wall_seconds = n["wall_seconds"].as<double>();
    } catch (const YAML::Exception&) {
      throw bad("'wall_seconds' is not a number");
    }
    if (!std::isfinite(st.wall_seconds) || st.wall_seconds < 0) throw bad("'wall_seconds' must be finite and >= 0");
  }
  if (n["evals"] && !n["evals"].IsSequence()) throw bad("'evals' must be a list of [step, mean, std, length] rows");
  for (std::size_t i = 0; n["evals"] && i < n["evals"].size(); ++i) {
    std::vector<double> v;
    try {
      v = n["evals"][i].as<std::vector<double>>();
    } catch (const YAML::Exception&) {
      v.clear();
    }
    if (v.size() != 4 || !std::isfinite(v[0]) || v[0] < 0 || v[0] > double(st.steps)) {
      throw bad("evals[" + std::to_string(i) + "] must be [step <= steps, mean, std, length]");
    }
    st.evals.push_back(EvalResult{static_cast<long>(v[0]), v[1], v[2], v[3]});
  }
  return st;
}

// what a learner run leaves in its folder (the files that make it a run that must not be overwritten)
std::vector<std::string> runFilesIn(const std::string& dir) {
  std::vector<std::string> found;
  for (const char* f : {"metrics.csv", "checkpoints", "checkpoint.pt", "replay.bin", "learner_state.yaml"}) {
    if (fs::exists(fs::path(dir) / f)) found.push_back(f);
  }
  return found;
}

std::string joined(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

// rewrites a metrics CSV with its header and the rows of step <= steps (atomically: a temporary
// file renamed over it)
void keepMetricsUpTo(const std::string& path, long steps) {
  std::ifstream in(path);
  std::string line, kept;
  bool header = true;
  long dropped = 0;
  while (std::getline(in, line)) {
    if (header) {
      kept += line + "\n";
      header = false;
      continue;
    }
    long step = 0;
    try {
      step = std::stol(line.substr(0, line.find(',')));
    } catch (const std::exception&) {
      ++dropped;  // a torn last line of a killed run
      continue;
    }
    if (step <= steps)
      kept += line + "\n";
    else
      ++dropped;
  }
  in.close();
  if (dropped == 0) return;
  writeFileAtomic(path, kept);
  std::cerr << "[learner] " << path << ": dropped " << dropped << " rows logged after the checkpoint at step " << steps
            << "\n";
}

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// a run folder's checkpoints: what a start finds there (refused, removed with --restart, or
// resumed from the newest generation that loads) and each generation written
class Checkpointer {
 public:
  Checkpointer(const LearnerConfig& c, Sac& sac, ReplayBuffer& buffer, const UpdateHooks* hooks)
      : c_(c), sac_(sac), buffer_(buffer), hooks_(hooks), store_(c.out_dir) {}

  // the state to continue from: step 0 for a new run, the checkpoint's for a resumed one
  LearnerState open() {
    const std::vector<std::string> found = runFilesIn(c_.out_dir);
    if (found.empty()) return {};
    if (c_.restart) {
      for (const std::string& f : found) fs::remove_all(fs::path(c_.out_dir) / f);
      fs::remove(fs::path(c_.out_dir) / "policy.pt");
      std::cerr << "[learner] --restart: removed the previous run's " << joined(found, ", ") << " in " << c_.out_dir
                << "\n";
      return {};
    }
    const std::string holds = "'" + c_.out_dir + "' holds a run (" + joined(found, ", ") + ")";
    if (!c_.resume) {
      throw ConfigError(holds +
                        " and resuming is off: pass --restart to start it over (its files are removed), "
                        "or choose another out folder");
    }
    LearnerState st;
    std::vector<std::string> reasons;
    const auto gen = store_.loadNewest(
        [&](const CheckpointStore::Generation& g) {
          st = load(g.dir);
          return std::string();
        },
        &std::cerr, &reasons);
    if (gen) {
      std::cerr << "[learner] resumed from " << gen->dir << " at step " << st.steps << "\n";
    } else if (reasons.empty() /* no generation at all */ && legacyLayoutIn(c_.out_dir)) {
      st = load(c_.out_dir);
      legacy_files_ = true;
      std::cerr << "[learner] resumed from " << c_.out_dir << "/checkpoint.pt (an older layout; checkpoints are "
                << "written to " << store_.dir() << " from now on) at step " << st.steps << "\n";
    } else {
      std::string missing;
      if (reasons.empty()) missing = "; it has no checkpoint (a run killed before its first one?)";
      for (const std::string& r : reasons) missing += "; " + r;
      throw ConfigError(holds + " but nothing to resume from" + missing +
                        ". Pass --restart to start it over (its files are removed), or choose another out folder");
    }
    resumed_ = true;
    return st;
  }
  bool resumed() const { return resumed_; }

  // one generation holding `st`; false (nothing written) when the weights or the hooks' state are
  // not finite, so that a good checkpoint is never replaced by a diverged one. Throws IoError.
  bool write(const LearnerState& st) {
    if (!sac_.finite() || !hooksHealthy(hooks_)) return false;
    store_.write(st.steps, [&](const std::string& dir) {
      sac_.save(dir + "/checkpoint.pt");
      buffer_.save(dir + "/replay.bin");
      saveState(dir + "/learner_state.yaml", st);
      if (c_.save_extra) c_.save_extra(dir);
    });
    if (legacy_files_) {  // the older layout's files, now superseded
      for (const char* f : {"checkpoint.pt", "replay.bin", "learner_state.yaml"}) fs::remove(c_.out_dir + "/" + f);
      legacy_files_ = false;
    }
    sac_.savePolicy(c_.out_dir + "/policy.pt");
    return true;
  }

  // " at DIR" of the newest generation on disk, "" when there is none
  std::string newest() const {
    const auto g = store_.generations();
    return g.empty() ? std::string() : " at " + g.front().dir;
  }

 private:
  static bool legacyLayoutIn(const std::string& dir) {
    return fs::exists(dir + "/checkpoint.pt") && fs::exists(dir + "/learner_state.yaml") &&
           fs::exists(dir + "/replay.bin");
  }

  // the three files of one checkpoint, read from a generation's folder (or, for a run written by
  // an older version, from the run folder itself); throws ConfigError naming the file and the field
  LearnerState load(const std::string& dir) {
    LearnerState s = loadState(dir + "/learner_state.yaml");
    sac_.load(dir + "/checkpoint.pt");
    if (!sac_.finite()) throw ConfigError("checkpoint '" + dir + "/checkpoint.pt' holds non-finite weights");
    buffer_.load(dir + "/replay.bin");
    const long expected = std::min(s.steps, c_.replay_capacity);
    if (buffer_.size() != expected) {
      throw ConfigError("replay buffer '" + dir + "/replay.bin' holds " + std::to_string(buffer_.size()) +
                        " transitions where the learner state's " + std::to_string(s.steps) + " steps need " +
                        std::to_string(expected));
    }
    if (c_.load_extra) c_.load_extra(dir);
    return s;
  }

  const LearnerConfig& c_;
  Sac& sac_;
  ReplayBuffer& buffer_;
  const UpdateHooks* hooks_;
  CheckpointStore store_;
  bool resumed_ = false;
  bool legacy_files_ = false;
};

// metrics.csv (one row per log interval; a resumed run drops the rows logged after its
// checkpoint and appends) and the progress line on stderr
class MetricsLog {
 public:
  MetricsLog(const LearnerConfig& c, bool resumed, long first_step)
      : path_(c.out_dir + "/metrics.csv"), progress_(c.progress), total_(c.total_steps), first_step_(first_step) {
    const bool append = resumed && fs::exists(path_);
    if (append) keepMetricsUpTo(path_, first_step);
    csv_.open(path_, append ? std::ios::app : std::ios::trunc);
    if (!csv_) throw IoError("cannot write '" + path_ + "': the folder is not writable");
    if (!append) {
      csv_ << "step,episodes,train_return,eval_return,eval_std,eval_length,q_loss,policy_loss,alpha,entropy,q_mean,"
              "samples_per_s,updates_per_s\n"
           << std::flush;
      checkStream(csv_, path_);
    }
  }

  // one row: the rates are over the interval since the previous row (or the start)
  void write(const LearnerState& st, long updates, double train_return, const EvalResult& ev, const SacMetrics& m,
             bool evaluated) {
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(now - t_row_).count();
    const double sps = (st.steps - steps_at_row_) / dt, ups = (updates - updates_at_row_) / dt;
    t_row_ = now;
    steps_at_row_ = st.steps;
    updates_at_row_ = updates;
    csv_ << st.steps << "," << st.episodes << "," << train_return << "," << ev.mean_return << "," << ev.std_return
         << "," << ev.mean_length << "," << m.q_loss << "," << m.policy_loss << "," << m.alpha << "," << m.entropy
         << "," << m.q_mean << "," << sps << "," << ups << "\n"
         << std::flush;
    checkStream(csv_, path_);  // a full disk stops the run with the path (the checkpoints are kept)
    if (!progress_) return;
    const double frac = double(st.steps) / total_;
    const double eta = secondsSince(t_start_) / std::max(1e-9, double(st.steps - first_step_)) * (total_ - st.steps);
    const int bar = std::clamp(static_cast<int>(frac * 30), 0, 30);
    std::cerr << "\r[" << std::string(bar, '#') << std::string(30 - bar, '.') << "] " << std::setw(3)
              << static_cast<int>(100 * frac) << "% " << st.steps << "/" << total_ << "  " << std::fixed
              << std::setprecision(0) << sps << " samples/s " << ups << " updates/s  return " << std::setprecision(1)
              << train_return << (evaluated ? "  eval " + std::to_string(ev.mean_return) : std::string()) << "  ETA "
              << duration(eta) << "   " << std::flush;
  }

  void finish() const {
    if (progress_) std::cerr << "\n";
  }

 private:
  std::string path_;
  std::ofstream csv_;
  bool progress_;
  long total_, first_step_;
  std::chrono::steady_clock::time_point t_start_ = std::chrono::steady_clock::now(), t_row_ = t_start_;
  long steps_at_row_ = first_step_, updates_at_row_ = 0;
};

// the gradient steps: inline after each batch of transitions (deterministic), or on a thread of
// their own while the environments step (concurrent: the buffer shared under a mutex, the sampler
// kept within max_lag updates). The first divergence is kept as the error and ends the updates.
class Updater {
 public:
  Updater(Sac& sac, ReplayBuffer& buffer, const LearnerConfig& c, const UpdateHooks* hooks, long first_step)
      : sac_(sac), buffer_(buffer), c_(c), hooks_(hooks), first_step_(first_step), steps_(first_step) {
    if (!c.concurrent) return;
    sac.enableActorCopy();
    thread_ = std::thread([this] { loop(); });
  }
  ~Updater() { stop(); }
  Updater(const Updater&) = delete;
  Updater& operator=(const Updater&) = delete;

  // the buffer for the sampler to add to (locked while the updates run concurrently)
  std::unique_lock<std::mutex> lockBuffer() {
    std::unique_lock<std::mutex> lock(buffer_mutex_, std::defer_lock);
    if (c_.concurrent) lock.lock();
    return lock;
  }

  // the sampler has `steps` transitions in all, `n` of them new: inline, the updates now due run
  void transitionsAdded(long steps, int n) {
    steps_ = steps;
    if (c_.concurrent || buffer_.size() < c_.update_after || failed()) return;
    credit_ += n * c_.updates_per_step;
    while (credit_ >= 1.0 && !failed()) {
      record(sac_.update(buffer_, nullptr, hooks_));
      credit_ -= 1.0;
    }
  }

  // concurrent: blocks while the sampler at `steps` is more than max_lag updates ahead
  void waitWithinLag(long steps) const {
    while (c_.concurrent && !stop_ && due(steps) - updates_ > c_.max_lag) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }

  // no update runs while the returned locks are held (a checkpoint or an evaluation of the weights)
  std::pair<std::unique_lock<std::mutex>, std::unique_lock<std::mutex>> pause() {
    std::unique_lock<std::mutex> u(update_mutex_);
    std::unique_lock<std::mutex> b(buffer_mutex_);
    return {std::move(u), std::move(b)};
  }

  void fail(const std::string& e) {
    std::lock_guard<std::mutex> lock(error_mutex_);
    if (error_.empty()) error_ = e;
  }
  // the first error reported (an update's non-finite loss, a diverged checkpoint), "" while healthy
  std::string error() const {
    std::lock_guard<std::mutex> lock(error_mutex_);
    return error_;
  }
  SacMetrics latest() const {
    std::lock_guard<std::mutex> lock(metrics_mutex_);
    return metrics_;
  }
  long updates() const { return updates_; }  // in this sitting

  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

 private:
  bool failed() const { return !error().empty(); }
  // the updates this sitting owes after `steps` transitions
  long due(long steps) const { return allowed(steps) - allowed(first_step_); }
  long allowed(long steps) const {
    return static_cast<long>(std::max(0L, steps - c_.update_after) * c_.updates_per_step);
  }

  void record(const SacMetrics& m) {
    if (!std::isfinite(m.q_loss) || !std::isfinite(m.policy_loss) || !hooksHealthy(hooks_)) fail("non-finite loss");
    {
      std::lock_guard<std::mutex> lock(metrics_mutex_);
      metrics_ = m;
    }
    ++updates_;
  }

  void loop() {
    long since_sync = 0;
    while (!stop_) {
      if (updates_ >= due(steps_)) {
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        continue;
      }
      SacMetrics m;
      {
        std::lock_guard<std::mutex> u(update_mutex_);
        m = sac_.update(buffer_, &buffer_mutex_, hooks_);
      }
      record(m);
      if (failed()) break;
      if (++since_sync >= 10) {
        sac_.syncActor();
        since_sync = 0;
      }
    }
  }

  Sac& sac_;
  ReplayBuffer& buffer_;
  const LearnerConfig& c_;
  const UpdateHooks* hooks_;
  const long first_step_;
  std::atomic<long> steps_;
  std::atomic<long> updates_{0};
  std::atomic<bool> stop_{false};
  double credit_ = 0.0;  // inline: updates owed, fractional
  std::mutex buffer_mutex_, update_mutex_;
  mutable std::mutex metrics_mutex_, error_mutex_;
  SacMetrics metrics_;
  std::string error_;
  std::thread thread_;
};

// the mean of the last (up to) 20 finished training episodes' returns
class EpisodeReturns {
 public:
  explicit EpisodeReturns(int envs) : running_(envs, 0.0) {}
  // true when env i's episode ended with this step
  bool add(int i, double reward, bool done) {
    running_[i] += reward;
    if (!done) return false;
    recent_.push_back(running_[i]);
    if (recent_.size() > 20) recent_.pop_front();
    running_[i] = 0.0;
    return true;
  }
  // env i's running episode is lost (an actor group that dropped out): start it afresh
  void discard(int i) { running_[i] = 0.0; }
  double mean() const {
    return recent_.empty() ? NAN : std::accumulate(recent_.begin(), recent_.end(), 0.0) / recent_.size();
  }

 private:
  std::vector<double> running_;
  std::deque<double> recent_;
};

}  // namespace

std::uint32_t exportedVersion(const std::string& exported_yaml, std::ostream* log) {
  if (!fs::is_regular_file(exported_yaml)) return 0;
  try {
    const YAML::Node y = YAML::LoadFile(exported_yaml);
    return y["version"] ? y["version"].as<std::uint32_t>() : 0;
  } catch (const YAML::Exception& e) {
    if (log)
      *log << "[learner] warning: cannot read the version of " << exported_yaml << " (" << e.what()
           << "); versions start again from 1\n";
    return 0;
  }
}

Learner::Learner(SampleSource& source, Sac& sac, LearnerConfig config, const UpdateHooks* hooks)
    : source_(source), sac_(sac), config_(std::move(config)), hooks_(hooks) {
  if (config_.out_dir.empty()) throw ConfigError("learner.out_dir must name a folder for metrics and checkpoints");
}

TrainResult Learner::run(const Evaluate& eval, const OnCheckpoint& on_checkpoint) {
  const LearnerConfig& c = config_;
  fs::create_directories(c.out_dir);
  const int n = source_.numEnvs(), od = source_.obsDim(), ad = source_.actDim();
  ReplayBuffer buffer(c.replay_capacity, od, ad);
  Checkpointer checkpoints(c, sac_, buffer, hooks_);
  LearnerState st = checkpoints.open();
  TrainResult result;
  result.resumed = checkpoints.resumed();
  if (result.resumed && st.steps >= c.total_steps) {
    std::cerr << "[learner] the run in " << c.out_dir << " has already reached " << st.steps << " of " << c.total_steps
              << " steps; raise the step count to continue it\n";
  }
  const long first_step = st.steps;
  const double wall_before = st.wall_seconds;
  const auto t_start = std::chrono::steady_clock::now();
  MetricsLog log(c, result.resumed, first_step);
  Updater updater(sac_, buffer, c, hooks_, first_step);

  auto failIfDiverged = [&] {
    const std::string e = updater.error();
    if (e.empty()) return;
    updater.stop();
    throw SimulationError("SAC diverged at step " + std::to_string(st.steps) + " (" + e +
                          "); the last good checkpoint is kept" + checkpoints.newest() +
                          ". Lower the learning rates or check the rewards.");
  };
  long checkpointed = result.resumed ? first_step : -1;  // the step of the newest generation on disk
  auto checkpoint = [&] {
    checkpointed = st.steps;
    {
      const auto paused = updater.pause();
      LearnerState now = st;
      now.wall_seconds = wall_before + secondsSince(t_start);
      if (!checkpoints.write(now)) {
        updater.fail("non-finite weights");
      } else if (on_checkpoint) {
        on_checkpoint(st.steps);
      }
    }
    failIfDiverged();
  };

  std::mt19937_64 rng(c.seed + static_cast<std::uint64_t>(st.steps));
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<double> actions(static_cast<std::size_t>(n) * ad), prev_obs;
  EpisodeReturns returns(n);
  if (c.on_publish) {  // the networks a run starts from (fresh or resumed), before any sample
    const auto paused = updater.pause();
    c.on_publish(sac_, st.steps);
  }
  source_.reset();
  while (st.steps < c.total_steps && !(c.stop_requested && c.stop_requested())) {
    updater.waitWithinLag(st.steps);
    failIfDiverged();
    prev_obs = source_.obs();
    if (st.steps < c.start_steps) {
      for (double& a : actions) a = uniform(rng);
    } else {
      sac_.act(prev_obs.data(), n, actions.data(), false);
    }
    source_.step(actions);
    const std::vector<char>* valid = source_.valid();
    const std::vector<double>* taken = source_.actionsTaken();
    const double* acted = taken ? taken->data() : actions.data();
    auto real = [valid](int i) { return valid == nullptr || (*valid)[static_cast<std::size_t>(i)] != 0; };
    long added = 0;
    {
      const auto lock = updater.lockBuffer();
      for (int i = 0; i < n; ++i) {
        if (!real(i)) continue;
        ++added;
        const bool done = source_.terminated()[i] || source_.truncated()[i];
        const double* next = (done ? source_.finalObs() : source_.obs()).data() + static_cast<std::size_t>(i) * od;
        buffer.add(prev_obs.data() + static_cast<std::size_t>(i) * od, acted + static_cast<std::size_t>(i) * ad,
                   source_.rewards()[i], next, source_.terminated()[i]);
      }
    }
    for (int i = 0; i < n; ++i) {
      if (!real(i)) {
        returns.discard(i);
      } else if (returns.add(i, source_.rewards()[i], source_.terminated()[i] || source_.truncated()[i])) {
        ++st.episodes;
      }
    }
    if (added == 0) continue;  // every environment away this step (actor groups rejoining)
    st.steps += added;
    updater.transitionsAdded(st.steps, static_cast<int>(added));
    failIfDiverged();
    // every multiple of an interval crossed by this batch of `added` transitions
    auto crossed = [&](long every) { return every > 0 && st.steps % every < added; };
    const bool do_eval = crossed(c.eval_every);
    EvalResult ev{st.steps, NAN, NAN, NAN};
    if (do_eval) {
      ev = eval(sac_);
      ev.step = st.steps;
      st.evals.push_back(ev);
    }
    if (do_eval || crossed(c.log_every) || st.steps >= c.total_steps) {
      log.write(st, updater.updates(), returns.mean(), ev, updater.latest(), do_eval);
    }
    if (crossed(c.checkpoint_every)) checkpoint();
    if (c.on_publish && crossed(c.publish_every)) {
      const auto paused = updater.pause();
      c.on_publish(sac_, st.steps);
    }
  }
  updater.stop();
  failIfDiverged();
  // the last one, unless the loop just wrote it (or a resumed run had nothing to do)
  if (checkpointed != st.steps) checkpoint();
  log.finish();
  result.steps = st.steps;
  result.updates = sac_.updates();
  result.evals = st.evals;
  result.wall_seconds = secondsSince(t_start);
  result.total_wall_seconds = wall_before + result.wall_seconds;
  return result;
}

}  // namespace cassie_irl::rl
