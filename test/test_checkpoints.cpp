// Checkpoints and outputs under faults: a checkpoint is one generation that verifies or is skipped
// for the previous one, a run folder is never overwritten without --restart, a corrupt replay file
// or learner state is refused by field, and a failed write (a file-size limit standing in for a
// full disk) keeps the previous file and says which path failed.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "cassie_irl/common/checkpoint_store.h"
#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/files.h"
#include "cassie_irl/env/pendulum.h"
#include "cassie_irl/rl/learner.h"

using namespace cassie_irl;
namespace fs = std::filesystem;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

void spit(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

std::string freshDir(const std::string& name) {
  const std::string d = testing::TempDir() + "/cassie_irl_ckpt_" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// the message of what f throws (empty when it does not throw)
template <typename F>
std::string thrown(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// file writes larger than `bytes` fail with EFBIG while in scope (SIGXFSZ ignored, as the apps do)
struct FileSizeLimit {
  rlimit old{};
  explicit FileSizeLimit(rlim_t bytes) {
    reportFileSizeLimitAsError();
    getrlimit(RLIMIT_FSIZE, &old);
    rlimit r = old;
    r.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &r);
  }
  ~FileSizeLimit() { setrlimit(RLIMIT_FSIZE, &old); }
};

// a small SAC run on the pendulum: `steps` transitions, a checkpoint every 1000
struct PendulumRun {
  std::string dir;
  rl::LearnerConfig lc;
  explicit PendulumRun(std::string d, long steps) : dir(std::move(d)) {
    lc.total_steps = steps;
    lc.start_steps = 300;
    lc.update_after = 200;
    lc.eval_every = 0;
    lc.checkpoint_every = 1000;
    lc.log_every = 250;
    lc.replay_capacity = 5000;
    lc.out_dir = dir;
    lc.progress = false;
    lc.seed = 3;
  }
  rl::TrainResult train(std::unique_ptr<rl::Sac>* keep = nullptr) {
    std::vector<std::unique_ptr<env::Env>> envs;
    envs.push_back(std::make_unique<env::PendulumEnv>(env::PendulumConfig{"urdf/pendulum.xml", 200, 5, 1}));
    env::VecEnv vec(std::move(envs), 1);
    rl::VecEnvSource source(vec);
    rl::SacConfig sc;
    sc.policy.hidden = sc.critic.hidden = {32, 32};
    sc.batch = 64;
    auto sac = std::make_unique<rl::Sac>(3, 1, sc);
    const rl::TrainResult r = rl::Learner(source, *sac, lc).run([](rl::Sac&) { return rl::EvalResult{}; });
    if (keep) *keep = std::move(sac);
    return r;
  }
  // the steps of metrics.csv's rows, in file order
  std::vector<long> loggedSteps() const {
    std::ifstream f(dir + "/metrics.csv");
    std::string line;
    std::getline(f, line);
    std::vector<long> steps;
    while (std::getline(f, line)) steps.push_back(std::stol(line.substr(0, line.find(','))));
    return steps;
  }
};

void expectEveryStepOnceInOrder(const std::vector<long>& steps, long every, long last) {
  ASSERT_FALSE(steps.empty());
  for (std::size_t i = 0; i < steps.size(); ++i) EXPECT_EQ(steps[i], every * static_cast<long>(i + 1)) << "row " << i;
  EXPECT_EQ(steps.back(), last);
}

}  // namespace

TEST(Files, WriteFileAtomicKeepsThePreviousFileWhenTheWriteFails) {
  const std::string d = freshDir("atomic");
  const std::string path = d + "/out.yaml";
  writeFileAtomic(path, "good: 1\n");
  std::string message;
  {
    FileSizeLimit limit(64);
    message = thrown([&] { writeFileAtomic(path, std::string(4096, 'x')); });
  }
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("File too large"), std::string::npos) << message;
  EXPECT_EQ(slurp(path), "good: 1\n");
  for (const auto& e : fs::directory_iterator(d)) EXPECT_EQ(e.path().filename(), "out.yaml") << "a temporary left";
  // a folder that does not exist is named too
  message = thrown([&] { writeFileAtomic(d + "/missing/out.yaml", "x"); });
  EXPECT_NE(message.find(d + "/missing/out.yaml"), std::string::npos) << message;
}

