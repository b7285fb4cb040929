#include "cassie_irl/rl/learner.h"

#include <yaml-cpp/yaml.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <cmath>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <numeric>
#include <random>
#include <sstream>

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
  if (t >= 3600) o << t / 3600 << "h" << std::setw(2) << std::setfill('0') << (t % 3600) / 60 << "m";
  else o << t / 60 << "m" << std::setw(2) << std::setfill('0') << t % 60 << "s";
  return o.str();
}

struct LearnerState {
  long steps = 0, episodes = 0;
  double wall_seconds = 0.0;  // over every sitting of the run, up to the last checkpoint
  std::vector<EvalResult> evals;
};

void saveState(const std::string& path, const LearnerState& st) {
  YAML::Emitter y;
  y << YAML::BeginMap << YAML::Key << "steps" << YAML::Value << st.steps << YAML::Key << "episodes"
    << YAML::Value << st.episodes << YAML::Key << "wall_seconds" << YAML::Value << st.wall_seconds << YAML::Key
    << "evals" << YAML::Value << YAML::BeginSeq;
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
    if (step <= steps) kept += line + "\n";
    else ++dropped;
  }
  in.close();
  if (dropped == 0) return;
  writeFileAtomic(path, kept);
  std::cerr << "[learner] " << path << ": dropped " << dropped << " rows logged after the checkpoint at step "
            << steps << "\n";
}

}  // namespace

