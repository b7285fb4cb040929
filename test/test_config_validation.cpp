// Every config loader refuses what it would otherwise take silently: unknown (misspelt) keys,
// values out of range (NaN, inf, negative standard deviations, ...), a trajectory cut at a row
// boundary, a policy file without a bias or with a non-numeric action_scale; each message names
// the file, the key and the valid range or keys. Every shipped file still loads.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/yaml_config.h"
#include "cassie_irl/control/policy_network.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/env/robustness.h"
#include "cassie_irl/gait/gait_generator.h"
#include "cassie_irl/gait/reference_trajectory.h"
#include "cassie_irl/sim/sim_config.h"
#include "config_error_message.h"

using namespace cassie_irl;
using testing_util::contains;
using testing_util::messageOf;
namespace fs = std::filesystem;

namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/cassie_irl_test_cfgval_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// the shipped file with one line replaced (so every other key stays valid)
std::string withLine(const std::string& shipped, const std::string& old_line, const std::string& new_line) {
  std::string text = readText(shipped);
  const auto at = text.find(old_line);
  EXPECT_NE(at, std::string::npos) << old_line << " not in " << shipped;
  if (at != std::string::npos) text.replace(at, old_line.size(), new_line);
  return text;
}

// a one-layer network 69 -> 10 with the given layer text after the weights and top-level text
std::string policyText(const std::string& layer_extra, const std::string& top_extra) {
  std::string row = "[";
  for (int i = 0; i < 69; ++i) row += std::string(i ? ", " : "") + "0.01";
  row += "]";
  std::string text = "format: cassie_irl_mlp_v1\n" + top_extra + "layers:\n  - weights:\n";
  for (int r = 0; r < 10; ++r) text += "      - " + row + "\n";
  return text + layer_extra;
}

// restores the working directory at the end of a scope
class CwdGuard {
 public:
  CwdGuard() : saved_(fs::current_path()) {}
  ~CwdGuard() { fs::current_path(saved_); }

 private:
  fs::path saved_;
};

}  // namespace

TEST(TrajectoryValidation, AFileCutAtARowBoundaryIsRefusedWithTheCounts) {
  // head -n 30 config/gait/walk.traj: the header and 14 of the 27 rows
  std::istringstream in(readText("config/gait/walk.traj"));
  std::string line, head;
  for (int i = 0; i < 30 && std::getline(in, line); ++i) head += line + "\n";
  const std::string path = writeTemp("cut.traj", head);
  const std::string m = messageOf([&] { gait::ReferenceTrajectory::load(path); });
  EXPECT_TRUE(contains(m, path)) << m;
  EXPECT_TRUE(contains(m, "holds 14 sample rows")) << m;
  EXPECT_TRUE(contains(m, "samples: 27")) << m;
  EXPECT_TRUE(contains(m, "make_gait")) << m;
  // the shipped file itself is whole
  EXPECT_EQ(gait::ReferenceTrajectory::load("config/gait/walk.traj").size(), 27);
}

TEST(TrajectoryValidation, AHeaderCountThatIsNotANumberIsRefused) {
  std::string text = readText("config/gait/walk.traj");
  text.replace(text.find("# samples: 27"), 13, "# samples: many");
  const std::string path = writeTemp("count.traj", text);
  const std::string m = messageOf([&] { gait::ReferenceTrajectory::load(path); });
  EXPECT_TRUE(contains(m, path) && contains(m, "samples: 'many'")) << m;
}

TEST(SimConfigValidation, NoiseTerrainAndStandingValuesOutOfRangeAreRefusedWithFileKeyAndRange) {
  struct Case {
    std::string old_line, new_line, key;
  };
  const std::vector<Case> cases = {
      {"joint_position: 2.0e-4", "joint_position: .nan", "noise.joint_position"},
      {"joint_position: 2.0e-4", "joint_position: .inf", "noise.joint_position"},
      {"joint_position: 2.0e-4", "joint_position: -2.0e-4", "noise.joint_position"},
      {"joint_velocity: 1.0e-2", "joint_velocity: -1", "noise.joint_velocity"},
      {"gyro: 5.0e-4", "gyro: .nan", "noise.gyro"},
      {"accelerometer: 1.0e-2", "accelerometer: -.inf", "noise.accelerometer"},
      {"random_cap: 0.2", "random_cap: .inf", "terrain.random_cap"},
      {"sine_cap: 0.4", "sine_cap: -0.1", "terrain.sine_cap"},
      {"ground_clearance: 0.001", "ground_clearance: -1", "standing.ground_clearance"},
      {"lift: 0.0", "lift: .nan", "gantry.lift"},
      {"delay_steps: 6", "delay_steps: -1", "motor.delay_steps"},
  };
  for (const Case& c : cases) {
    const std::string path = writeTemp("sim.yaml", withLine("config/sim.yaml", c.old_line, c.new_line));
    const std::string m = messageOf([&] { sim::loadSimConfig(path); });
    EXPECT_TRUE(contains(m, path)) << c.new_line << ": " << m;
    EXPECT_TRUE(contains(m, c.key)) << c.new_line << ": " << m;
    EXPECT_TRUE(contains(m, "valid range")) << c.new_line << ": " << m;
  }
}

