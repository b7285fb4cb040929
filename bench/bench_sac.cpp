// SAC cost on this machine, in one run: one update at batch 512 with the paper's sizes (ms), its
// FLOPs over the measured sgemm throughput (efficiency), an IPMD update against it (ratio),
// batch-1 policy inference (us), and
// end-to-end training throughput on Cassie (samples/s, updates/s) with the share of time in
// simulation vs learning; then the update against the Python PyTorch reference
// (bench/sac_update_reference.py, the same update in plain PyTorch) at batch 256 and 512 with
// 1 and 2 torch threads, the two measured in alternating rounds in one run.
//
//   bench_sac [--updates N] [--threads T] [--reference | --no-reference] [--rounds R] [--python PATH]
//   bench_sac --loop N [--threads T]   (the fused update alone, for a profiler)
#include <malloc.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <numeric>
#include <random>
#include <sstream>
#include <thread>

#include <torch/torch.h>

#include "bench_record.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/rl/ipmd.h"
#include "cassie_irl/rl/learner.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;
using Clock = std::chrono::steady_clock;

namespace {

constexpr const char* kUsage =
    "usage: bench_sac [--updates N] [--threads T] [--reference | --no-reference] [--rounds R] [--python PATH]\n"
    "                 [--out FILE.yaml] | --loop N [--threads T]\n"
    "  --updates N     timed updates per figure (default 200); with the reference, per side and\n"
    "                  configuration, split over the rounds\n"
    "  --threads T     torch threads of the figures before the reference table (default 1)\n"
    "  --reference     print only the table of the C++ update against the Python PyTorch reference\n"
    "                  (bench/sac_update_reference.py under the package root): batch 256 and 512,\n"
    "                  1 and 2 threads, C++ and PyTorch alternating round by round, medians per\n"
    "                  update, their ratio and the sgemm bound; without python3 + torch the PyTorch\n"
    "                  columns are skipped with a line saying why and the C++ figures still print.\n"
    "                  By default the table follows the other figures\n"
    "  --no-reference  the figures without the reference table\n"
    "  --rounds R      alternating rounds of the reference table (default 4)\n"
    "  --python PATH   the interpreter of the reference (default /usr/bin/python3, Debian's\n"
    "                  python3-torch, then python3 on PATH)\n"
    "  --out FILE.yaml every figure also to this file (bench/bench_record.h; docs/bench/ for the report)\n"
    "  --loop N        only N fused SAC updates (batch 512) and their median, for a profiler:\n"
    "                  perf record --call-graph dwarf -D 1500 bench_sac --loop 300\n";

// glibc's mmap and trim thresholds, as train_sac sets them: big blocks stay mapped between updates
constexpr int kMallocThreshold = 256 * 1024 * 1024;

double seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// multiply-adds x 2 of one forward pass of an MLP with the given layer widths
double mlpFlops(int batch, const std::vector<int>& widths) {
  double f = 0.0;
  for (std::size_t i = 0; i + 1 < widths.size(); ++i) f += 2.0 * batch * widths[i] * widths[i + 1];
  return f;
}

// FLOPs of one SAC update as PyTorch's reference executes it: target (policy + 2 Q forward),
// critic step (2 Q forward, weight gradients, input gradients below the first layer), policy step
// (policy and 2 Q forward; the critics' weight and input gradients, as their parameters require
// grad; the policy's weight gradients and input gradients below its first layer). No gradient of
// the observations is formed: they require none.
double sacUpdateFlops(int batch, int obs, int act) {
  const double f_pol = mlpFlops(batch, {obs, 256, 256, 2 * act});
  const double f_q = mlpFlops(batch, {obs + act, 256, 256, 1});
  const double first_q = mlpFlops(batch, {obs + act, 256}), first_pol = mlpFlops(batch, {obs, 256});
  return (f_pol + 2 * f_q) + 2 * (3 * f_q - first_q) + (3 * f_pol - first_pol + 6 * f_q);
}

// the FLOPs the fused update executes: the same less the critics' weight gradients of the policy
// step (autograd forms them and the next critic step discards them) and the critics' input
// gradient for the observation columns there
double fusedUpdateFlops(int batch, int obs, int act) {
  const double f_q = mlpFlops(batch, {obs + act, 256, 256, 1});
  const double first_in = mlpFlops(batch, {obs + act, 256}), first_act = mlpFlops(batch, {act, 256});
  return sacUpdateFlops(batch, obs, act) - 2 * f_q - 2 * (first_in - first_act);
}

// sgemm throughput (GFLOP/s) of the shape that dominates an update at this batch
double sgemmGflops(int batch, int reps) {
  torch::Tensor a = torch::randn({batch, 256}), b = torch::randn({256, 256});
  for (int i = 0; i < 20; ++i) torch::mm(a, b);
  const auto t0 = Clock::now();
  for (int i = 0; i < reps; ++i) torch::mm(a, b);
  return reps * 2.0 * batch * 256 * 256 / seconds(t0) / 1e9;
}

// the buffer the update benchmarks sample: normal observations and rewards, tanh-normal actions
void fillRandom(rl::ReplayBuffer& buffer, int rows, int obs, int act) {
  std::mt19937 rng(0);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> o(obs), n(obs), u(act);
  for (int i = 0; i < rows; ++i) {
    for (double& v : o) v = g(rng);
    for (double& v : n) v = g(rng);
    for (double& v : u) v = std::tanh(g(rng));
    buffer.add(o.data(), u.data(), g(rng), n.data(), false);
  }
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}
double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / v.size();
}

