// rostest (reward_net.test): reward_net against the core on the live lockstep stream.
#include <cassie_irl/CassieState.h>
#include <cassie_irl/EvaluateReward.h>
#include <cassie_irl/NetworkWeights.h>
#include <cassie_irl/PDTarget.h>
#include <cassie_irl/RewardTerms.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "cassie_irl/control/imitation_policy_controller.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/env/stream_view_factory.h"
#include "cassie_irl/model/urdf_model.h"
#include "cassie_irl/rl/reward_model.h"
#include "cassie_irl/ros/conversions.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;
using Key = std::pair<std::uint64_t, std::uint64_t>;

namespace {

std::mutex mutex;
std::map<Key, sim::SensorSnapshot> states;
std::map<Key, sim::MotorArray> targets;
std::vector<RewardTerms> rewards;
std::vector<std::pair<Key, sim::MotorArray>> swap_targets;  // the imitation policy's, in arrival order
std::string path_a, path_b;

std::string readFile(const std::string& path) {
  std::ifstream f(sim::resolvePath(path));
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// config/imitation.yaml, urdf/cassie.xml, config/gait/walk.traj, start phase 0
env::ImitationStreamView makeView() { return env::loadStreamView({}).view; }

// waits until pred holds on the received rewards (under the lock), up to `wait` s
bool waitFor(double wait, const std::function<bool()>& pred) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(wait);
  while (ros::WallTime::now() < deadline) {
    {
      std::lock_guard<std::mutex> l(mutex);
      if (pred()) return true;
    }
    ros::WallDuration(0.01).sleep();
  }
  return false;
}

// checks every reward message from index `from` against the core with `model`; returns how many
int checkAgainstCore(std::size_t from, const rl::RewardModel& model, std::uint32_t version) {
  static const env::ImitationStreamView view = makeView();
  // reward k goes out when reward_net has state k + 1; the test's own copy of that state comes on
  // another connection and may still be on its way: let it land
  ros::WallDuration(0.5).sleep();
  std::lock_guard<std::mutex> l(mutex);
  int checked = 0;
  for (std::size_t i = from; i < rewards.size(); ++i) {
    const RewardTerms& r = rewards[i];
    const auto s = states.find({r.episode, r.step});
    const auto t = targets.find({r.episode, r.step});
    const auto n = states.find({r.episode, r.step + 1});
    if (s == states.end() || t == targets.end() || n == states.end()) continue;  // the test missed one
    double obs[env::kObsDim], act[env::kActDim];
    view.observation(s->second, r.step, obs);
    view.action(t->second, r.step, act);
    EXPECT_EQ(r.reward_version, version) << "step " << r.step;
    EXPECT_NEAR(r.r_theta, model.evaluate(obs, act), 1e-9) << "step " << r.step;
    const env::ImitationTerms terms = view.reward(n->second, r.step);
    EXPECT_NEAR(r.r_imitation, terms.total, 1e-9) << "step " << r.step;
    EXPECT_NEAR(r.r_imitation_joint + r.r_imitation_com + r.r_imitation_orient, r.r_imitation, 1e-9);
    // r_h and r_v of the step, and the configured sum (config/imitation.yaml: r_I alone)
    EXPECT_NEAR(r.r_hand, env::handReward(n->second, act, env::kActDim, env::HandRewardConfig{}), 1e-9);
    EXPECT_GT(r.r_regulariser, 0.0);
    EXPECT_LE(r.r_regulariser, 3.0);
    EXPECT_NEAR(r.r_total, terms.total, 1e-9);
    ++checked;
  }
  return checked;
}

void onState(const CassieState::ConstPtr& m) {
  sim::SensorSnapshot s;
  std::string e;
  if (!graph::readStateMsg(*m, s, &e)) return;
  std::lock_guard<std::mutex> l(mutex);
  states[{m->episode, m->step}] = s;
}

void onTarget(const PDTarget::ConstPtr& m) {
  if (m->mode == PDTarget::MODE_DAMPING) return;
  sim::MotorCommand t;
  std::string e;
  if (!graph::readPdTargetMsg(*m, t, &e)) return;
  std::lock_guard<std::mutex> l(mutex);
  targets[{m->episode, m->step}] = t.q;
}

void onSwapTarget(const PDTarget::ConstPtr& m) {
  if (m->mode == PDTarget::MODE_DAMPING) return;
  sim::MotorCommand t;
  std::string e;
  if (!graph::readPdTargetMsg(*m, t, &e)) return;
  std::lock_guard<std::mutex> l(mutex);
  swap_targets.push_back({{m->episode, m->step}, t.q});
}

// how many of the imitation policy's targets from index `from` on match `controller` (clamped to
// the joint limits as the node does), and how many were compared
std::pair<int, int> matchSwap(std::size_t from, control::ImitationPolicyController& controller) {
  static const model::UrdfModel urdf(sim::resolvePath("urdf/cassie.urdf"));
  std::lock_guard<std::mutex> l(mutex);
  int match = 0, compared = 0;
  for (std::size_t i = from; i < swap_targets.size(); ++i) {
    const auto s = states.find(swap_targets[i].first);
    if (s == states.end()) continue;
    const sim::MotorCommand want = controller.act(s->second);
    bool same = true;
    for (std::size_t m = 0; m < model::kNumMotors; ++m) {
      const auto [lo, hi] = urdf.limits(std::string(model::kMotorNames[m]));
      same = same && std::abs(std::clamp(want.q[m], lo, hi) - swap_targets[i].second[m]) < 1e-9;
    }
    match += same;
    ++compared;
  }
  return {match, compared};
}

void onReward(const RewardTerms::ConstPtr& m) {
  std::lock_guard<std::mutex> l(mutex);
  rewards.push_back(*m);
}

}  // namespace