TEST(Files, AtomicFileWriterWritesWholeOrNothing) {
  const std::string d = freshDir("writer");
  const std::string path = d + "/trace.csv";
  spit(path, "previous\n");
  {
    AtomicFileWriter w(path);
    w.stream() << "half a table";
    // no commit: an exception on the way out leaves the previous file
  }
  EXPECT_EQ(slurp(path), "previous\n");
  {
    FileSizeLimit limit(1000);
    AtomicFileWriter w(path);
    for (int i = 0; i < 1000; ++i) w.stream() << "0123456789\n";
    const std::string message = thrown([&] { w.commit(); });
    EXPECT_NE(message.find(path), std::string::npos) << message;
  }
  EXPECT_EQ(slurp(path), "previous\n");
  AtomicFileWriter w(path);
  w.stream() << "new\n";
  w.commit();
  EXPECT_EQ(slurp(path), "new\n");
}

TEST(CheckpointStore, KeepsTheNewestTwoAndFallsBackPastADamagedOne) {
  const std::string d = freshDir("store");
  CheckpointStore store(d);
  for (long step : {1000, 2000, 3000}) {
    store.write(step, [&](const std::string& dir) { spit(dir + "/state.txt", "step " + std::to_string(step)); });
  }
  auto gens = store.generations();
  ASSERT_EQ(gens.size(), 2u);
  EXPECT_EQ(gens[0].step, 3000);
  EXPECT_EQ(gens[1].step, 2000);
  EXPECT_EQ(CheckpointStore::verify(gens[0]), "");

  auto accept = [](const CheckpointStore::Generation&) { return std::string(); };
  std::ostringstream log;
  // the same length, one byte changed: only the checksum sees it
  spit(gens[0].dir + "/state.txt", "step 3001");
  EXPECT_NE(CheckpointStore::verify(gens[0]).find("CRC-32"), std::string::npos);
  auto g = store.loadNewest(accept, &log);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->step, 2000);
  EXPECT_NE(log.str().find("000000003000"), std::string::npos) << log.str();
  // truncated
  spit(gens[0].dir + "/state.txt", "step");
  EXPECT_NE(CheckpointStore::verify(gens[0]).find("truncated"), std::string::npos);
  // a write killed before its manifest
  fs::remove(gens[0].dir + "/MANIFEST.yaml");
  EXPECT_NE(CheckpointStore::verify(gens[0]).find("interrupted"), std::string::npos);
  // a manifest that lists no files, or leaves one out, does not vouch for the folder
  spit(gens[1].dir + "/extra.bin", "x");
  EXPECT_NE(CheckpointStore::verify(gens[1]).find("extra.bin is not listed"), std::string::npos);
  fs::remove(gens[1].dir + "/extra.bin");
  const std::string manifest = slurp(gens[1].dir + "/MANIFEST.yaml");
  spit(gens[1].dir + "/MANIFEST.yaml", "format: cassie_irl_checkpoint_v1\nstep: 2000\nfiles: {}\n");
  EXPECT_NE(CheckpointStore::verify(gens[1]).find("lists no files"), std::string::npos);
  spit(gens[1].dir + "/MANIFEST.yaml", manifest);
  EXPECT_EQ(CheckpointStore::verify(gens[1]), "");
  // a loader's own refusal also falls back
  std::vector<std::string> reasons;
  g = store.loadNewest([](const CheckpointStore::Generation& x) { return x.step == 2000 ? "bad" : ""; }, nullptr,
                       &reasons);
  EXPECT_FALSE(g);
  EXPECT_EQ(reasons.size(), 2u);
}

