// rostest (feature_attribution.test): analyse_reward and the feature_attribution node on a short
// bag the test writes itself. The test starts the processes (analyse_reward, the node, rosbag
// play) because the node needs the model that analyse_reward fits first.
#include <cassie_irl/CassieState.h>
#include <cassie_irl/FeatureAttribution.h>
#include <cassie_irl/PDTarget.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "../stream_fixture.h"
#include "cassie_irl/analysis/reward_analysis.h"
#include "cassie_irl/env/stream_view_factory.h"
#include "cassie_irl/ros/conversions.h"
#include "cassie_irl/sim/sim_config.h"

extern char** environ;

using namespace cassie_irl;
using Clock = std::chrono::steady_clock;

namespace {

std::mutex mutex;
std::vector<FeatureAttribution> received;
std::string reward_path;  // package-relative
std::string work;         // this run's folder

constexpr int kEpisodes = 2, kSteps = 40;

std::string readFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// starts argv[0] (found on PATH) with stdout and stderr into log; returns the pid
pid_t spawn(const std::vector<std::string>& args, const std::string& log) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

// the exit status of pid, or -1 when it has not exited within `seconds` (it is then killed)
int waitExit(pid_t pid, double seconds) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < deadline) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  return -1;
}

// a program of this package: next to this test in the devel space (rosrun would search the
// source tree, whose catkin_ws symlink makes its find loop)
std::string program(const std::string& name) {
  return (std::filesystem::read_symlink("/proc/self/exe").parent_path() / name).string();
}

// runs a command to its end; returns its exit status and its output
std::pair<int, std::string> run(const std::vector<std::string>& args, const std::string& log, double seconds) {
  const pid_t pid = spawn(args, log);
  if (pid < 0) return {-2, "could not start " + args[0]};
  const int rc = waitExit(pid, seconds);
  return {rc, readFile(log)};
}

// the stamp of state k of episode e: 30 ms apart, continuing across episodes
ros::Time stampOf(const std::vector<test::FixtureEpisode>& episodes, std::size_t e, std::size_t k) {
  std::size_t index = k;
  for (std::size_t i = 0; i < e; ++i) index += episodes[i].states.size();
  return ros::Time(1.0 + 0.03 * static_cast<double>(index));
}

// the fixture episodes, written as the graph records them (a state per step, the PD target
// answering it 1 ms later in bag time, the last state of an episode done), with or without targets
void writeBag(const std::string& path, const std::vector<test::FixtureEpisode>& episodes, bool targets = true) {
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  for (std::size_t e = 0; e < episodes.size(); ++e) {
    const test::FixtureEpisode& ep = episodes[e];
    for (std::size_t k = 0; k < ep.states.size(); ++k) {
      graph::StateMeta meta;
      meta.stamp = stampOf(episodes, e, k);
      meta.episode = e;
      meta.step = k;
      meta.done = k + 1 == ep.states.size();
      meta.done_reason = meta.done ? CassieState::DONE_TIME_LIMIT : CassieState::DONE_NONE;
      CassieState state;
      graph::createStateMsg(ep.states[k], meta, state);
      bag.write("/cassie/state", meta.stamp, state);
      if (!targets || k == ep.targets.size()) continue;
      PDTarget target;
      graph::createPdTargetMsg(ep.targets[k], state.header, e, k, PDTarget::MODE_CONTROL, target);
      bag.write("/cassie/pd_target", meta.stamp + ros::Duration(0.001), target);
    }
  }
}

const std::vector<test::FixtureEpisode>& fixture() {
  static const std::vector<test::FixtureEpisode> episodes = test::simulateEpisodes(kEpisodes, kSteps, 7);
  return episodes;
}

std::string bagPath() {
  static const std::string path = [] {
    const std::string p = work + "/stream.bag";
    writeBag(p, fixture());
    return p;
  }();
  return path;
}

// analyse_reward on the bag (once): the folder it wrote
std::string analysed() {
  static std::string dir;
  static double seconds = 0.0;
  if (dir.empty()) {
    const std::string out = work + "/analysis";
    const auto t0 = Clock::now();
    const auto [rc, log] = run({program("analyse_reward"), bagPath(), "--reward", reward_path, "--out", out, "--epochs",
                                "20", "--batch", "32"},
                               work + "/analyse_reward.log", 60.0);
    seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    EXPECT_EQ(rc, 0) << log;
    if (rc == 0) dir = out;
    std::cout << "analyse_reward took " << seconds << " s on the test bag:\n" << log << std::endl;
  }
  return dir;
}

