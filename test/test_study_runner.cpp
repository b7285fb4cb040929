// The adaptation study runner (scripts/run_study.py) end to end on a tiny budget: a run killed
// mid-training resumes from its checkpoint, a finished run is skipped, and a finished run's
// artefacts (policy, metrics, provenance, evaluation on held-out maps, zero-shot evaluation,
// trace) land in the artefact folder.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <unistd.h>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

int run(const std::string& cmd) { return std::system(cmd.c_str()); }

}  // namespace

TEST(StudyRunner, ResumesAKilledRunSkipsAFinishedOneAndWritesItsArtefacts) {
  const fs::path root = fs::current_path();  // the package root (WORKING_DIRECTORY)
  const fs::path t = fs::temp_directory_path() / ("cassie_irl_study_" + std::to_string(::getpid()));
  fs::remove_all(t);
  fs::create_directories(t);
  std::ofstream(t / "sac.yaml") << "env: imitation\nenv_config: config/adaptation/base.yaml\nnum_envs: 2\n"
                                   "env_threads: 1\nsac: {hidden: [32, 32], batch: 64, torch_threads: 1, seed: 1}\n"
                                   "learner: {total_steps: 3000, start_steps: 400, update_after: 400, "
                                   "updates_per_step: 0.25, eval_every: 1000000, eval_episodes: 1, "
                                   "checkpoint_every: 800, log_every: 200, concurrent: false, seed: 1}\n";
  std::ofstream(t / "study.yaml") << "artefacts: " << (t / "art").string() << "\nwork: " << (t / "work").string()
                                  << "\nsac_config: " << (t / "sac.yaml").string()
                                  << "\nenv_config: config/adaptation/base.yaml\nsamples: 3000\n"
                                     "evaluation: {episodes: 2, first_map: 0, extra_terrains: [sine]}\n"
                                     "rewards: {hand: {hand: {weight: 1.0}}}\n"
                                     "runs: [{terrain: gravel, reward: hand, seeds: [1]}]\n";
  const std::string runner =
      (root / "scripts/run_study.py").string() + " " + (t / "study.yaml").string() + " --bin " + CASSIE_IRL_BIN_DIR;
  const fs::path work = t / "work/gravel-hand-s1", art = t / "art/gravel-hand-s1";

  // start it in its own process group and kill the group (runner and train_sac) with SIGKILL
  // once the first checkpoint is on disk
  ASSERT_EQ(run("setsid " + runner + " > " + (t / "first.log").string() + " 2>&1 & echo $! > " + (t / "pid").string()),
            0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  const fs::path first_checkpoint = work / "checkpoints/000000000800/MANIFEST.yaml";
  while (!fs::exists(first_checkpoint) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_TRUE(fs::exists(first_checkpoint)) << slurp((t / "first.log").string());
  const std::string pid = slurp((t / "pid").string());
  ASSERT_EQ(run("kill -KILL -" + pid.substr(0, pid.find('\n'))), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_FALSE(fs::exists(art / "run.yaml")) << "the killed run must not count as finished";

  // listed as partial, then resumed from the checkpoint and finished
  ASSERT_EQ(run(runner + " --list > " + (t / "list.log").string() + " 2>&1"), 0);
  EXPECT_NE(slurp((t / "list.log").string()).find("partial"), std::string::npos) << slurp((t / "list.log").string());
  ASSERT_EQ(run(runner + " > " + (t / "second.log").string() + " 2>&1"), 0) << slurp((t / "second.log").string());
  const std::string second = slurp((t / "second.log").string());
  EXPECT_NE(second.find("resuming"), std::string::npos) << second;
  const YAML::Node prov = YAML::LoadFile((art / "provenance.yaml").string());
  EXPECT_TRUE(prov["resumed"].as<bool>());
  EXPECT_EQ(prov["samples"].as<long>(), 3000);
  EXPECT_NE(prov["reward"].as<std::string>().find("r_h"), std::string::npos);

  // the artefacts: policy, metrics (every logged step once), evaluations on held-out maps, trace
  for (const char* f : {"env.yaml", "policy_mlp.yaml", "metrics.csv", "provenance.yaml", "evaluation.yaml",
                        "eval_sine.yaml", "trace.csv", "trace_sine.csv", "run.yaml"}) {
    EXPECT_TRUE(fs::exists(art / f)) << f;
  }
  std::ifstream csv(art / "metrics.csv");
  std::string line;
  std::getline(csv, line);
  std::set<long> steps;
  long rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    steps.insert(std::stol(line.substr(0, line.find(','))));
  }
  EXPECT_EQ(static_cast<long>(steps.size()), rows) << "a step logged twice after the resume";
  EXPECT_EQ(rows, 3000 / 200);
  const YAML::Node ev = YAML::LoadFile((art / "evaluation.yaml").string());
  EXPECT_EQ(ev["terrain"].as<std::string>(), "gravel");
  EXPECT_EQ(ev["episodes"].as<int>(), 2);
  EXPECT_EQ(ev["per_episode"].size(), 2u);
  for (const auto& e : ev["per_episode"]) EXPECT_GE(e["map"].as<std::uint64_t>(), 1ull << 63);  // held-out maps
  EXPECT_TRUE(ev["summary"]["mean_speed"]["mean"].IsDefined());
  EXPECT_EQ(YAML::LoadFile((art / "eval_sine.yaml").string())["terrain"].as<std::string>(), "sine");
  const YAML::Node rec = YAML::LoadFile((art / "run.yaml").string());
  EXPECT_EQ(rec["samples"].as<long>(), 3000);
  EXPECT_EQ(rec["seed"].as<int>(), 1);

  // a finished run is skipped
  ASSERT_EQ(run(runner + " > " + (t / "third.log").string() + " 2>&1"), 0);
  const std::string third = slurp((t / "third.log").string());
  EXPECT_NE(third.find("finished, skipped"), std::string::npos) << third;
  EXPECT_EQ(third.find("train_sac"), std::string::npos) << third;
  // --reevaluate: no training, the evaluations again on the committed artefacts, recorded in
  // run.yaml; the same binary on the same maps gives the same episodes
  const std::string evaluated_before = slurp((art / "evaluation.yaml").string());
  ASSERT_EQ(run(runner + " --reevaluate > " + (t / "fourth.log").string() + " 2>&1"), 0)
      << slurp((t / "fourth.log").string());
  const std::string fourth = slurp((t / "fourth.log").string());
  EXPECT_NE(fourth.find("evaluating again"), std::string::npos) << fourth;
  EXPECT_NE(fourth.find("evaluation.yaml: was falls"), std::string::npos) << fourth;
  EXPECT_EQ(fourth.find("train_sac"), std::string::npos) << fourth;
  const YAML::Node again = YAML::LoadFile((art / "run.yaml").string());
  ASSERT_EQ(again["reevaluations"].size(), 1u);
  EXPECT_EQ(again["reevaluations"][0]["commands"].size(), 2u);  // gravel, then sine
  EXPECT_EQ(again["hash"].as<std::string>(), rec["hash"].as<std::string>());
  const YAML::Node ev_again = YAML::LoadFile((art / "evaluation.yaml").string());
  ASSERT_EQ(ev_again["per_episode"].size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(ev_again["per_episode"][k]["length"].as<int>(), ev["per_episode"][k]["length"].as<int>());
    EXPECT_EQ(ev_again["per_episode"][k]["return"].as<double>(), ev["per_episode"][k]["return"].as<double>());
  }
  // evaluated on the artefacts' policy (what the repository ships), no longer the work folder's
  EXPECT_EQ(ev_again["policy"].as<std::string>(), (art / "policy_mlp.yaml").string()) << evaluated_before;
  // a study that names an unknown reward is refused by name
  {
    std::string text = slurp((t / "study.yaml").string());
    text.replace(text.find("reward: hand"), 12, "reward: handy");
    std::ofstream(t / "bad.yaml") << text;
  }
  const std::string bad = (root / "scripts/run_study.py").string() + " " + (t / "bad.yaml").string() + " --bin " +
                          CASSIE_IRL_BIN_DIR + " > " + (t / "bad.log").string() + " 2>&1";
  EXPECT_NE(run(bad), 0);
  EXPECT_NE(slurp((t / "bad.log").string()).find("reward 'handy'"), std::string::npos)
      << slurp((t / "bad.log").string());
  fs::remove_all(t);
}

// A shipped adapted policy, evaluated again by today's eval_adaptation on the same held-out maps
// and start phases, gives its recorded figures (as ShippedExpert does for the stage-1 expert):
// gradual terrain, r_h, seed 1, which walks 5 of its 10 episodes to the end. Every episode's
// length, fall, speed, drift and return must match, and the summary too.
TEST(ShippedAdaptedPolicy, ReproducesItsRecordedEvaluationOnTheHeldOutMaps) {
  const fs::path run_dir = fs::path("studies/adaptation/gradual-hand-s1");
  const fs::path out = fs::temp_directory_path() / ("cassie_irl_reeval_" + std::to_string(::getpid()) + ".yaml");
  const std::string cmd = std::string(CASSIE_IRL_BIN_DIR) + "/eval_adaptation " +
                          (run_dir / "policy_mlp.yaml").string() + " --env " + (run_dir / "env.yaml").string() +
                          " --episodes 10 --out " + out.string() + " > /dev/null";
  ASSERT_EQ(run(cmd), 0) << cmd;
  const YAML::Node now = YAML::LoadFile(out.string()),
                   recorded = YAML::LoadFile((run_dir / "evaluation.yaml").string());
  ASSERT_EQ(now["per_episode"].size(), 10u);
  ASSERT_EQ(recorded["per_episode"].size(), 10u);
  for (std::size_t e = 0; e < 10; ++e) {
    const YAML::Node a = now["per_episode"][e], b = recorded["per_episode"][e];
    EXPECT_EQ(a["length"].as<int>(), b["length"].as<int>()) << "episode " << e;
    EXPECT_EQ(a["fell"].as<bool>(), b["fell"].as<bool>()) << "episode " << e;
    for (const char* k : {"mean_speed", "travel", "drift_final", "lateral_velocity_std", "return"}) {
      const double want = b[k].as<double>();
      EXPECT_NEAR(a[k].as<double>(), want, 1e-9 * (1.0 + std::abs(want))) << "episode " << e << " " << k;
    }
  }
  EXPECT_EQ(now["summary"]["falls"].as<int>(), recorded["summary"]["falls"].as<int>());
  EXPECT_NEAR(now["summary"]["mean_speed"]["mean"].as<double>(), recorded["summary"]["mean_speed"]["mean"].as<double>(),
              1e-9);
  fs::remove(out);
}