TEST(CheckpointStore, AFailedWriteLeavesThePreviousGenerations) {
  const std::string d = freshDir("store_fail");
  CheckpointStore store(d);
  store.write(1000, [&](const std::string& dir) { spit(dir + "/a.bin", std::string(100, 'a')); });
  std::string message;
  {
    FileSizeLimit limit(500);
    message = thrown([&] {
      store.write(2000, [&](const std::string& dir) { writeFileAtomic(dir + "/a.bin", std::string(5000, 'b')); });
    });
  }
  EXPECT_NE(message.find("a.bin"), std::string::npos) << message;
  const auto gens = store.generations();
  ASSERT_EQ(gens.size(), 1u);
  EXPECT_EQ(gens[0].step, 1000);
  EXPECT_EQ(CheckpointStore::verify(gens[0]), "");
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(store.dir())) entries += !e.path().empty();
  EXPECT_EQ(entries, 1u) << "the half-written generation must be removed";
}

TEST(ReplayBuffer, RefusesACorruptHeaderOrDataByField) {
  const std::string d = freshDir("replay");
  rl::ReplayBuffer b(100, 3, 1);
  for (int i = 0; i < 40; ++i) {
    const double o[3] = {0.1 * i, 0.2, 0.3}, n[3] = {0.4, 0.5, 0.6}, a = 0.5;
    b.add(o, &a, 1.0, n, false);
  }
  const std::string path = d + "/replay.bin";
  b.save(path);
  const std::string good = slurp(path);
  auto withHeader = [&](int field, long value) {
    std::string s = good;
    std::memcpy(&s[field * sizeof(long)], &value, sizeof(long));
    spit(path, s);
  };
  auto refusal = [&] {
    rl::ReplayBuffer other(100, 3, 1);
    return thrown([&] { other.load(path); });
  };
  withHeader(4, -5);  // head
  EXPECT_NE(refusal().find("'head'"), std::string::npos) << refusal();
  withHeader(4, 5000000);
  EXPECT_NE(refusal().find("'head'"), std::string::npos);
  withHeader(3, 1000000000000L);  // size
  EXPECT_NE(refusal().find("'size'"), std::string::npos) << refusal();
  withHeader(3, 0);  // size 0 with head 40
  EXPECT_NE(refusal().find("'head'"), std::string::npos) << refusal();
  spit(path, good.substr(0, good.size() - 7));
  EXPECT_NE(refusal().find("truncated"), std::string::npos) << refusal();
  {
    std::string s = good;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(&s[5 * sizeof(long) + 7 * sizeof(float)], &nan, sizeof(float));  // transition 2's observation
    spit(path, s);
  }
  EXPECT_NE(refusal().find("non-finite observation in transition 2"), std::string::npos) << refusal();
  // a refused file leaves the buffer as it was
  rl::ReplayBuffer kept(100, 3, 1);
  spit(path, good);
  kept.load(path);
  withHeader(3, -1);
  EXPECT_FALSE(thrown([&] { kept.load(path); }).empty());
  EXPECT_EQ(kept.size(), 40);
  EXPECT_FLOAT_EQ(kept.obs(39)[0], 3.9f);
  // a transition file whose header asks for more than the file holds: refused before allocating
  withHeader(0, 1L << 31);
  EXPECT_NE(thrown([&] { rl::ReplayBuffer::fromFile(path); }).find("bytes where its header"), std::string::npos);
}

TEST(Learner, ResumesFromTheNewestGenerationOrFallsBackToThePrevious) {
  PendulumRun run(freshDir("learner_resume"), 3000);
  run.train();
  CheckpointStore store(run.dir);
  auto gens = store.generations();
  ASSERT_EQ(gens.size(), 2u);
  EXPECT_EQ(gens[0].step, 3000);
  EXPECT_TRUE(fs::exists(run.dir + "/policy.pt"));
  // the newest generation damaged (its replay file truncated): the run resumes at 2000 with a
  // warning, logs every step once and reaches the end again
  const std::string replay = gens[0].dir + "/replay.bin";
  spit(replay, slurp(replay).substr(0, 100));
  run.lc.total_steps = 4000;
  testing::internal::CaptureStderr();
  std::unique_ptr<rl::Sac> sac;
  const rl::TrainResult r = run.train(&sac);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_TRUE(r.resumed);
  EXPECT_NE(err.find("000000003000 is not usable"), std::string::npos) << err;
  EXPECT_NE(err.find("at step 2000"), std::string::npos) << err;
  EXPECT_EQ(r.steps, 4000);
  // the updates are the resumed checkpoint's (one per step from update_after = 200 to 2000: 1801)
  // plus this sitting's 2000, not those of the skipped generation
  EXPECT_EQ(r.updates, 3801);
  expectEveryStepOnceInOrder(run.loggedSteps(), 250, 4000);
}