// a reward with the same 79 inputs read as 70 + 9: the wrong input sizes
std::string wrongSizeReward() {
  const std::string path = work + "/reward_70_9.yaml";
  std::string yaml = readFile(sim::resolvePath(reward_path));
  yaml.replace(yaml.find("obs_dim: 69"), 11, "obs_dim: 70");
  yaml.replace(yaml.find("act_dim: 10"), 11, "act_dim: 9");
  std::ofstream(path) << yaml;
  return path;
}

// the node's command line (private parameters as _name:=value)
std::vector<std::string> nodeCommand(const std::string& vdn, const std::string& reward,
                                     const std::vector<std::string>& extra = {}) {
  std::vector<std::string> c = {program("feature_attribution"), "__ns:=/cassie", "_reward_file:=" + reward};
  if (!vdn.empty()) c.push_back("_vdn_file:=" + vdn);
  c.insert(c.end(), extra.begin(), extra.end());
  return c;
}

// the private parameters an earlier start of the node left on the server
void clearNodeParameters() { ros::param::del("/cassie/feature_attribution"); }

void onAttribution(const FeatureAttribution::ConstPtr& m) {
  std::lock_guard<std::mutex> l(mutex);
  received.push_back(*m);
}

bool near(double a, double b, double rel) { return std::abs(a - b) <= rel * (1.0 + std::abs(b)); }

}  // namespace

TEST(AnalyseReward, WritesItsFilesForTheBag) {
  const std::string dir = analysed();
  ASSERT_FALSE(dir.empty());
  int steps = 0;
  for (const auto& e : fixture()) steps += static_cast<int>(e.targets.size());
  const YAML::Node s = YAML::LoadFile(dir + "/summary.yaml");
  EXPECT_EQ(s["samples"].as<int>(), steps);
  EXPECT_EQ(s["episodes"].as<int>(), kEpisodes);
  EXPECT_TRUE(s["fit"]["holdout_random"]["r2"].IsDefined());
  EXPECT_EQ(s["reward"]["version"].as<int>(), 1);
  EXPECT_NE(s["command"].as<std::string>().find("analyse_reward"), std::string::npos);
  EXPECT_FALSE(s["commit"].as<std::string>().empty());
  std::ifstream csv(dir + "/attributions.csv");
  int lines = 0;
  for (std::string l; std::getline(csv, l);) ++lines;
  EXPECT_EQ(lines, steps + 1);
  EXPECT_TRUE(std::filesystem::exists(dir + "/ranking.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/gait_events.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/vdn.pt"));
}

TEST(AnalyseReward, ClearErrorsOnBadInput) {
  const std::string states_only = work + "/states_only.bag";
  writeBag(states_only, fixture(), /*targets=*/false);
  auto [rc, log] = run({program("analyse_reward"), states_only, "--reward", reward_path, "--out", work + "/bad"},
                       work + "/bad1.log", 30.0);
  EXPECT_EQ(rc, 1) << log;
  EXPECT_NE(log.find("no messages on /cassie/pd_target"), std::string::npos) << log;

  std::tie(rc, log) = run({program("analyse_reward"), bagPath(), "--reward", wrongSizeReward(), "--out", work + "/bad"},
                          work + "/bad2.log", 30.0);
  EXPECT_EQ(rc, 1) << log;
  EXPECT_NE(log.find("observations of 70 and actions of 9"), std::string::npos) << log;
  EXPECT_FALSE(std::filesystem::exists(work + "/bad/summary.yaml"));
}