TEST(RewardNet, OneRewardPerStepMatchingTheCoreThenNewWeights) {
  ros::NodeHandle nh;
  ASSERT_TRUE(waitFor(60.0, [] { return rewards.size() >= 200; })) << "reward_net published " << rewards.size();
  const rl::RewardModel a = rl::RewardModel::fromFile(sim::resolvePath(path_a), env::kObsDim, env::kActDim);
  const int checked_a = checkAgainstCore(0, a, a.version());
  EXPECT_GE(checked_a, 150);
  {
    // exactly one message per (episode, step), contiguous within each episode
    std::lock_guard<std::mutex> l(mutex);
    std::map<std::uint64_t, std::vector<std::uint64_t>> steps;
    for (const RewardTerms& r : rewards) steps[r.episode].push_back(r.step);
    for (auto& [episode, v] : steps) {
      for (std::size_t i = 1; i < v.size(); ++i) EXPECT_EQ(v[i], v[i - 1] + 1) << "episode " << episode;
    }
  }

  // new weights from "the trainer": the node switches to version 5
  ros::Publisher weights = nh.advertise<NetworkWeights>("/ipmd/reward_weights", 1, true);
  NetworkWeights w;
  w.kind = "reward";
  w.version = 5;
  w.yaml = readFile(path_b);
  weights.publish(w);
  std::size_t first_b = 0;
  ASSERT_TRUE(waitFor(30.0, [&] {
    for (std::size_t i = 0; i < rewards.size(); ++i) {
      if (rewards[i].reward_version == 5) return (first_b = i), true;
    }
    return false;
  }));
  const rl::RewardModel b = rl::RewardModel::fromText(readFile(path_b), path_b, env::kObsDim, env::kActDim);
  ASSERT_TRUE(waitFor(30.0, [&] { return rewards.size() >= first_b + 100; }));
  EXPECT_GE(checkAgainstCore(first_b, b, 5), 80);

  // a policy file, and a reward for observations of another size, are refused: the node keeps
  // version 5
  w.version = 6;
  w.yaml = readFile("config/policies/example_mlp.yaml");
  weights.publish(w);
  ros::WallDuration(0.3).sleep();
  w.version = 7;
  w.yaml = readFile(path_b);
  w.yaml.replace(w.yaml.find("obs_dim: 69"), 11, "obs_dim: 70");
  weights.publish(w);
  ros::WallDuration(0.5).sleep();
  std::size_t after_bad = 0;
  {
    std::lock_guard<std::mutex> l(mutex);
    after_bad = rewards.size();
  }
  ASSERT_TRUE(waitFor(30.0, [&] { return rewards.size() >= after_bad + 50; }));
  EXPECT_GE(checkAgainstCore(after_bad, b, 5), 40);

  // the batch service
  ros::ServiceClient client = nh.serviceClient<EvaluateReward>("/cassie/reward_net/evaluate");
  ASSERT_TRUE(client.waitForExistence(ros::Duration(5.0)));
  EvaluateReward srv;
  srv.request.count = 2;
  for (int i = 0; i < 2 * env::kObsDim; ++i) srv.request.observations.push_back(0.01 * (i % 13));
  for (int i = 0; i < 2 * env::kActDim; ++i) srv.request.actions.push_back(0.1 * (i % 7) - 0.3);
  ASSERT_TRUE(client.call(srv));
  ASSERT_TRUE(srv.response.ok) << srv.response.error;
  EXPECT_EQ(srv.response.reward_version, 5u);
  ASSERT_EQ(srv.response.rewards.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(srv.response.rewards[i],
                b.evaluate(&srv.request.observations[i * env::kObsDim], &srv.request.actions[i * env::kActDim]), 1e-12);
  }
  srv.request.count = 3;  // sizes that do not match: a clear refusal
  ASSERT_TRUE(client.call(srv));
  EXPECT_FALSE(srv.response.ok);
  EXPECT_NE(srv.response.error.find("count 3"), std::string::npos) << srv.response.error;
}