TEST(Learner, NeverOverwritesARunWithoutRestart) {
  PendulumRun run(freshDir("learner_refuse"), 1000);
  run.train();
  // every checkpoint gone (as a run killed before its first one): refused, with the fix
  fs::remove_all(run.dir + "/checkpoints");
  const std::string before = slurp(run.dir + "/metrics.csv");
  std::string message = thrown([&] { run.train(); });
  EXPECT_NE(message.find("holds a run (metrics.csv)"), std::string::npos) << message;
  EXPECT_NE(message.find("--restart"), std::string::npos) << message;
  EXPECT_EQ(slurp(run.dir + "/metrics.csv"), before) << "the refused run's metrics must be kept";
  // resuming off is refused too
  run.lc.resume = false;
  EXPECT_NE(thrown([&] { run.train(); }).find("resuming is off"), std::string::npos);
  // --restart starts it over
  run.lc.restart = true;
  const rl::TrainResult r = run.train();
  EXPECT_FALSE(r.resumed);
  expectEveryStepOnceInOrder(run.loggedSteps(), 250, 1000);
}

TEST(Learner, RefusesALearnerStateWithBadFields) {
  PendulumRun run(freshDir("learner_state"), 1000);
  run.train();
  const std::string gen = run.dir + "/checkpoints/000000001000";
  const std::string state = gen + "/learner_state.yaml";
  // values a hand edit could leave; the manifest is rewritten so only the field checks can refuse
  auto withState = [&](const std::string& text) {
    spit(state, text);
    CheckpointStore(run.dir).write(1000, [&](const std::string& dir) {
      for (const char* f : {"checkpoint.pt", "replay.bin", "learner_state.yaml"}) {
        fs::copy_file(gen + "/" + f, dir + "/" + f);
      }
    });
  };
  const std::string good = slurp(state);
  withState("steps: -3000\nepisodes: 5\nevals: []\n");
  EXPECT_NE(thrown([&] { run.train(); }).find("'steps' = -3000 is out of range"), std::string::npos);
  spit(state, good);
  withState("steps: 1000\nepisodes: 5\nevals: [[1000, 2.0]]\n");
  EXPECT_NE(thrown([&] { run.train(); }).find("evals[0]"), std::string::npos);
  withState("steps: 999\nepisodes: 5\nevals: []\n");  // disagrees with the replay file's 1000
  EXPECT_NE(thrown([&] { run.train(); }).find("holds 1000 transitions"), std::string::npos);
}

TEST(Learner, AFailedCheckpointWriteStopsTheRunAndKeepsThePreviousOne) {
  PendulumRun run(freshDir("learner_disk_full"), 1000);
  run.train();
  const std::string manifest = slurp(run.dir + "/checkpoints/000000001000/MANIFEST.yaml");
  run.lc.total_steps = 2000;
  std::string message;
  {
    FileSizeLimit limit(20000);  // the metrics rows fit; a replay file of 5000 transitions does not
    message = thrown([&] { run.train(); });
  }
  EXPECT_NE(message.find("File too large"), std::string::npos) << message;
  EXPECT_NE(message.find(run.dir), std::string::npos) << message;
  EXPECT_EQ(slurp(run.dir + "/checkpoints/000000001000/MANIFEST.yaml"), manifest);
  EXPECT_EQ(CheckpointStore(run.dir).generations().size(), 1u);
  // the next start resumes from it and finishes
  const rl::TrainResult r = run.train();
  EXPECT_TRUE(r.resumed);
  EXPECT_EQ(r.steps, 2000);
  expectEveryStepOnceInOrder(run.loggedSteps(), 250, 2000);
}