TEST(SimConfigValidation, AMisspeltKeyIsRefusedWithTheIntendedKeyAndTheValidOnes) {
  const std::string path =
      writeTemp("sim_typo.yaml", withLine("config/sim.yaml", "speed_limit: true", "speed_limt: false"));
  const std::string m = messageOf([&] { sim::loadSimConfig(path); });
  EXPECT_TRUE(contains(m, path)) << m;
  EXPECT_TRUE(contains(m, "unknown key 'motor.speed_limt'")) << m;
  EXPECT_TRUE(contains(m, "did you mean 'motor.speed_limit'")) << m;
  EXPECT_TRUE(contains(m, "delay_steps, speed_limit")) << m;  // the valid keys
  // at the top level too
  const std::string top = writeTemp("sim_top.yaml", "control_step: 60\n");
  const std::string t = messageOf([&] { sim::loadSimConfig(top); });
  EXPECT_TRUE(contains(t, "unknown key 'control_step'") && contains(t, "did you mean 'control_steps'")) << t;
}

TEST(PolicyFileValidation, AMisspeltOrMissingActivationIsRefusedNotTakenAsLinear) {
  const std::string typo = writeTemp("policy_activaton.yaml", policyText("    bias: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]\n"
                                                                         "    activaton: tanh\n",
                                                                         "action_scale: 0.25\n"));
  const std::string m = messageOf([&] { control::loadPolicyNetwork(typo); });
  EXPECT_TRUE(contains(m, typo)) << m;
  EXPECT_TRUE(contains(m, "layers[0].activaton")) << m;
  EXPECT_TRUE(contains(m, "did you mean 'layers[0].activation'")) << m;
  const std::string none =
      writeTemp("policy_noact.yaml", policyText("    bias: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]\n", "action_scale: 0.25\n"));
  const std::string n = messageOf([&] { control::loadPolicyNetwork(none); });
  EXPECT_TRUE(contains(n, none) && contains(n, "layers[0] has no activation")) << n;
}

TEST(PolicyFileValidation, AMissingBiasNamesTheFileAndTheLayer) {
  const std::string path =
      writeTemp("policy_nobias.yaml", policyText("    activation: tanh\n", "action_scale: 0.25\n"));
  for (const std::string& m : {messageOf([&] { control::loadPolicyNetwork(path); }),
                               messageOf([&] { control::loadImitationPolicyFile(path, 69, 10); })}) {
    EXPECT_TRUE(contains(m, path)) << m;
    EXPECT_TRUE(contains(m, "layers[0] has no bias")) << m;
  }
}

TEST(PolicyFileValidation, AnActionScaleThatIsNotAUsableNumberNamesTheFile) {
  const std::string layer = "    bias: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]\n    activation: tanh\n";
  for (const std::string scale : {"abc", "0", "-0.25", "1e300", ".nan"}) {
    const std::string path = writeTemp("policy_scale.yaml", policyText(layer, "action_scale: " + scale + "\n"));
    const std::string m = messageOf([&] { control::loadImitationPolicyFile(path, 69, 10); });
    EXPECT_TRUE(contains(m, path)) << scale << ": " << m;
    EXPECT_TRUE(contains(m, "action_scale")) << scale << ": " << m;
    if (scale != "abc") EXPECT_TRUE(contains(m, "valid range is (0, 2]")) << scale << ": " << m;
  }
  const std::string path = writeTemp("policy_scale_ok.yaml", policyText(layer, "action_scale: 0.25\n"));
  EXPECT_DOUBLE_EQ(control::loadImitationPolicyFile(path, 69, 10).action_scale, 0.25);
}

