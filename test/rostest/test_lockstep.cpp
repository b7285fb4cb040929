// rostest (lockstep.test): two identical lockstep runs; zero misses, targets answer their step,
// bit-identical state streams; the reset service.
#include <cassie_irl/BridgeStats.h>
#include <cassie_irl/CassieState.h>
#include <cassie_irl/PDTarget.h>
#include <cassie_irl/ResetEpisode.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <map>
#include <mutex>

#include "../wire_bytes.h"

namespace {

struct StreamRun {
  std::mutex mutex;
  std::vector<cassie_irl::CassieState> states;
  std::vector<cassie_irl::PDTarget> targets;
  cassie_irl::BridgeStats::ConstPtr stats;
  ros::Subscriber state_sub, target_sub, stats_sub;

  void subscribe(ros::NodeHandle& nh, const std::string& ns) {
    state_sub =
        nh.subscribe<cassie_irl::CassieState>(ns + "/state", 2000, [this](const cassie_irl::CassieState::ConstPtr& m) {
          std::lock_guard<std::mutex> l(mutex);
          states.push_back(*m);
        });
    target_sub =
        nh.subscribe<cassie_irl::PDTarget>(ns + "/pd_target", 2000, [this](const cassie_irl::PDTarget::ConstPtr& m) {
          std::lock_guard<std::mutex> l(mutex);
          targets.push_back(*m);
        });
    stats_sub = nh.subscribe<cassie_irl::BridgeStats>(ns + "/sim_bridge/stats", 10,
                                                      [this](const cassie_irl::BridgeStats::ConstPtr& m) {
                                                        std::lock_guard<std::mutex> l(mutex);
                                                        stats = m;
                                                      });
  }
  std::size_t numStates() {
    std::lock_guard<std::mutex> l(mutex);
    return states.size();
  }
};

std::vector<std::uint8_t> bytes(cassie_irl::CassieState m) {
  m.header.seq = 0;
  return cassie_irl::test::wireBytes(m);
}

StreamRun run_a, run_b;

TEST(Lockstep, SixHundredStepsNoMissesAnsweredAndBitIdentical) {
  ros::NodeHandle pnh("~");
  int steps = 600;
  pnh.getParam("steps", steps);
  // one state per integrated step, plus the first state of each episode
  const std::size_t at_least = static_cast<std::size_t>(steps) + 1;
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(90.0);
  while (ros::ok() && ros::WallTime::now() < deadline &&
         (run_a.numStates() < at_least || run_b.numStates() < at_least)) {
    ros::WallDuration(0.05).sleep();
  }
  // until both streams have stopped (the bridges hold after `steps` integrated periods)
  for (std::size_t last = 0; ros::WallTime::now() < deadline;) {
    ros::WallDuration(1.5).sleep();
    const std::size_t now = run_a.numStates() + run_b.numStates();
    if (now == last) break;
    last = now;
  }
  const std::size_t expected = run_a.numStates();
  for (StreamRun* r : {&run_a, &run_b}) {
    std::lock_guard<std::mutex> l(r->mutex);
    ASSERT_EQ(r->states.size(), expected) << "both runs publish the same number of states";
    std::size_t integrated = 0;
    for (const auto& s : r->states) integrated += (s.step > 0);
    EXPECT_EQ(integrated, static_cast<std::size_t>(steps)) << "one state per integrated step";
    ASSERT_TRUE(r->stats) << "no stats from sim_bridge";
    EXPECT_EQ(r->stats->missed_steps, 0u);
    EXPECT_EQ(r->stats->control_steps, expected);
    // every target answers a published state: same episode, step and stamp
    std::map<std::pair<std::uint64_t, std::uint64_t>, ros::Time> published;
    for (const auto& s : r->states) published[std::make_pair(s.episode, s.step)] = s.header.stamp;
    std::size_t control = 0;
    for (const auto& t : r->targets) {
      auto it = published.find(std::make_pair(t.episode, t.step));
      ASSERT_NE(it, published.end()) << "target for episode " << t.episode << " step " << t.step << " answers no state";
      EXPECT_EQ(it->second, t.header.stamp);
      if (t.mode == cassie_irl::PDTarget::MODE_CONTROL) ++control;
    }
    EXPECT_GE(control, expected) << "one controller answer per state";
    // steps count up within an episode; stamps strictly increase
    for (std::size_t i = 1; i < r->states.size(); ++i) {
      const auto& p = r->states[i - 1];
      const auto& s = r->states[i];
      EXPECT_LT(p.header.stamp, s.header.stamp);
      if (s.episode == p.episode) {
        EXPECT_EQ(s.step, p.step + 1);
      } else {
        EXPECT_TRUE(p.done) << "an episode ends on a done state";
        EXPECT_EQ(s.step, 0u);
      }
    }
  }
  // the two runs: bit-identical state streams
  std::lock_guard<std::mutex> la(run_a.mutex), lb(run_b.mutex);
  std::size_t episodes = run_a.states.back().episode + 1;
  for (std::size_t i = 0; i < expected; ++i) {
    ASSERT_EQ(bytes(run_a.states[i]), bytes(run_b.states[i])) << "state " << i << " differs";
  }
  // the gantry let go at 0.5 s and the robot fell: episodes ended and restarted
  EXPECT_GE(episodes, 2u);
  std::cout << "lockstep: " << expected << " states per run, " << episodes << " episodes, missed "
            << run_a.stats->missed_steps << "/" << run_b.stats->missed_steps << "\n";
}

TEST(Lockstep, ResetServiceStartsANewEpisode) {
  ros::NodeHandle nh;
  ros::ServiceClient client = nh.serviceClient<cassie_irl::ResetEpisode>("/a/reset_episode");
  ASSERT_TRUE(client.waitForExistence(ros::Duration(10.0)));
  const std::size_t before = run_a.numStates();
  const std::uint64_t last_episode = [] {
    std::lock_guard<std::mutex> l(run_a.mutex);
    return run_a.states.back().episode;
  }();
  cassie_irl::ResetEpisode srv;
  srv.request.terrain = "sine";
  srv.request.seed = 5;
  srv.request.x = 0.2;
  srv.request.gantry = cassie_irl::ResetEpisode::Request::GANTRY_HOLD;
  ASSERT_TRUE(client.call(srv));
  EXPECT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_EQ(srv.response.episode, last_episode + 1);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(10.0);
  while (run_a.numStates() == before && ros::WallTime::now() < deadline) ros::WallDuration(0.02).sleep();
  {
    std::lock_guard<std::mutex> l(run_a.mutex);
    ASSERT_GT(run_a.states.size(), before);
    const auto& s = run_a.states[before];
    EXPECT_EQ(s.episode, last_episode + 1);
    EXPECT_EQ(s.step, 0u);
    EXPECT_TRUE(s.on_gantry);
    EXPECT_NEAR(s.pelvis_pose.position.x, 0.2, 0.05);
  }
  // a bad terrain name is refused with the valid names, and nothing breaks
  srv.request.terrain = "lava";
  ASSERT_TRUE(client.call(srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("flat"), std::string::npos) << srv.response.message;
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_lockstep");
  ros::NodeHandle nh;
  run_a.subscribe(nh, "/a");
  run_b.subscribe(nh, "/b");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