// bench/sac_update_reference.py --serve as a child process: "measure B T N W" requests on its
// stdin, one result line each on its stdout
class PythonReference {
 public:
  ~PythonReference() { stop(); }

  // starts the first interpreter that imports torch; false with why() saying what each one said
  bool start(const std::vector<std::string>& pythons, const std::string& script) {
    if (!std::filesystem::exists(script)) {
      why_ = "the script " + script + " does not exist";
      return false;
    }
    for (const std::string& python : pythons) {
      if (spawn(python, script)) return true;
    }
    return false;
  }

  // per-update times (ms) of n updates after `warmup`; empty (and why() set) on failure
  // kind: "sac", or "ipmdK" (IPMD with a reward step every K updates)
  std::vector<double> measure(int batch, int threads, int n, int warmup, const std::string& kind = "sac") {
    std::vector<double> times;
    if (std::fprintf(to_, "measure %d %d %d %d %s\n", batch, threads, n, warmup, kind.c_str()) < 0 ||
        std::fflush(to_) != 0) {
      why_ = "the reference process stopped reading";
      return times;
    }
    const std::string reply = readLine();
    const std::size_t at = reply.find(" times=");
    if (reply.rfind("reference_update_ms", 0) != 0 || at == std::string::npos) {
      why_ = "the reference answered '" + reply + "'";
      return times;
    }
    std::istringstream in(reply.substr(at + 7));
    for (std::string t; std::getline(in, t, ',');) times.push_back(std::stod(t));
    return times;
  }

  const std::string& why() const { return why_; }
  const std::string& version() const { return version_; }
  const std::string& python() const { return python_; }

 private:
  bool spawn(const std::string& python, const std::string& script) {
    int to[2], from[2];
    if (pipe(to) != 0 || pipe(from) != 0) {
      why_ += (why_.empty() ? "" : "; ") + std::string("pipe: ") + std::strerror(errno);
      return false;
    }
    pid_ = fork();
    if (pid_ == 0) {
      dup2(to[0], 0), dup2(from[1], 1), dup2(from[1], 2);
      close(to[0]), close(to[1]), close(from[0]), close(from[1]);
      execlp(python.c_str(), python.c_str(), script.c_str(), "--serve", static_cast<char*>(nullptr));
      std::printf("skip: cannot run %s: %s\n", python.c_str(), std::strerror(errno));
      std::fflush(stdout);
      _exit(127);
    }
    close(to[0]), close(from[1]);
    to_ = fdopen(to[1], "w"), from_ = fdopen(from[0], "r");
    const std::string hello = readLine();
    if (hello.rfind("ready", 0) == 0) {
      python_ = python;
      version_ = hello.substr(hello.find('=') + 1);
      return true;
    }
    const std::string said = hello.rfind("skip: ", 0) == 0 ? hello.substr(6) : hello;
    why_ += (why_.empty() ? "" : "; ") + (said.empty() ? python + " exited without a word" : said);
    stop();
    return false;
  }

  std::string readLine() {
    char* line = nullptr;
    std::size_t size = 0;
    const ssize_t got = getline(&line, &size, from_);
    std::string s = got > 0 ? std::string(line, got) : std::string();
    std::free(line);
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    return s;
  }