TEST(PolicyFileValidation, ATopLevelKeyThatLooksLikeAMisspeltReadKeyIsRefusedOtherMetadataKept) {
  const std::string layer = "    bias: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]\n    activation: tanh\n";
  const std::string typo = writeTemp("policy_means.yaml", policyText(layer, "action_scale: 0.25\ninput_means: [0]\n"));
  const std::string m = messageOf([&] { control::loadPolicyNetwork(typo); });
  EXPECT_TRUE(contains(m, typo) && contains(m, "'input_means'") && contains(m, "'input_mean'")) << m;
  const std::string meta = writeTemp("policy_meta.yaml", policyText(layer,
                                                                    "action_scale: 0.25\ntrained_by: a test\n"
                                                                    "notes: free text\n"));
  EXPECT_EQ(messageOf([&] { control::loadPolicyNetwork(meta); }), "accepted");
}

TEST(ImitationEnvConfigValidation, BadValuesAndMisspeltKeysAreRefusedWithFileAndKey) {
  struct Case {
    std::string old_line, new_line, expect;
  };
  const std::vector<Case> cases = {
      {"action_scale: 0.25", "action_scale: 0", "action_scale"},
      {"action_scale: 0.25", "action_scale: 1e300", "action_scale"},
      {"action_scale: 0.25", "action_scale: -0.25", "action_scale"},
      {"episode_steps: 400", "episode_steps: 0", "episode_steps"},
      {"min_height: 0.4", "min_height: .nan", "min_height"},
      {"com_scale: 1.0", "com_scale: .inf", "reward.com_scale"},
      {"episode_steps: 400", "episode_step: 400", "unknown key 'episode_step' (did you mean 'episode_steps'?)"},
      {"c_joint: 0.5", "c_jiont: 0.5", "unknown key 'reward.c_jiont'"},
  };
  for (const Case& c : cases) {
    const std::string path = writeTemp("imitation.yaml", withLine("config/imitation.yaml", c.old_line, c.new_line));
    const std::string m = messageOf([&] { env::loadImitationEnvConfig(path); });
    EXPECT_TRUE(contains(m, path)) << c.new_line << ": " << m;
    EXPECT_TRUE(contains(m, c.expect)) << c.new_line << ": " << m;
  }
}

TEST(GaitParamsValidation, AMisspeltKeyAndANonFiniteValueAreRefusedWithTheFile) {
  const std::string typo =
      writeTemp("gait_typo.yaml", withLine("config/gait/walk.yaml", "stride: 0.64", "strid: 0.64"));
  const std::string m = messageOf([&] { gait::loadGaitParams(typo); });
  EXPECT_TRUE(contains(m, typo) && contains(m, "unknown key 'strid'") && contains(m, "did you mean 'stride'")) << m;
  const std::string inf =
      writeTemp("gait_inf.yaml", withLine("config/gait/walk.yaml", "control_dt: 0.03", "control_dt: .inf"));
  const std::string i = messageOf([&] { gait::loadGaitParams(inf); });
  EXPECT_TRUE(contains(i, inf) && contains(i, "control_dt")) << i;
}

TEST(ResolvePath, PrefersTheCurrentDirectoryThenThePackageRoot) {
  const std::string root = sim::packageRoot();
  const fs::path dir = fs::temp_directory_path() / ("cassie_irl_cwd_" + std::to_string(::getpid()));
  fs::create_directories(dir / "config");
  std::ofstream(dir / "config" / "sim.yaml") << "control_steps: 30\n";
  CwdGuard guard;
  fs::current_path(dir);
  // in the current directory: that one (also when the package root has one of the same name)
  EXPECT_EQ(sim::resolvePath("config/sim.yaml"), (dir / "config" / "sim.yaml").string());
  EXPECT_EQ(sim::loadSimConfig(sim::resolvePath("config/sim.yaml")).control_steps, 30);
  // references inside a config file stay package-relative
  EXPECT_EQ(sim::resolvePackagePath("config/sim.yaml"), root + "/config/sim.yaml");
  // only in the package root: the package root's
  EXPECT_EQ(sim::resolvePath("config/gait/walk.yaml"), root + "/config/gait/walk.yaml");
  // in neither: the package-root path, and the error says where it was looked for
  EXPECT_EQ(sim::resolvePath("config/nowhere.yaml"), root + "/config/nowhere.yaml");
  const std::string m = messageOf([&] { sim::loadSimConfig(sim::resolvePath("config/nowhere.yaml")); });
  EXPECT_TRUE(contains(m, root + "/config/nowhere.yaml")) << m;
  EXPECT_TRUE(contains(m, "current directory (" + dir.string() + ")")) << m;
  EXPECT_TRUE(contains(m, "package root (" + root + ")")) << m;
  EXPECT_EQ(sim::resolvePath("/abs/path.yaml"), "/abs/path.yaml");
}