TrainResult trainSac(SampleSource& source, Sac& sac, const LearnerConfig& c,
                     const std::function<EvalResult(Sac&)>& eval, const UpdateHooks* hooks,
                     const std::function<void(long steps)>& on_checkpoint) {
  if (c.out_dir.empty()) throw ConfigError("learner.out_dir must name a folder for metrics and checkpoints");
  fs::create_directories(c.out_dir);
  const int n = source.numEnvs(), od = source.obsDim(), ad = source.actDim();
  ReplayBuffer buffer(c.replay_capacity, od, ad);
  LearnerState st;
  TrainResult result;
  CheckpointStore store(c.out_dir);
  const std::string metrics_path = c.out_dir + "/metrics.csv";
  // the three files of one checkpoint, read from a generation's folder (or, for a run written by
  // an older version, from the run folder itself); throws ConfigError naming the file and the field
  auto loadCheckpoint = [&](const std::string& dir) {
    LearnerState s = loadState(dir + "/learner_state.yaml");
    sac.load(dir + "/checkpoint.pt");
    if (!sac.finite()) throw ConfigError("checkpoint '" + dir + "/checkpoint.pt' holds non-finite weights");
    buffer.load(dir + "/replay.bin");
    const long expected = std::min(s.steps, c.replay_capacity);
    if (buffer.size() != expected) {
      throw ConfigError("replay buffer '" + dir + "/replay.bin' holds " + std::to_string(buffer.size()) +
                        " transitions where the learner state's " + std::to_string(s.steps) + " steps need " +
                        std::to_string(expected));
    }
    if (c.load_extra) c.load_extra(dir);
    st = s;
  };
  const std::vector<std::string> found = runFilesIn(c.out_dir);
  if (!found.empty() && c.restart) {
    for (const std::string& f : found) fs::remove_all(fs::path(c.out_dir) / f);
    fs::remove(fs::path(c.out_dir) / "policy.pt");
    std::cerr << "[learner] --restart: removed the previous run's " << joined(found, ", ") << " in " << c.out_dir
              << "\n";
  } else if (!found.empty()) {
    const std::string holds = "'" + c.out_dir + "' holds a run (" + joined(found, ", ") + ")";
    if (!c.resume) {
      throw ConfigError(holds + " and resuming is off: pass --restart to start it over (its files are removed), "
                        "or choose another out folder");
    }
    std::vector<std::string> reasons;
    const auto gen = store.loadNewest(
        [&](const CheckpointStore::Generation& g) {
          loadCheckpoint(g.dir);
          return std::string();
        },
        &std::cerr, &reasons);
    if (gen) {
      std::cerr << "[learner] resumed from " << gen->dir << " at step " << st.steps << "\n";
      result.resumed = true;
    } else if (reasons.empty() /* no generation at all */ && fs::exists(c.out_dir + "/checkpoint.pt") &&
               fs::exists(c.out_dir + "/learner_state.yaml") && fs::exists(c.out_dir + "/replay.bin")) {
      loadCheckpoint(c.out_dir);  // the layout before checkpoint generations
      std::cerr << "[learner] resumed from " << c.out_dir << "/checkpoint.pt (an older layout; checkpoints are "
                << "written to " << store.dir() << " from now on) at step " << st.steps << "\n";
      result.resumed = true;
    } else {
      std::string missing;
      if (reasons.empty()) missing = "; it has no checkpoint (a run killed before its first one?)";
      for (const std::string& r : reasons) missing += "; " + r;
      throw ConfigError(holds + " but nothing to resume from" + missing +
                        ". Pass --restart to start it over (its files are removed), or choose another out folder");
    }
  }
  if (result.resumed && st.steps >= c.total_steps) {
    std::cerr << "[learner] the run in " << c.out_dir << " has already reached " << st.steps << " of "
              << c.total_steps << " steps; raise the step count to continue it\n";
  }
  const bool append = result.resumed && fs::exists(metrics_path);
  // rows logged after the checkpoint resumed from are logged again by this sitting: drop them
  if (append) keepMetricsUpTo(metrics_path, st.steps);
  std::ofstream csv(metrics_path, append ? std::ios::app : std::ios::trunc);
  if (!csv) throw IoError("cannot write '" + metrics_path + "': the folder is not writable");
  if (!append) {
    csv << "step,episodes,train_return,eval_return,eval_std,eval_length,q_loss,policy_loss,alpha,entropy,q_mean,"
           "samples_per_s,updates_per_s\n" << std::flush;
    checkStream(csv, metrics_path);
  }

  std::mt19937_64 rng(c.seed + static_cast<std::uint64_t>(st.steps));
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<double> actions(static_cast<std::size_t>(n) * ad), prev_obs;
  std::vector<double> episode_return(n, 0.0);
  std::deque<double> recent;
  SacMetrics metrics;
  double credit = 0.0;
  long updates_since_log = 0, steps_since_log = 0;  // updates: the count at the last log
  const auto t_start = std::chrono::steady_clock::now();
  auto t_log = t_start;
  const long first_step = st.steps;
  const double wall_before = st.wall_seconds;
  source.reset();

  // with concurrent updates: the buffer is shared under buffer_mutex, and a checkpoint takes
  // update_mutex so it never lands in the middle of a gradient step
  std::mutex buffer_mutex, update_mutex, metrics_mutex;
  std::atomic<long> shared_steps{st.steps}, sitting_updates{0};
  std::atomic<bool> stop{false};
  // set by the updater thread and by checkpoints: read under its mutex only
  std::mutex error_mutex;
  std::string learner_error;
  auto setError = [&](const std::string& e) {
    std::lock_guard<std::mutex> lock(error_mutex);
    if (learner_error.empty()) learner_error = e;
  };
  auto error = [&] {
    std::lock_guard<std::mutex> lock(error_mutex);
    return learner_error;
  };
  auto allowedUpdates = [&](long steps) {
    return static_cast<long>(std::max(0L, steps - c.update_after) * c.updates_per_step);
  };
  bool legacy_files = result.resumed && fs::exists(c.out_dir + "/checkpoint.pt");
  auto checkpoint = [&] {
    std::lock_guard<std::mutex> u(update_mutex);
    std::lock_guard<std::mutex> b(buffer_mutex);
    // never replace a good checkpoint with non-finite weights (failIfDiverged then stops the run)
    if (!sac.finite() || !hooksHealthy(hooks)) {
      setError("non-finite weights");
      return;
    }
    LearnerState now = st;
    now.wall_seconds = wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    // one generation: a failure here throws IoError and leaves the previous generations as they were
    store.write(st.steps, [&](const std::string& dir) {
      sac.save(dir + "/checkpoint.pt");
      buffer.save(dir + "/replay.bin");
      saveState(dir + "/learner_state.yaml", now);
      if (c.save_extra) c.save_extra(dir);
    });
    if (legacy_files) {  // the older layout's files, now superseded
      for (const char* f : {"checkpoint.pt", "replay.bin", "learner_state.yaml"}) fs::remove(c.out_dir + "/" + f);
      legacy_files = false;
    }
    sac.savePolicy(c.out_dir + "/policy.pt");
    if (on_checkpoint) on_checkpoint(st.steps);
  };
  auto diverged = [&](const SacMetrics& m) {
    return !std::isfinite(m.q_loss) || !std::isfinite(m.policy_loss) || !hooksHealthy(hooks);
  };
  std::thread learner;
  // an exception on the way out (a failed write, a divergence) stops and joins the updater first
  struct JoinOnExit {
    std::atomic<bool>& stop;
    std::thread& t;
    ~JoinOnExit() {
      stop = true;
      if (t.joinable()) t.join();
    }
  } join_on_exit{stop, learner};
  if (c.concurrent) {
    sac.enableActorCopy();
    learner = std::thread([&] {
      long since_sync = 0;
      while (!stop) {
        if (sitting_updates < allowedUpdates(shared_steps) - allowedUpdates(first_step)) {
          SacMetrics m;
          {
            std::lock_guard<std::mutex> u(update_mutex);
            m = sac.update(buffer, &buffer_mutex, hooks);
          }
          if (diverged(m)) {
            setError("non-finite loss");
            stop = true;
            break;
          }
          {
            std::lock_guard<std::mutex> lock(metrics_mutex);
            metrics = m;
          }
          ++sitting_updates;
          if (++since_sync >= 10) {
            sac.syncActor();
            since_sync = 0;
          }
        } else {
          std::this_thread::sleep_for(std::chrono::microseconds(200));
        }
      }
    });
  }
  auto failIfDiverged = [&] {
    const std::string e = error();
    if (!e.empty() || (!c.concurrent && diverged(metrics))) {
      stop = true;
      if (learner.joinable()) learner.join();
      const auto last = store.generations();
      throw SimulationError("SAC diverged at step " + std::to_string(st.steps) + " (" +
                            (e.empty() ? std::string("non-finite loss") : e) + "); the last good checkpoint is kept" +
                            (last.empty() ? std::string() : " at " + last.front().dir) +
                            ". Lower the learning rates or check the rewards.");
    }
  };

  while (st.steps < c.total_steps && !(c.stop_requested && c.stop_requested())) {
    // concurrent: do not run ahead of the learner by more than max_lag updates
    while (c.concurrent && !stop &&
           allowedUpdates(st.steps) - allowedUpdates(first_step) - sitting_updates > c.max_lag) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    failIfDiverged();
    prev_obs = source.obs();
    if (st.steps < c.start_steps) {
      for (double& a : actions) a = uniform(rng);
    } else {
      sac.act(prev_obs.data(), n, actions.data(), false);
    }
    source.step(actions);
    {
      std::unique_lock<std::mutex> lock(buffer_mutex, std::defer_lock);
      if (c.concurrent) lock.lock();
      for (int i = 0; i < n; ++i) {
        const bool done = source.terminated()[i] || source.truncated()[i];
        const double* next = (done ? source.finalObs().data() : source.obs().data()) + static_cast<std::size_t>(i) * od;
        buffer.add(prev_obs.data() + static_cast<std::size_t>(i) * od, actions.data() + static_cast<std::size_t>(i) * ad,
                   source.rewards()[i], next, source.terminated()[i]);
      }
    }
    for (int i = 0; i < n; ++i) {
      episode_return[i] += source.rewards()[i];
      if (source.terminated()[i] || source.truncated()[i]) {
        recent.push_back(episode_return[i]);
        if (recent.size() > 20) recent.pop_front();
        episode_return[i] = 0.0;
        ++st.episodes;
      }
    }
    st.steps += n;
    shared_steps = st.steps;
    steps_since_log += n;
    if (!c.concurrent && buffer.size() >= c.update_after) {
      credit += n * c.updates_per_step;
      while (credit >= 1.0) {
        metrics = sac.update(buffer, nullptr, hooks);
        credit -= 1.0;
        ++sitting_updates;
        failIfDiverged();
      }
    }
    const bool do_eval = c.eval_every > 0 && st.steps % c.eval_every < static_cast<long>(n);
    const bool do_log = do_eval || st.steps % c.log_every < static_cast<long>(n) || st.steps >= c.total_steps;
    EvalResult ev{st.steps, NAN, NAN, NAN};
    if (do_eval) {
      ev = eval(sac);
      ev.step = st.steps;
      st.evals.push_back(ev);
    }
    if (do_log) {
      const auto now = std::chrono::steady_clock::now();
      const double dt = std::chrono::duration<double>(now - t_log).count();
      t_log = now;
      const long updates_now = sitting_updates;
      const double ups = (updates_now - updates_since_log) / dt;
      updates_since_log = updates_now;
      SacMetrics m;
      {
        std::lock_guard<std::mutex> lock(metrics_mutex);
        m = metrics;
      }
      const double train_ret = recent.empty() ? NAN : std::accumulate(recent.begin(), recent.end(), 0.0) / recent.size();
      csv << st.steps << "," << st.episodes << "," << train_ret << "," << ev.mean_return << "," << ev.std_return << ","
          << ev.mean_length << "," << m.q_loss << "," << m.policy_loss << "," << m.alpha << ","
          << m.entropy << "," << m.q_mean << "," << steps_since_log / dt << "," << ups << "\n" << std::flush;
      checkStream(csv, metrics_path);  // a full disk stops the run with the path (the checkpoints are kept)
      if (c.progress) {
        const double elapsed = std::chrono::duration<double>(now - t_start).count();
        const double frac = double(st.steps) / c.total_steps;
        const double eta = elapsed / std::max(1e-9, double(st.steps - first_step)) * (c.total_steps - st.steps);
        const int bar = static_cast<int>(frac * 30);
        std::cerr << "\r[" << std::string(bar, '#') << std::string(30 - bar, '.') << "] " << std::setw(3)
                  << static_cast<int>(100 * frac) << "% " << st.steps << "/" << c.total_steps << "  "
                  << std::fixed << std::setprecision(0) << steps_since_log / dt << " samples/s " << ups
                  << " updates/s  return " << std::setprecision(1) << train_ret
                  << (do_eval ? "  eval " + std::to_string(ev.mean_return) : std::string()) << "  ETA "
                  << duration(eta) << "   " << std::flush;
      }
      steps_since_log = 0;
    }
    if (c.checkpoint_every > 0 && st.steps % c.checkpoint_every < static_cast<long>(n)) {
      checkpoint();
      failIfDiverged();
    }
  }
  stop = true;
  if (learner.joinable()) learner.join();
  failIfDiverged();
  if (st.steps > first_step || !result.resumed) checkpoint();  // a resumed run that had nothing to do keeps its own
  failIfDiverged();
  if (c.progress) std::cerr << "\n";
  result.steps = st.steps;
  result.updates = sac.updates();
  result.evals = st.evals;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  result.total_wall_seconds = wall_before + result.wall_seconds;
  return result;
}

}  // namespace cassie_irl::rl
