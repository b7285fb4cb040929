// rostest (realtime.test): PD-loop and state-stream rates over 5 s of wall clock.
#include <cassie_irl/BridgeStats.h>
#include <cassie_irl/CassieState.h>
#include <cassie_irl/PDTarget.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <mutex>

namespace {

std::mutex mutex;
std::vector<cassie_irl::CassieState::ConstPtr> states;
std::vector<ros::WallTime> arrivals;
std::vector<cassie_irl::BridgeStats::ConstPtr> stats;
std::size_t targets = 0;
bool recording = false;

TEST(Realtime, PdLoopAndStateStreamKeepTheirRates) {
  ros::NodeHandle pnh("~");
  double seconds = 5.0, physics_rate = 2000.0, tolerance = 0.25;
  int control_steps = 60;
  pnh.getParam("seconds", seconds);
  pnh.getParam("physics_rate", physics_rate);
  pnh.getParam("control_steps", control_steps);
  pnh.getParam("tolerance", tolerance);
  const double state_rate = physics_rate / control_steps;

  // wait for the stream, skip the start-up second, then record
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
  while (ros::WallTime::now() < deadline) {
    {
      std::lock_guard<std::mutex> l(mutex);
      if (!states.empty()) break;
    }
    ros::WallDuration(0.05).sleep();
  }
  ros::WallDuration(1.2).sleep();
  {
    std::lock_guard<std::mutex> l(mutex);
    ASSERT_FALSE(states.empty()) << "no state from sim_bridge in realtime mode";
    states.clear();
    arrivals.clear();
    stats.clear();
    targets = 0;
    recording = true;
  }
  const ros::WallTime t0 = ros::WallTime::now();
  ros::WallDuration(seconds).sleep();
  const double elapsed = (ros::WallTime::now() - t0).toSec();
  std::lock_guard<std::mutex> l(mutex);
  recording = false;

  const double measured_state_rate = states.size() / elapsed;
  EXPECT_NEAR(measured_state_rate, state_rate, tolerance * state_rate);
  // the states' own stamps (wall clock at publication) span the same time
  ASSERT_GE(states.size(), 2u);
  const double stamped = (states.back()->header.stamp - states.front()->header.stamp).toSec();
  EXPECT_NEAR((states.size() - 1) / stamped, state_rate, tolerance * state_rate);
  for (std::size_t i = 1; i < states.size(); ++i) {
    if (states[i]->episode == states[i - 1]->episode) EXPECT_EQ(states[i]->step, states[i - 1]->step + 1);
  }
  // the PD loop, from the bridge's own count of ticks
  double window = 0.0, ticks = 0.0, jitter = 0.0;
  for (const auto& s : stats) {
    window += s->window_s;
    ticks += s->physics_rate_hz * s->window_s;
    jitter = std::max(jitter, s->tick_jitter_us);
  }
  ASSERT_GE(stats.size(), 3u) << "sim_bridge publishes stats once a second";
  const double measured_physics_rate = ticks / window;
  EXPECT_NEAR(measured_physics_rate, physics_rate, tolerance * physics_rate);
  // the policy answered (its targets reach the bridge and are applied)
  EXPECT_GE(targets, states.size() * 9 / 10);
  std::cout << "realtime: state stream " << measured_state_rate << " Hz (configured " << state_rate << "), PD loop "
            << measured_physics_rate << " Hz (configured " << physics_rate << "), worst-window tick jitter " << jitter
            << " us\n";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_realtime");
  ros::NodeHandle nh;
  auto s1 = nh.subscribe<cassie_irl::CassieState>(
      "/cassie/state", 100,
      boost::function<void(const cassie_irl::CassieState::ConstPtr&)>([](const cassie_irl::CassieState::ConstPtr& m) {
        std::lock_guard<std::mutex> l(mutex);
        if (recording || states.empty()) {
          states.push_back(m);
          arrivals.push_back(ros::WallTime::now());
        }
      }));
  auto s2 = nh.subscribe<cassie_irl::BridgeStats>(
      "/cassie/sim_bridge/stats", 10,
      boost::function<void(const cassie_irl::BridgeStats::ConstPtr&)>([](const cassie_irl::BridgeStats::ConstPtr& m) {
        std::lock_guard<std::mutex> l(mutex);
        if (recording) stats.push_back(m);
      }));
  auto s3 = nh.subscribe<cassie_irl::PDTarget>(
      "/cassie/pd_target", 100,
      boost::function<void(const cassie_irl::PDTarget::ConstPtr&)>([](const cassie_irl::PDTarget::ConstPtr& m) {
        std::lock_guard<std::mutex> l(mutex);
        if (recording && m->mode == cassie_irl::PDTarget::MODE_CONTROL) ++targets;
      }));
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