TEST(ShippedConfigs, EveryFileLoadsThroughItsLoader) {
  std::set<std::string> loaded;
  auto load = [&](const std::string& path, const std::function<void(const std::string&)>& loader) {
    EXPECT_EQ(messageOf([&] { loader(path); }), "accepted") << path;
    loaded.insert(path);
  };
  auto imitationEnv = [](const std::string& p) { env::loadImitationEnvConfig(p); };
  auto policy = [](const std::string& p) { control::loadImitationPolicyFile(p, env::kObsDim, env::kActDim); };
  auto network = [](const std::string& p) { control::loadPolicyNetwork(p); };
  load("config/sim.yaml", [](const std::string& p) { sim::loadSimConfig(p); });
  load("config/imitation.yaml", imitationEnv);
  load("config/adaptation/base.yaml", imitationEnv);
  load("config/imitation_randomised.yaml", imitationEnv);
  load("config/robustness/sweep.yaml", [](const std::string& p) { env::loadRobustnessPlan(p); });
  load("config/gait/walk.yaml", [](const std::string& p) { gait::loadGaitParams(p); });
  load("config/gait/stand.yaml", [](const std::string& p) { gait::loadGaitParams(p); });
  load("config/gait/walk.traj", [](const std::string& p) { gait::ReferenceTrajectory::load(p); });
  load("config/policies/example_mlp.yaml", network);
  load("config/policies/expert_mlp.yaml", policy);
  load("config/policies/irl_policy_mlp.yaml", policy);
  load("config/policies/expert_dr_mlp.yaml", policy);
  load("config/rewards/reward_mlp.yaml", network);
  load("test/data/adaptation_graph.yaml", imitationEnv);
  for (const char* f : {"test/data/policy_small_a.yaml", "test/data/policy_small_b.yaml"}) load(f, network);
  for (const char* f : {"test/data/reward_small_a.yaml", "test/data/reward_small_b.yaml"}) load(f, network);
  // the adaptation study's runs: their env configs and policies
  int runs = 0;
  for (const auto& run : fs::directory_iterator("studies/adaptation")) {
    if (!run.is_directory()) continue;
    if (fs::exists(run.path() / "env.yaml")) load((run.path() / "env.yaml").string(), imitationEnv), ++runs;
    if (fs::exists(run.path() / "policy_mlp.yaml")) load((run.path() / "policy_mlp.yaml").string(), policy);
  }
  EXPECT_GT(runs, 0);
  // every file under config/ is either loaded above, loaded by the learn loaders
  // (test_config_validation_learn.cpp), or not a loader's input: ROS parameter files (rosparam
  // load; their nodes read them key by key), the cassie_run app's file, and results
  const std::set<std::string> elsewhere = {
      "config/sac_imitation.yaml", "config/sac_pendulum.yaml", "config/ipmd_cassie.yaml",
      "config/adaptation/sac_adaptation.yaml", "config/policy.yaml", "config/sim_bridge.yaml", "config/reward_net.yaml",
      "config/feature_attribution.yaml", "config/cassie_run.yaml", "config/rewards/reward_rank.yaml",
      "config/policies/expert_eval.yaml", "config/policies/irl_eval.yaml", "config/policies/expert_provenance.yaml",
      "config/policies/irl_provenance.yaml", "config/policies/expert_metrics.csv", "config/policies/irl_metrics.csv",
      "config/policies/expert_dr_eval.yaml", "config/policies/expert_dr_provenance.yaml",
      "config/policies/expert_dr_metrics.csv",
      // a name map of a model the project does not ship: test_model_adapter checks its keys
      "config/models/menagerie_cassie_map.yaml",
      // the hardware path's loaders live in its own libraries: test_hw loads the simulated robot's
      // file and the calibration table, test_estimation the estimator's; the driver's two files are
      // ROS parameters (cassie_udp_driver reads them key by key; rostest udp_loop loads them)
      "config/udp_sim.yaml", "config/hardware/calibration.yaml", "config/estimator.yaml", "config/udp_driver.yaml",
      "config/hardware/cassie_robot.yaml",
      // the pipeline's presets are scripts/reproduce.py's (Python): test/pipeline/test_reproduce.py
      // loads each one and runs smoke end to end
      "config/pipeline/smoke.yaml", "config/pipeline/small.yaml", "config/pipeline/paper.yaml"};
  for (const auto& f : fs::recursive_directory_iterator("config")) {
    if (!f.is_regular_file()) continue;
    const std::string p = f.path().string();
    EXPECT_TRUE(loaded.count(p) || elsewhere.count(p)) << p << " is loaded by no test: add it to this test";
  }
}