TEST(FeatureAttributionNode, OneMessagePerStepConsistentWithTheCore) {
  const std::string dir = analysed();
  ASSERT_FALSE(dir.empty());
  ros::NodeHandle nh;
  ros::Subscriber sub = nh.subscribe("/cassie/feature_attribution/attribution", 1000, onAttribution);
  clearNodeParameters();
  const pid_t node = spawn(nodeCommand(dir + "/vdn.pt", reward_path), work + "/node.log");
  ASSERT_GT(node, 0);
  // the node advertises its topic once it has loaded everything
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  while (sub.getNumPublishers() == 0 && Clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_GT(sub.getNumPublishers(), 0u) << readFile(work + "/node.log");
  // rosbag play waits for the node's subscriptions, then replays the bag at its recorded pace
  const auto [rc, play_log] =
      run({"rosbag", "play", "--clock", "-q", "--wait-for-subscribers", bagPath()}, work + "/play.log", 60.0);
  EXPECT_EQ(rc, 0) << play_log;

  std::map<std::pair<std::uint64_t, std::uint64_t>, std::size_t> expected;  // (episode, step) -> index
  for (std::size_t e = 0; e < fixture().size(); ++e) {
    for (std::size_t k = 0; k < fixture()[e].targets.size(); ++k) expected[{e, k}] = k;
  }
  auto count = [] {
    std::lock_guard<std::mutex> l(mutex);
    return received.size();
  };
  const auto until = Clock::now() + std::chrono::seconds(10);
  while (count() < expected.size() && Clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // a duplicate would arrive by now
  kill(node, SIGINT);
  EXPECT_EQ(waitExit(node, 10.0), 0) << readFile(work + "/node.log");

  std::lock_guard<std::mutex> l(mutex);
  ASSERT_EQ(received.size(), expected.size()) << readFile(work + "/node.log");
  std::set<std::pair<std::uint64_t, std::uint64_t>> seen;
  for (const FeatureAttribution& m : received) {
    EXPECT_TRUE(expected.count({m.episode, m.step})) << "episode " << m.episode << " step " << m.step;
    EXPECT_TRUE(seen.insert({m.episode, m.step}).second)
        << "a second message for episode " << m.episode << " step " << m.step;
  }

  // the same computation in the test, from the same inputs
  const env::ImitationStreamView view = env::loadStreamView({}).view;  // the node's defaults
  const rl::RewardModel reward = rl::RewardModel::fromFile(sim::resolvePath(reward_path), env::kObsDim, env::kActDim);
  const analysis::ValueDecomposition vdn = analysis::ValueDecomposition::fromFile(dir + "/vdn.pt");
  analysis::FeatureSet features;
  const std::size_t d = features.dim(), g = features.groups().size();
  std::map<std::uint64_t, analysis::GaitEventDetector> gait;
  int within_1pct = 0;
  for (const FeatureAttribution& m : received) {
    SCOPED_TRACE("episode " + std::to_string(m.episode) + " step " + std::to_string(m.step));
    const test::FixtureEpisode& ep = fixture()[m.episode];
    // layout
    EXPECT_EQ(m.feature_names, features.dimensionNames());
    EXPECT_EQ(m.feature_units, features.dimensionUnits());
    ASSERT_EQ(m.group_names.size(), g);
    ASSERT_EQ(m.group_offset.size(), g);
    ASSERT_EQ(m.group_dim.size(), g);
    for (std::size_t i = 0; i < g; ++i) {
      EXPECT_EQ(m.group_names[i], features.groups()[i].name);
      EXPECT_EQ(m.group_offset[i], static_cast<std::uint32_t>(features.groups()[i].offset));
      EXPECT_EQ(m.group_dim[i], static_cast<std::uint32_t>(features.groups()[i].dim));
    }
    ASSERT_EQ(m.feature_values.size(), d);
    ASSERT_EQ(m.attributions.size(), d);
    ASSERT_EQ(m.group_attributions.size(), g);
    ASSERT_EQ(m.group_utilities.size(), g);
    ASSERT_EQ(m.group_mixer_weights.size(), g);
    EXPECT_EQ(m.header.frame_id, "world");
    EXPECT_EQ(m.header.stamp, stampOf(fixture(), m.episode, m.step + 1));  // that of state k + 1
    EXPECT_EQ(m.reward_version, 1u);
    EXPECT_NE(m.reward_source.find("reward_small_a.yaml"), std::string::npos);
    EXPECT_NE(m.vdn_source.find("vdn.pt"), std::string::npos);
    EXPECT_NE(m.attribution_method.find("gausslegendre 50 steps, zero baseline"), std::string::npos)
        << m.attribution_method;
    EXPECT_GE(m.compute_seconds, 0.0);
    // values: r_theta exactly the core's; features, F and IG the core's on the same x
    const analysis::StepInputs in = analysis::stepInputs(view, ep.states[m.step], ep.targets[m.step].q, m.step);
    EXPECT_DOUBLE_EQ(m.r_theta, reward.evaluate(in.observation.data(), in.action.data()));
    const std::vector<double> x = features.compute(ep.states[m.step], in.delta_a);
    for (std::size_t j = 0; j < d; ++j) EXPECT_NEAR(m.feature_values[j], x[j], 1e-9) << m.feature_names[j];
    const analysis::Attributions a = analysis::integratedGradients(vdn, x);
    EXPECT_TRUE(near(m.vdn_output, a.output[0], 1e-6));
    EXPECT_TRUE(near(m.baseline_output, a.baseline_output[0], 1e-6));
    for (std::size_t j = 0; j < d; ++j) EXPECT_TRUE(near(m.attributions[j], a.features[j], 1e-5)) << m.feature_names[j];
    // per-group sums of the per-dimension attributions; completeness
    double total = 0.0;
    for (std::size_t i = 0; i < g; ++i) {
      double sum = 0.0;
      for (std::size_t j = m.group_offset[i]; j < m.group_offset[i] + m.group_dim[i]; ++j) sum += m.attributions[j];
      EXPECT_TRUE(near(m.group_attributions[i], sum, 1e-6)) << m.group_names[i];
      total += sum;
      EXPECT_GE(m.group_mixer_weights[i], 0.0);  // the mixer is monotonic
    }
    EXPECT_TRUE(near(m.delta, total - (m.vdn_output - m.baseline_output), 1e-6));
    EXPECT_NEAR(m.delta, a.delta[0], 1e-5);
    // the quadrature error: small against r's scale (O(1) here) and mostly within 1% of F(x) - F(x');
    // samples close to the baseline have a small F(x) - F(x') and a larger relative error
    const double span = std::abs(m.vdn_output - m.baseline_output);
    EXPECT_LE(std::abs(m.delta), 0.01 * span + 5e-3);
    within_1pct += std::abs(m.delta) <= 0.01 * span;
    // gait: the detector on the episode's foot forces
    const auto events =
        gait[m.episode].update({ep.states[m.step].foot_wrench[0][2], ep.states[m.step].foot_wrench[1][2]});
    EXPECT_EQ(m.left_contact, gait[m.episode].inContact()[0]);
    EXPECT_EQ(m.right_contact, gait[m.episode].inContact()[1]);
    std::uint8_t want[2] = {FeatureAttribution::EVENT_NONE, FeatureAttribution::EVENT_NONE};
    for (const auto& e : events) {
      want[e.leg] = e.type == analysis::GaitEventType::kTouchdown ? FeatureAttribution::EVENT_TOUCHDOWN
                                                                  : FeatureAttribution::EVENT_LIFTOFF;
    }
    EXPECT_EQ(m.left_event, want[0]);
    EXPECT_EQ(m.right_event, want[1]);
  }
  EXPECT_GE(within_1pct, 0.9 * received.size());
}

TEST(FeatureAttributionNode, BadInputStopsItAtStartWithTheReason) {
  const std::string dir = analysed();
  ASSERT_FALSE(dir.empty());
  analysis::ValueDecompositionConfig small;
  small.utility_hidden = {4};
  small.embed = 2;
  small.hypernet_hidden = 4;
  // a model whose foot_force group has 3 dimensions: the wrong layout
  const std::string wrong_layout = work + "/wrong_layout.pt";
  analysis::ValueDecomposition({{"foot_force", "N", 3, 0, {"a", "b", "c"}, ""}}, small).save(wrong_layout);
  // a model of groups that are no locomotion features
  const std::string unknown = work + "/unknown_groups.pt";
  analysis::ValueDecomposition({{"speed", "m/s", 2, 0, {"x", "y"}, ""}}, small).save(unknown);

  struct Case {
    std::string name;
    std::vector<std::string> command;
    std::string fragment;
    std::vector<std::string> groups;  // ~groups (a list: the command line takes scalars only)
  };
  const std::vector<Case> cases = {
      {"wrong layout", nodeCommand(wrong_layout, reward_path), "has group 'foot_force' of 3 dimension(s)", {}},
      {"unknown groups", nodeCommand(unknown, reward_path), "not the locomotion features", {}},
      {"reward of the wrong input size",
       nodeCommand(dir + "/vdn.pt", wrongSizeReward()),
       "observations of 70 and actions of 9",
       {}},
      {"no vdn file", nodeCommand("", reward_path), "vdn_file", {}},
      {"missing vdn file", nodeCommand(work + "/none.pt", reward_path), "~vdn_file", {}},
      {"groups other than the file's", nodeCommand(dir + "/vdn.pt", reward_path), "was fitted on", {"foot_force"}},
      {"bad baseline", nodeCommand(dir + "/vdn.pt", reward_path, {"_baseline:=median"}), "baseline", {}},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    clearNodeParameters();
    if (!cases[i].groups.empty()) ros::param::set("/cassie/feature_attribution/groups", cases[i].groups);
    const auto [rc, log] = run(cases[i].command, work + "/bad_node_" + std::to_string(i) + ".log", 30.0);
    EXPECT_EQ(rc, 1) << cases[i].name << ":\n" << log;
    EXPECT_NE(log.find("FATAL"), std::string::npos) << cases[i].name << ":\n" << log;
    EXPECT_NE(log.find(cases[i].fragment), std::string::npos) << cases[i].name << ":\n" << log;
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_feature_attribution");
  ros::NodeHandle pnh("~");
  pnh.param<std::string>("reward", reward_path, "test/data/reward_small_a.yaml");
  work = "/tmp/cassie_irl_test_attribution_" + std::to_string(getpid());
  std::filesystem::create_directories(work);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  if (rc == 0) std::filesystem::remove_all(work);  // kept for a look when a test failed
  return rc;
}