  // closing its stdin ends the script's request loop
  void stop() {
    if (to_) std::fclose(to_);
    if (from_) std::fclose(from_);
    to_ = from_ = nullptr;
    if (pid_ > 0) waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

  pid_t pid_ = -1;
  FILE* to_ = nullptr;
  FILE* from_ = nullptr;
  std::string why_, version_, python_;
};

// the C++ update against the Python reference at batch 256 and 512, 1 and 2 threads: each round
// measures every configuration on both sides (which side goes first alternates round by round), so
// machine load falls on both alike; medians over all rounds' per-update times
void referenceTable(int updates, int rounds, const std::string& python_flag, bench::Record& record) {
  const int obs = env::kObsDim, act = env::kActDim;
  const std::vector<int> batches = {256, 512}, thread_counts = {1, 2};
  const int per_round = std::max(1, updates / rounds), warmup = 10, rewarm = 2;
  signal(SIGPIPE, SIG_IGN);

  std::vector<std::string> pythons;
  if (!python_flag.empty())
    pythons.push_back(python_flag);
  else {
    if (std::filesystem::exists("/usr/bin/python3")) pythons.push_back("/usr/bin/python3");
    pythons.push_back("python3");
  }
  const std::string script = sim::resolvePackagePath("bench/sac_update_reference.py");
  // the reference runs with the allocator settings main() gives this process (and train_sac
  // itself): without them glibc maps and unmaps every large tensor, and PyTorch's batch-512 update
  // swings between 24 and 34 ms on page faults
  const std::string threshold = std::to_string(kMallocThreshold);
  setenv("MALLOC_MMAP_THRESHOLD_", threshold.c_str(), 1);
  setenv("MALLOC_TRIM_THRESHOLD_", threshold.c_str(), 1);
  PythonReference ref;
  bool have_ref = ref.start(pythons, script);
  std::cout << "SAC update against the Python PyTorch reference (" << script << "): obs " << obs << ", act " << act
            << ", MLPs 256x256 relu, " << rounds << " rounds x " << per_round
            << " updates per side and configuration, sides alternating; medians per update; both processes "
            << "with glibc's mmap and trim thresholds at " << (kMallocThreshold >> 20) << " MiB\n";
  if (have_ref) {
    std::cout << "  reference: " << ref.python() << ", torch " << ref.version() << "\n";
    record.note("reference", ref.python() + ", torch " + ref.version());
  } else {
    std::cout << "  PyTorch reference skipped: " << ref.why() << "\n";
    record.note("reference", "skipped: " + ref.why());
  }

  // the reference's per-update times into `into` (nothing once it has stopped)
  auto referenceTimes = [&](int batch, int threads, int n, int w, const std::string& kind, std::vector<double>& into) {
    if (!have_ref) return;
    const std::vector<double> t = ref.measure(batch, threads, n, w, kind);
    if (t.empty()) {
      std::cout << "  PyTorch reference stopped: " << ref.why() << "\n";
      have_ref = false;
    }
    into.insert(into.end(), t.begin(), t.end());
  };
  // both sides of one configuration in one round, which one first alternating round by round; a
  // pause between the sides lets the other process's idle OpenMP threads stop spinning
  auto bothSides = [](std::size_t round_and_cell, const std::function<void()>& cpp, const std::function<void()>& py) {
    const bool cpp_first = round_and_cell % 2 == 0;
    (cpp_first ? cpp : py)();
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    (cpp_first ? py : cpp)();
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  };
  rl::ReplayBuffer buffer(20000, obs, act);
  fillRandom(buffer, 20000, obs, act);
  // per batch: the fused update (the default) and the autograd one (the update before issue 16)
  std::vector<std::unique_ptr<rl::Sac>> sacs, plain_sacs;
  for (int b : batches) {
    rl::SacConfig sc;
    sc.batch = b;
    sacs.push_back(std::make_unique<rl::Sac>(obs, act, sc));
    sc.update = "autograd";
    plain_sacs.push_back(std::make_unique<rl::Sac>(obs, act, sc));
  }
  struct Cell {
    int batch, threads;
    std::vector<double> gflops, cpp, plain, py;
  };
  std::vector<Cell> cells;
  for (int b : batches) {
    for (int t : thread_counts) cells.push_back({b, t, {}, {}, {}, {}});
  }

  for (int r = 0; r < rounds; ++r) {
    for (std::size_t k = 0; k < cells.size(); ++k) {
      Cell& c = cells[k];
      rl::Sac& sac = *sacs[c.batch == batches[0] ? 0 : 1];
      rl::Sac& plain_sac = *plain_sacs[c.batch == batches[0] ? 0 : 1];
      const int w = r == 0 ? warmup : rewarm;
      // the sgemm rate in every round too (about 32 GFLOP), so that it sees the same load
      at::set_num_threads(c.threads);
      c.gflops.push_back(sgemmGflops(c.batch, 250000 / c.batch));
      // the two C++ updates interleaved update by update, so that they see the same load
      std::function<void()> cpp = [&] {
        at::set_num_threads(c.threads);
        for (int i = 0; i < w; ++i) sac.update(buffer), plain_sac.update(buffer);
        for (int i = 0; i < per_round; ++i) {
          auto t0 = Clock::now();
          sac.update(buffer);
          c.cpp.push_back(seconds(t0) * 1e3);
          t0 = Clock::now();
          plain_sac.update(buffer);
          c.plain.push_back(seconds(t0) * 1e3);
        }
      };
      bothSides(r + k, cpp, [&] { referenceTimes(c.batch, c.threads, per_round, w, "sac", c.py); });
    }
  }

  std::cout << "  batch  threads  sgemm GFLOP/s  bound ms  fused ms (mean)  autograd ms  PyTorch ms (mean)"
               "  fused/PyTorch  autograd/PyTorch  fused/autograd  % sgemm: fused (own FLOPs)  autograd  PyTorch"
               "  fused % of T x 1-thread sgemm\n";
  for (const Cell& c : cells) {
    const double flops = sacUpdateFlops(c.batch, obs, act), own = fusedUpdateFlops(c.batch, obs, act);
    const double gflops = median(c.gflops), bound = flops / (gflops * 1e9) * 1e3;
    // the stricter bound with T threads: T one-thread sgemms side by side (the fused update's tasks
    // each run single-threaded GEMMs, which beat one sgemm split over the threads)
    double single = 0.0;
    for (const Cell& o : cells)
      if (o.batch == c.batch && o.threads == 1) single = median(o.gflops);
    const double side_by_side = single > 0.0 ? flops / (c.threads * single * 1e9) * 1e3 : 0.0;
    const double cpp = median(c.cpp), plain = median(c.plain), py = median(c.py);
    std::ostringstream line;
    line << std::fixed << std::setw(7) << c.batch << std::setw(9) << c.threads << std::setprecision(1) << std::setw(15)
         << gflops << std::setprecision(2) << std::setw(10) << bound << std::setw(9) << cpp << " (" << std::setw(6)
         << mean(c.cpp) << ")" << std::setw(13) << plain;
    if (!c.py.empty()) {
      line << std::setw(11) << py << " (" << std::setw(6) << mean(c.py) << ")" << std::setw(15) << cpp / py
           << std::setw(18) << plain / py;
    } else {
      line << std::setw(20) << "-" << std::setw(15) << "-" << std::setw(18) << "-";
    }
    line << std::setw(16) << cpp / plain << std::setprecision(0) << std::setw(14) << 100.0 * bound / cpp << "% ("
         << 100.0 * own / (gflops * 1e9) * 1e3 / cpp << "%)" << std::setw(9) << 100.0 * bound / plain << "%";
    if (!c.py.empty())
      line << std::setw(8) << 100.0 * bound / py << "%";
    else
      line << std::setw(9) << "-";
    if (side_by_side > 0.0) line << std::setw(29) << 100.0 * side_by_side / cpp << "%";
    std::cout << line.str() << "\n";
    const std::string key = "sac_b" + std::to_string(c.batch) + "_t" + std::to_string(c.threads) + "_";
    record.figure(key + "sgemm_gflops", gflops, "GFLOP/s");
    record.figure(key + "bound_ms", bound, "ms");
    record.figure(key + "fused_ms", cpp, "ms (median)");
    record.figure(key + "autograd_ms", plain, "ms (median)");
    if (!c.py.empty()) {
      record.figure(key + "pytorch_ms", py, "ms (median)");
      record.figure(key + "fused_over_pytorch", cpp / py, "x (aim <= 0.75)");
    }
    record.figure(key + "fused_percent_of_sgemm_bound", 100.0 * bound / cpp, "% (aim >= 70)");
    if (side_by_side > 0.0) {
      record.figure(key + "side_by_side_bound_ms", side_by_side, "ms (threads x the one-thread sgemm rate)");
      record.figure(key + "fused_percent_of_side_by_side_bound", 100.0 * side_by_side / cpp, "%");
    }
  }
  std::cout << "  bound = the update's " << std::setprecision(2) << std::fixed << sacUpdateFlops(512, obs, act) / 1e9
            << " GFLOP (batch 512; half at 256) at the sgemm rate "
            << "of batch x 256 x 256 with that thread count (median of the rounds); % sgemm = bound / measured; "
            << "T x 1-thread sgemm: the bound at T times the one-thread rate; "
            << "the fused update executes " << std::setprecision(2) << fusedUpdateFlops(512, obs, act) / 1e9
            << " GFLOP of them at batch 512 (its own FLOPs in brackets)\n";

  // IPMD (IpmdConfig's defaults: r_theta 256x256 on (s, a) in the average-reward target, a reward
  // step on the batch and 512 expert transitions every K updates) at batch 512, the same rounds
  rl::ReplayBuffer expert(20000, obs, act);
  fillRandom(expert, 20000, obs, act);
  struct IpmdCell {
    int every, threads;
    std::vector<double> fused, plain, py;
  };
  std::vector<IpmdCell> ipmd_cells;
  for (int every : {1, 10}) {
    for (int t : thread_counts) ipmd_cells.push_back({every, t, {}, {}, {}});
  }
  std::vector<std::unique_ptr<rl::Ipmd>> ipmds;  // per cell: the fused learner's, then the autograd one's
  for (std::size_t k = 0; k < ipmd_cells.size(); ++k) {
    rl::IpmdConfig ic;
    ic.reward_every = ipmd_cells[k].every;
    ic.reward_batch = 512;
    ipmds.push_back(std::make_unique<rl::Ipmd>(obs, act, ic, expert));
    ic.update = "autograd";  // the autograd column: SAC and the reward network both through autograd
    ipmds.push_back(std::make_unique<rl::Ipmd>(obs, act, ic, expert));
  }
  for (int r = 0; r < rounds; ++r) {
    for (std::size_t k = 0; k < ipmd_cells.size(); ++k) {
      IpmdCell& c = ipmd_cells[k];
      const int w = r == 0 ? warmup : rewarm;
      rl::Sac& fused = *sacs[1];
      rl::Sac& plain = *plain_sacs[1];
      const std::function<void()> cpp = [&] {
        at::set_num_threads(c.threads);
        for (int i = 0; i < w; ++i) {
          fused.update(buffer, nullptr, &ipmds[2 * k]->hooks());
          plain.update(buffer, nullptr, &ipmds[2 * k + 1]->hooks());
        }
        for (int i = 0; i < per_round; ++i) {
          auto t0 = Clock::now();
          fused.update(buffer, nullptr, &ipmds[2 * k]->hooks());
          c.fused.push_back(seconds(t0) * 1e3);
          t0 = Clock::now();
          plain.update(buffer, nullptr, &ipmds[2 * k + 1]->hooks());
          c.plain.push_back(seconds(t0) * 1e3);
        }
      };
      bothSides(r + k, cpp,
                [&] { referenceTimes(512, c.threads, per_round, w, "ipmd" + std::to_string(c.every), c.py); });
    }
  }
  std::cout << "  IPMD update, batch 512 (the reference's Ipmd: the same hooks in PyTorch)\n"
            << "  reward step every  threads  fused ms  autograd ms  PyTorch ms  fused/PyTorch  autograd/PyTorch  "
               "fused/autograd\n";
  for (const IpmdCell& c : ipmd_cells) {
    const double f = median(c.fused), p = median(c.plain), py = median(c.py);
    std::ostringstream line;
    line << std::fixed << std::setprecision(2) << std::setw(19) << c.every << std::setw(9) << c.threads << std::setw(10)
         << f << std::setw(13) << p;
    if (!c.py.empty())
      line << std::setw(12) << py << std::setw(15) << f / py << std::setw(18) << p / py;
    else
      line << std::setw(12) << "-" << std::setw(15) << "-" << std::setw(18) << "-";
    line << std::setw(16) << f / p;
    std::cout << line.str() << "\n";
    const std::string key = "ipmd_every" + std::to_string(c.every) + "_t" + std::to_string(c.threads) + "_";
    record.figure(key + "fused_ms", f, "ms (median, batch 512)");
    record.figure(key + "autograd_ms", p, "ms (median, batch 512)");
    if (!c.py.empty()) {
      record.figure(key + "pytorch_ms", py, "ms (median, batch 512)");
      record.figure(key + "fused_over_pytorch", f / py, "x (aim <= 0.75)");
    }
  }
}

// the concurrent learner against the bound its two threads set (issue 16, deliverable 3)
void concurrentEndToEnd(int batch, const std::string& update, bench::Record& record) {
  const int obs = env::kObsDim, act = env::kActDim, envs = 4;
  const double ratio = 0.25;
  env::ImitationEnvConfig ec = env::loadImitationEnvConfig(sim::resolvePath("config/imitation.yaml"));
  rl::SacConfig sc;
  sc.batch = batch;
  sc.update = update;
  // t_sample: stepping the 4 environments and the policy acting for them, on this thread alone
  double t_sample = 0.0, t_update = 0.0;
  {
    env::VecEnv vec(ec, envs, 1);
    rl::VecEnvSource source(vec);
    rl::Sac sac(obs, act, sc);
    sac.enableActorCopy();
    source.reset();
    std::vector<double> actions(envs * act);
    long samples = 0;
    const auto t0 = Clock::now();
    while (seconds(t0) < 10.0) {
      sac.act(source.obs().data(), envs, actions.data(), false);
      source.step(actions);
      samples += envs;
    }
    t_sample = seconds(t0) / samples;
    // t_update: the update alone, on a buffer of these transitions' size
    rl::ReplayBuffer buffer(20000, obs, act);
    fillRandom(buffer, 20000, obs, act);
    for (int i = 0; i < 10; ++i) sac.update(buffer);
    const auto t1 = Clock::now();
    const int n = 200;
    for (int i = 0; i < n; ++i) sac.update(buffer);
    t_update = seconds(t1) / n;
  }
  const double bound = 1.0 / std::max(t_sample, t_update * ratio);
  // the learner itself: the rate between the evaluation calls after the warm-up
  env::VecEnv vec(ec, envs, 1);
  rl::VecEnvSource source(vec);
  rl::Sac sac(obs, act, sc);
  rl::LearnerConfig lc;
  lc.total_steps = 14000;
  lc.start_steps = 2000;
  lc.update_after = 2000;
  lc.updates_per_step = ratio;
  lc.replay_capacity = 100000;
  lc.eval_every = 2000;
  lc.checkpoint_every = 1000000;
  lc.log_every = 1000000;
  lc.concurrent = true;
  lc.max_lag = 200;
  lc.out_dir = "/tmp/cassie_irl_bench_sac_e2e";
  lc.resume = false;
  lc.restart = true;
  lc.progress = false;
  std::vector<std::pair<Clock::time_point, long>> marks;
  const auto t_run = Clock::now();
  rl::Learner(source, sac, lc).run([&](rl::Sac& s) {
    marks.emplace_back(Clock::now(), s.updates());
    return rl::EvalResult{};
  });
  const double total = seconds(t_run);
  std::filesystem::remove_all(lc.out_dir);
  // marks at 2000, 4000, ..., 14000 steps: the rate from 4000 on (updates running, the policy acting)
  const std::size_t first = 1;
  double rate = 0.0, update_rate = 0.0;
  if (marks.size() > first + 1) {
    const double dt = std::chrono::duration<double>(marks.back().first - marks[first].first).count();
    rate = (marks.size() - 1 - first) * 2000.0 / dt;
    update_rate = (marks.back().second - marks[first].second) / dt;
  }
  std::cout << "  concurrent end to end, " << update << " update (4 envs acting on one thread, updates on another, "
            << std::setprecision(2) << ratio << " updates per sample, batch " << batch << "): t_sample "
            << std::setprecision(2) << t_sample * 1e3 << " ms (" << std::setprecision(0) << 1.0 / t_sample
            << " samples/s alone), t_update " << std::setprecision(2) << t_update * 1e3 << " ms ("
            << std::setprecision(0) << 1.0 / (t_update * ratio) << " samples/s of updates); bound " << bound
            << " samples/s, " << (t_sample > t_update * ratio ? "sampler" : "learner") << "-bound; measured " << rate
            << " samples/s, " << std::setprecision(1) << update_rate << " updates/s = " << std::setprecision(0)
            << 100.0 * rate / bound << "% of the bound (" << std::setprecision(1) << total << " s run)\n";
  const std::string key = "e2e_" + update + (batch == 512 ? "" : "_batch" + std::to_string(batch)) + "_";
  record.figure(key + "bound_samples_per_s", bound, "samples/s");
  record.figure(key + "measured_samples_per_s", rate, "samples/s");
  record.figure(key + "percent_of_bound", 100.0 * rate / bound, "% (aim >= 90)");
}

}  // namespace

