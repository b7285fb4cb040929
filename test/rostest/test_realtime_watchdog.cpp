// rostest (realtime_watchdog.test, udp_watchdog.test): the robot side's realtime command watchdog, in
// sim_bridge (realtime) and in cassie_udp_driver against cassie_udp_sim (the same RobotSide code).
#include <cassie_irl/BridgeStats.h>
#include <cassie_irl/CassieState.h>
#include <cassie_irl/PDTarget.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cmath>
#include <mutex>

#include "cassie_irl/ros/conversions.h"

namespace {

constexpr double kTorque = 5.0;  // N m, the distinctive command
std::mutex mutex;
std::vector<std::pair<ros::WallTime, bool>> states;  // arrival, delivering the commanded torque
std::uint64_t trips = 0;

bool commanded(const cassie_irl::CassieState& m) {
  for (double t : m.motor_torque) {
    if (std::abs(t - kTorque) > 1e-3) return false;
  }
  return m.motor_torque.size() == 10;
}

void publishFor(ros::Publisher& pub, double seconds) {
  cassie_irl::sim::MotorCommand t;
  t.tau_ff.fill(kTorque);  // kp = kd = 0
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::WallTime::now() < end) {
    cassie_irl::PDTarget msg;
    std_msgs::Header h;
    h.stamp = ros::Time(ros::WallTime::now().toSec());
    cassie_irl::graph::createPdTargetMsg(t, h, 0, 0, cassie_irl::PDTarget::MODE_CONTROL, msg);
    pub.publish(msg);
    ros::WallDuration(0.03).sleep();  // one per control period, as a policy
  }
}

// the first state after `from` whose delivered torque is (or is not) the commanded one
double firstAfter(const ros::WallTime& from, bool want) {
  std::lock_guard<std::mutex> l(mutex);
  for (const auto& [at, c] : states) {
    if (at > from && c == want) return (at - from).toSec();
  }
  return 1e9;
}

}  // namespace

TEST(RealtimeWatchdog, DampsWithinTheTimeoutWhenTargetsStopAndRecovers) {
  ros::NodeHandle nh, pnh("~");
  double timeout = 0.05, slack = 0.15;
  pnh.getParam("timeout", timeout);
  pnh.getParam("slack", slack);
  std::string stats_topic = "/cassie/sim_bridge/stats";
  pnh.getParam("stats_topic", stats_topic);
  ros::Publisher pub = nh.advertise<cassie_irl::PDTarget>("/cassie/pd_target", 10);
  ros::Subscriber s1 = nh.subscribe<cassie_irl::CassieState>(
      "/cassie/state", 100, boost::function<void(const cassie_irl::CassieState::ConstPtr&)>([](const auto& m) {
        std::lock_guard<std::mutex> l(mutex);
        states.emplace_back(ros::WallTime::now(), commanded(*m));
      }));
  ros::Subscriber s2 = nh.subscribe<cassie_irl::BridgeStats>(
      stats_topic, 10, boost::function<void(const cassie_irl::BridgeStats::ConstPtr&)>([](const auto& m) {
        std::lock_guard<std::mutex> l(mutex);
        trips = m->watchdog_trips;
      }));
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
  while ((pub.getNumSubscribers() == 0 || s1.getNumPublishers() == 0) && ros::WallTime::now() < deadline) {
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_GT(pub.getNumSubscribers(), 0u) << "sim_bridge did not subscribe to /cassie/pd_target";

  // commanded: the bridge delivers the torque
  const ros::WallTime start = ros::WallTime::now();
  publishFor(pub, 1.5);
  const ros::WallTime stop = ros::WallTime::now();
  EXPECT_LT(firstAfter(start, true), 0.5) << "the bridge never delivered the commanded torque";
  {
    std::lock_guard<std::mutex> l(mutex);
    int delivered = 0, during = 0;
    for (const auto& [at, c] : states) {
      if (at > start + ros::WallDuration(0.5) && at < stop) {
        ++during;
        delivered += c ? 1 : 0;
      }
    }
    EXPECT_GT(during, 20);
    EXPECT_GE(delivered, during - 2) << "targets every 30 ms must not trip a 50 ms watchdog";
  }
  // stopped: damping within the timeout (+ a control period of state resolution + slack)
  ros::WallDuration(1.5).sleep();
  const double latency = firstAfter(stop, false);
  std::cout << "[watchdog] the commanded torque ended " << latency * 1e3 << " ms after the last target (timeout "
            << timeout * 1e3 << " ms)\n";
  EXPECT_LT(latency, timeout + 0.03 + slack);
  EXPECT_GT(latency, timeout - 0.03);  // not before the timeout (one state period of resolution)
  {
    std::lock_guard<std::mutex> l(mutex);
    for (const auto& [at, c] : states) {
      if (at > stop + ros::WallDuration(timeout + 0.03 + slack)) EXPECT_FALSE(c) << "an old target applied again";
    }
  }
  // targets return: obeyed again
  const ros::WallTime resume = ros::WallTime::now();
  publishFor(pub, 1.2);
  const double back = firstAfter(resume, true);
  std::cout << "[watchdog] targets obeyed again " << back * 1e3 << " ms after they returned\n";
  EXPECT_LT(back, 0.1 + slack);
  ros::WallDuration(1.2).sleep();  // a stats message (1 Hz)
  std::lock_guard<std::mutex> l(mutex);
  EXPECT_GE(trips, 1u);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_realtime_watchdog");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
