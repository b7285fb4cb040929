// rostest (demonstrations.test): the demonstration launch file's bag against the live stream.
#include <cassie_irl/CassieState.h>
#include <cassie_irl/PDTarget.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <filesystem>
#include <map>
#include <mutex>

#include "cassie_irl/env/imitation.h"
#include "cassie_irl/env/stream_view_factory.h"
#include "cassie_irl/ros/conversions.h"
#include "cassie_irl/ros/demonstrations.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;
using Key = std::pair<std::uint64_t, std::uint64_t>;

namespace {
std::mutex mutex;
std::map<Key, sim::SensorSnapshot> states;
std::map<Key, sim::MotorArray> targets;
std::string bag_path;

void onState(const CassieState::ConstPtr& m) {
  sim::SensorSnapshot s;
  std::string e;
  if (!graph::readStateMsg(*m, s, &e)) return;
  std::lock_guard<std::mutex> l(mutex);
  states[{m->episode, m->step}] = s;
}

void onTarget(const PDTarget::ConstPtr& m) {
  sim::MotorCommand t;
  std::string e;
  if (!graph::readPdTargetMsg(*m, t, &e)) return;
  std::lock_guard<std::mutex> l(mutex);
  targets[{m->episode, m->step}] = t.q;
}
}  // namespace

TEST(Demonstrations, TheLaunchFilesBagReadsBackIntoTheStreamsTransitions) {
  // rosbag record closes the bag (renames it from .active) once it has its message limit
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(90.0);
  while (!std::filesystem::exists(bag_path) && ros::WallTime::now() < deadline) ros::WallDuration(0.2).sleep();
  ASSERT_TRUE(std::filesystem::exists(bag_path)) << "no closed bag at " << bag_path;
  ros::WallDuration(0.5).sleep();
  graph::DemonstrationReaderConfig rc;
  graph::DemonstrationStats st;
  const rl::ReplayBuffer b = graph::readDemonstrations(bag_path, rc, &st);
  EXPECT_EQ(st.episodes, 2);
  EXPECT_EQ(st.transitions, 60);  // 30 steps per episode: the last state of each is answered but ends it
  ASSERT_EQ(b.size(), 60);
  long falls = 0;
  for (long i = 0; i < b.size(); ++i) falls += b.terminated(i) > 0;
  EXPECT_EQ(falls, 0) << "the shipped expert should not fall in 30 steps";

  // content: transition i of episode e is (state e,i ; target e,i ; state e,i+1) of the stream
  const env::ImitationStreamView view = env::loadStreamView(graph::streamViewFiles(rc)).view;
  std::lock_guard<std::mutex> l(mutex);
  ASSERT_FALSE(states.empty());
  const std::uint64_t first_episode = states.begin()->first.first;
  double obs[env::kObsDim], next[env::kObsDim], act[env::kActDim], worst = 0.0;
  for (long i = 0; i < b.size(); ++i) {
    const Key k{first_episode + i / 30, static_cast<std::uint64_t>(i % 30)};
    ASSERT_TRUE(states.count(k) && targets.count(k) && states.count({k.first, k.second + 1})) << "step " << i;
    view.observation(states[k], k.second, obs);
    view.observation(states[{k.first, k.second + 1}], k.second + 1, next);
    view.action(targets[k], k.second, act);
    for (int j = 0; j < env::kObsDim; ++j) {
      worst = std::max({worst, std::abs(b.obs(i)[j] - obs[j]), std::abs(b.nextObs(i)[j] - next[j])});
    }
    for (int j = 0; j < env::kActDim; ++j) worst = std::max(worst, std::abs(b.action(i)[j] - act[j]));
  }
  EXPECT_LT(worst, 1e-5);  // the buffer stores float
  std::cout << "[demonstrations] " << st.transitions << " transitions over " << st.episodes
            << " episodes; worst difference to the stream " << worst << "\n";
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_demonstrations_launch");
  ros::NodeHandle nh, pnh("~");
  pnh.getParam("bag", bag_path);
  std::filesystem::remove(bag_path);
  ros::Subscriber s1 = nh.subscribe("/cassie/state", 1000, onState);
  ros::Subscriber s2 = nh.subscribe("/cassie/pd_target", 1000, onTarget);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