TEST(PolicyNode, PicksUpPublishedPolicyWeights) {
  ros::NodeHandle nh;
  ASSERT_TRUE(waitFor(60.0, [] { return swap_targets.size() >= 100; }));
  control::ImitationPolicyConfig ca, cb;
  ca.policy_file = "test/data/policy_small_a.yaml";
  cb.policy_file = "test/data/policy_small_b.yaml";
  control::ImitationPolicyController a(ca), b(cb);
  const auto [match_a, compared_a] = matchSwap(0, a);
  EXPECT_GE(compared_a, 80);
  EXPECT_EQ(match_a, compared_a) << "the imitation policy should run the file's network";

  ros::Publisher weights = nh.advertise<NetworkWeights>("/ipmd/policy_weights", 1, true);
  NetworkWeights bad;  // a reward is no policy: refused, the running network is kept
  bad.kind = "policy";
  bad.version = 2;
  bad.yaml = readFile(path_a);
  weights.publish(bad);
  ros::WallDuration(0.5).sleep();
  std::size_t mark = 0;
  {
    std::lock_guard<std::mutex> l(mutex);
    mark = swap_targets.size();
  }
  ASSERT_TRUE(waitFor(30.0, [&] { return swap_targets.size() >= mark + 50; }));
  const auto [kept, compared_kept] = matchSwap(mark, a);
  EXPECT_EQ(kept, compared_kept);

  NetworkWeights w;
  w.kind = "policy";
  w.version = 3;
  w.yaml = readFile(cb.policy_file);
  weights.publish(w);
  ros::WallDuration(0.5).sleep();  // the switch lands between two control steps
  {
    std::lock_guard<std::mutex> l(mutex);
    mark = swap_targets.size();
  }
  ASSERT_TRUE(waitFor(30.0, [&] { return swap_targets.size() >= mark + 80; }));
  const auto [match_b, compared_b] = matchSwap(mark, b);
  EXPECT_GE(compared_b, 60);
  EXPECT_EQ(match_b, compared_b) << "after version 3 the imitation policy should run the published network";
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_reward_net");
  ros::NodeHandle nh, pnh("~");
  pnh.getParam("reward_a", path_a);
  pnh.getParam("reward_b", path_b);
  ros::Subscriber s1 = nh.subscribe("/cassie/state", 1000, onState);
  ros::Subscriber s2 = nh.subscribe("/cassie/pd_target", 1000, onTarget);
  ros::Subscriber s4 = nh.subscribe("/swap/pd_target", 1000, onSwapTarget);
  ros::Subscriber s3 = nh.subscribe("/cassie/reward_net/reward", 1000, onReward);
  ros::AsyncSpinner spinner(3);
  spinner.start();
  return RUN_ALL_TESTS();
}
