// Regression tests of the findings of the fuzz harnesses (fuzz/, scripts/fuzz.sh): each input
// below made a reader crash, hit undefined behaviour or throw an undocumented exception; each
// must now be refused with a ConfigError naming the file and the problem.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/yaml_config.h"
#include "cassie_irl/control/policy_network.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/gait/reference_trajectory.h"
#include "cassie_irl/rl/imitation_irl.h"
#include "cassie_irl/rl/reward_model.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;

namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/cassie_irl_test_fuzzreg_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

// the shipped walk.traj with one header line replaced
std::string walkWithHeader(const std::string& key, const std::string& value) {
  std::ifstream in("config/gait/walk.traj");
  std::ostringstream out;
  std::string line;
  bool replaced = false;
  while (std::getline(in, line)) {
    if (line.rfind("# " + key + ": ", 0) == 0) line = "# " + key + ": " + value, replaced = true;
    out << line << "\n";
  }
  EXPECT_TRUE(replaced) << key << " is not in config/gait/walk.traj's header";
  return out.str();
}

// the ConfigError's text of loading path, "" when it loads
template <class F>
std::string configError(F&& load) {
  try {
    load();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// a valid reward file of a 3 -> 1 network with these top-level keys
std::string rewardFile(const std::string& keys) {
  return "format: cassie_irl_mlp_v1\nkind: reward\ninput: state_action\n" + keys +
         "layers:\n  - activation: linear\n    weights:\n      - [0.1, -0.2, 0.3]\n    bias: [0.05]\n";
}

}  // namespace

TEST(FuzzRegressions, ShippedTrajectoryStillLoads) {
  EXPECT_NO_THROW(gait::ReferenceTrajectory::load("config/gait/walk.traj"));
  const std::string p = writeTemp("walk.traj", walkWithHeader("gait.samples_per_cycle", "27"));
  EXPECT_NO_THROW(gait::ReferenceTrajectory::load(p));
  std::filesystem::remove(p);
}

// fuzz_trajectory crash-e3056c9a: "# gait.samples_per_cycle: 27278238653feedforward: 1", a double
// beyond int's range converted to int (UBSan: float-cast-overflow)
TEST(FuzzRegressions, TrajectoryRefusesAGaitCountBeyondInt) {
  for (const std::string v : {"27278238653", "-3", "2.5", "nan"}) {
    const std::string p = writeTemp("count.traj", walkWithHeader("gait.samples_per_cycle", v));
    const std::string e = configError([&] { gait::ReferenceTrajectory::load(p); });
    EXPECT_NE(e.find("gait.samples_per_cycle"), std::string::npos) << v << ": " << e;
    EXPECT_NE(e.find(p), std::string::npos) << e;
    std::filesystem::remove(p);
  }
}

TEST(FuzzRegressions, TrajectoryRefusesANonFiniteGaitValueAndFlag) {
  for (const auto& [key, v] : std::vector<std::pair<std::string, std::string>>{
           {"gait.stride", "inf"}, {"gait.pd_feedforward", "7"}, {"gait.pd_feedforward", "1e400"}}) {
    const std::string p = writeTemp("value.traj", walkWithHeader(key, v));
    const std::string e = configError([&] { gait::ReferenceTrajectory::load(p); });
    EXPECT_NE(e.find(key), std::string::npos) << key << " " << v << ": " << e;
    std::filesystem::remove(p);
  }
}

// nq + nv near INT_MAX overflowed the column count (signed overflow); a huge control_dt made the
// period infinite
TEST(FuzzRegressions, TrajectoryRefusesCoordinateCountsAndAControlPeriodOutOfRange) {
  for (const auto& [key, v] : std::vector<std::pair<std::string, std::string>>{
           {"nq", "2147483600"}, {"nv", "2147483000"}, {"control_dt", "1e308"}}) {
    const std::string p = writeTemp("size.traj", walkWithHeader(key, v));
    const std::string e = configError([&] { gait::ReferenceTrajectory::load(p); });
    EXPECT_NE(e.find("must lie in"), std::string::npos) << key << " " << v << ": " << e;
    std::filesystem::remove(p);
  }
}

// fuzz_reward_mlp crash-b80aac51: "act_dim: 26, 0.05 10" escaped as YAML::TypedBadConversion<int>
TEST(FuzzRegressions, RewardFileWithANonNumericSizeIsAConfigError) {
  for (const std::string keys : {"obs_dim: 2\nact_dim: 26, 0.05 10\n", "obs_dim: [2]\nact_dim: 1\n",
                                 "obs_dim: 2\nact_dim: 1\nversion: -1\n", "obs_dim: 2\nact_dim: 0.5\n"}) {
    const std::string e = configError([&] { rl::RewardModel::fromText(rewardFile(keys), "fuzz input"); });
    EXPECT_NE(e.find("reward file 'fuzz input'"), std::string::npos) << keys << ": " << e;
    EXPECT_NE(e.find(keys.find("version") != std::string::npos ? "version" : "_dim"), std::string::npos)
        << keys << ": " << e;
  }
}

// a negative obs_dim whose sum with act_dim matched the network was accepted, and evaluate()
// then wrote before its input vector
TEST(FuzzRegressions, RewardFileWithANegativeOrHugeSizeIsRefused) {
  for (const std::string keys :
       {"obs_dim: -5\nact_dim: 8\n", "obs_dim: 2147483647\nact_dim: 2147483647\n", "obs_dim: 0\nact_dim: 3\n"}) {
    const std::string e = configError([&] { rl::RewardModel::fromText(rewardFile(keys), "fuzz input"); });
    EXPECT_NE(e.find("outside"), std::string::npos) << keys << ": " << e;
  }
  EXPECT_NO_THROW(rl::RewardModel::fromText(rewardFile("obs_dim: 2\nact_dim: 1\nversion: 4\n"), "fuzz input"));
}

TEST(FuzzRegressions, ATrainingFileThatIsNotAMappingIsAConfigError) {
  // fuzz/learn_config.cpp: a scalar document (the shipped adaptation config with a newline lost
  // inside a comment) made the SAC, IPMD and learner loaders throw yaml-cpp's BadSubscript
  const std::string path = writeTemp("scalar.yaml", "# a comment\ntch on the adaptation MDP\n");
  for (const auto& load : std::vector<std::function<void()>>{
           [&] { rl::loadSacConfig(path); }, [&] { rl::loadIpmdConfig(path); }, [&] { rl::loadLearnerConfig(path); },
           [&] { rl::loadImitationIrlConfig(path); }}) {
    try {
      load();
      ADD_FAILURE() << "a scalar document was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
  // an empty file is every section's defaults, as before
  const std::string empty = writeTemp("empty.yaml", "");
  EXPECT_EQ(rl::loadSacConfig(empty).batch, rl::SacConfig{}.batch);
}

TEST(FuzzRegressions, ADirectoryWhereAConfigFileBelongsIsAConfigError) {
  // fuzz/imitation_config.cpp: `sim_config: config` (a folder) made yaml-cpp's reader throw
  // std::ios_base::failure ("Is a directory") out of the sim config loader
  const std::string env = writeTemp("dir_env.yaml", "sim_config: config\n");
  try {
    env::loadImitationEnvConfig(env);
    ADD_FAILURE() << "a directory was read as the sim config";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadYamlFile("config", "test config"), ConfigError);
  EXPECT_THROW(control::loadPolicyNetwork("config/policies"), ConfigError);
  EXPECT_THROW(sim::loadSimConfig("config"), ConfigError);
}