int main(int argc, char** argv) {
  mallopt(M_MMAP_THRESHOLD, kMallocThreshold);
  mallopt(M_TRIM_THRESHOLD, kMallocThreshold);
  bench::Record record("bench_sac", argc, argv);
  int updates = 200, threads = 1, rounds = 4, loop = 0;
  bool figures = true, reference = true;
  std::string python;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--updates") && i + 1 < argc)
      updates = std::stoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
      threads = std::stoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--rounds") && i + 1 < argc)
      rounds = std::max(1, std::stoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--python") && i + 1 < argc)
      python = argv[++i];
    else if (!std::strcmp(argv[i], "--reference"))
      figures = false;
    else if (!std::strcmp(argv[i], "--no-reference"))
      reference = false;
    else if (!std::strcmp(argv[i], "--loop") && i + 1 < argc)
      loop = std::max(1, std::stoi(argv[++i]));
    else {
      std::cerr << kUsage;
      return std::strcmp(argv[i], "--help") && std::strcmp(argv[i], "-h") ? 1 : 0;
    }
  }
  // which kernels OpenBLAS runs: its own choice for the CPU, or the one OPENBLAS_CORETYPE forces (the
  // figures of two kernels differ up to 2x: README, training speed)
  const std::string blas = blasDescription();
  std::cout << "bench_sac: BLAS " << blas << "\n";
  record.note("blas", blas);
  if (!figures) {
    referenceTable(updates, rounds, python, record);
    return record.write() ? 0 : 1;
  }
  if (loop > 0) {  // the fused update alone, N times, for a profiler (perf record -D past the set-up)
    rl::SacConfig sc;
    sc.torch_threads = threads;
    rl::Sac sac(env::kObsDim, env::kActDim, sc);
    rl::ReplayBuffer buffer(20000, env::kObsDim, env::kActDim);
    fillRandom(buffer, 20000, env::kObsDim, env::kActDim);
    for (int i = 0; i < 20; ++i) sac.update(buffer);
    std::vector<double> ms;
    for (int i = 0; i < loop; ++i) {
      const auto t0 = Clock::now();
      sac.update(buffer);
      ms.push_back(seconds(t0) * 1e3);
    }
    std::cout << "  " << loop << " fused updates, batch " << sc.batch << ", " << threads << " thread(s): median "
              << std::fixed << std::setprecision(2) << median(ms) << " ms\n";
    return 0;
  }
  at::set_num_threads(threads);
  const int obs = env::kObsDim, act = env::kActDim, batch = 512;
  std::cout << "bench_sac: obs " << obs << ", act " << act << ", MLPs 256x256, batch " << batch << ", " << threads
            << " torch thread(s)\n"
            << std::fixed;

  // sgemm throughput of the shape that dominates an update
  {
    const double gflops = sgemmGflops(512, 2000);
    std::cout << "  sgemm 512x256x256: " << std::setprecision(1) << gflops << " GFLOP/s\n";
    record.figure("sgemm_512x256x256_gflops", gflops, "GFLOP/s");

    rl::ReplayBuffer buffer(20000, obs, act);
    fillRandom(buffer, 20000, obs, act);
    const std::vector<double> o(buffer.obs(buffer.size() - 1), buffer.obs(buffer.size() - 1) + obs);
    // the fused update (the default) and the autograd one, SAC then IPMD on the same batch
    // (r_theta 256x256 on (s, a) in the TD target and a reward step every 1 or 10 updates)
    std::unique_ptr<rl::Sac> kept;
    for (const std::string update : {"fused", "autograd"}) {
      rl::SacConfig sc;
      sc.batch = batch;
      sc.torch_threads = threads;
      sc.update = update;
      auto sac = std::make_unique<rl::Sac>(obs, act, sc);
      for (int i = 0; i < 10; ++i) sac->update(buffer);
      const auto t1 = Clock::now();
      for (int i = 0; i < updates; ++i) sac->update(buffer);
      const double ms = seconds(t1) / updates * 1e3;
      const double flops = sacUpdateFlops(batch, obs, act);
      std::cout << "  SAC update (" << update << "): " << std::setprecision(2) << ms << " ms, " << std::setprecision(2)
                << flops / 1e9 << " GFLOP -> " << std::setprecision(1) << flops / (ms * 1e-3) / 1e9
                << " GFLOP/s = " << 100.0 * flops / (ms * 1e-3) / 1e9 / gflops << "% of sgemm\n";
      record.figure("sac_update_" + update + "_ms", ms, "ms (batch 512, mean)");
      for (int every : {1, 10}) {
        rl::IpmdConfig ic;
        ic.reward_batch = batch;
        ic.reward_every = every;
        ic.update = update;  // the reward network through the same kind of update
        rl::Ipmd ipmd(obs, act, ic, buffer);
        for (int i = 0; i < 10; ++i) sac->update(buffer, nullptr, &ipmd.hooks());
        const auto ti = Clock::now();
        for (int i = 0; i < updates; ++i) sac->update(buffer, nullptr, &ipmd.hooks());
        const double ipmd_ms = seconds(ti) / updates * 1e3;
        std::cout << "  IPMD update (" << update << ", reward step every " << every << "): " << std::setprecision(2)
                  << ipmd_ms << " ms = " << ipmd_ms / ms << " x the SAC update\n";
        record.figure("ipmd_update_" + update + "_every" + std::to_string(every) + "_ms", ipmd_ms,
                      "ms (batch 512, mean)");
      }
      if (!kept) kept = std::move(sac);
    }
    rl::Sac& sac = *kept;

    std::vector<double> a1(act);
    for (int i = 0; i < 100; ++i) sac.act(o.data(), 1, a1.data(), true);
    const auto t2 = Clock::now();
    const int infer = 5000;
    for (int i = 0; i < infer; ++i) sac.act(o.data(), 1, a1.data(), true);
    std::cout << "  policy inference, batch 1: " << std::setprecision(1) << seconds(t2) / infer * 1e6 << " us\n";
    record.figure("torch_policy_inference_batch1_us", seconds(t2) / infer * 1e6, "us (LibTorch actor)");
  }

  // end to end on Cassie: 4 envs on 2 threads, one update per 4 transitions
  {
    env::ImitationEnvConfig ec = env::loadImitationEnvConfig(sim::resolvePath("config/imitation.yaml"));
    env::VecEnv vec(ec, 4, 2);
    rl::VecEnvSource source(vec);
    rl::SacConfig sc;
    sc.batch = batch;
    sc.torch_threads = threads;
    rl::Sac sac(obs, act, sc);
    rl::ReplayBuffer buffer(100000, obs, act);
    source.reset();
    std::vector<double> actions(4 * act), prev;
    double t_sim = 0.0, t_learn = 0.0;
    long samples = 0, n_updates = 0;
    const auto t0 = Clock::now();
    while (seconds(t0) < 20.0) {
      prev = source.obs();
      auto ta = Clock::now();
      sac.act(prev.data(), 4, actions.data(), false);
      t_learn += seconds(ta);
      auto ts = Clock::now();
      source.step(actions);
      t_sim += seconds(ts);
      for (int i = 0; i < 4; ++i) {
        const bool done = source.terminated()[i] || source.truncated()[i];
        buffer.add(prev.data() + i * obs, actions.data() + i * act, source.rewards()[i],
                   (done ? source.finalObs().data() : source.obs().data()) + i * obs, source.terminated()[i]);
      }
      samples += 4;
      if (buffer.size() >= 1024) {
        auto tl = Clock::now();
        sac.update(buffer);
        t_learn += seconds(tl);
        ++n_updates;
      }
    }
    const double total = seconds(t0);
    std::cout << "  Cassie imitation, 4 envs / 2 threads, 1 update per 4 samples: " << std::setprecision(0)
              << samples / total << " samples/s, " << n_updates / total << " updates/s; time in simulation "
              << std::setprecision(0) << 100 * t_sim / total << "%, learning " << 100 * t_learn / total << "%\n";
    record.figure("sequential_e2e_samples_per_s", samples / total,
                  "samples/s (4 envs / 2 threads, one thread learning)");
  }
  // end to end as the expert trains (config/sac_imitation.yaml: 4 envs on one thread acting with a
  // copy of the policy, the updates concurrent on another, one update per 4 samples, batch 512)
  // against its bound 1 / max(t_sample, t_update x updates per sample), each term measured alone
  // the fused update and the autograd one before it, in one run
  if (threads == 1) {
    for (const char* update : {"fused", "autograd"}) concurrentEndToEnd(batch, update, record);
    concurrentEndToEnd(256, "fused", record);  // the expert's batch since issue 16
  }
  if (reference) {
    std::cout << "\n";
    referenceTable(updates, rounds, python, record);
  }
  return record.write() ? 0 : 1;
}
