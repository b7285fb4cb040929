// rostest (policy_safety.test): the policy node's safety behaviour, the test acting as the robot.
#include <cassie_irl/CassieState.h>
#include <cassie_irl/PDTarget.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <atomic>
#include <cmath>
#include <mutex>
#include <thread>

#include "cassie_irl/model/urdf_model.h"
#include "cassie_irl/ros/conversions.h"

using cassie_irl::CassieState;
using cassie_irl::PDTarget;

namespace {

struct Received {
  PDTarget msg;
  ros::WallTime at;
};

std::mutex mutex;
std::vector<Received> received, clamp_received;
CassieState base;
ros::Publisher state_pub, clamp_pub;
double stale_timeout = 0.05, slack = 0.15;

// publishes state, copies of base with a step counter, at 100 Hz while running
class Robot {
 public:
  void start(std::function<void(CassieState&)> edit = nullptr) {
    stop();
    running_ = true;
    thread_ = std::thread([this, edit] {
      while (running_) {
        CassieState s = base;
        s.step = step_++;
        s.header.stamp = ros::Time(ros::WallTime::now().toSec());
        if (edit) edit(s);
        state_pub.publish(s);
        clamp_pub.publish(s);
        ros::WallDuration(0.01).sleep();
      }
    });
  }
  void stop() {
    running_ = false;
    if (thread_.joinable()) thread_.join();
  }
  std::uint64_t step() const { return step_; }

 private:
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<std::uint64_t> step_{0};
};
Robot robot;

// the first target received after `since` that satisfies pred; waits up to `wait` s
bool waitFor(const ros::WallTime& since, double wait, std::function<bool(const PDTarget&)> pred, Received* out) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(wait);
  while (ros::WallTime::now() < deadline) {
    {
      std::lock_guard<std::mutex> l(mutex);
      for (const Received& r : received) {
        if (r.at >= since && pred(r.msg)) {
          if (out) *out = r;
          return true;
        }
      }
    }
    ros::WallDuration(0.002).sleep();
  }
  return false;
}

bool isDamping(const PDTarget& t) {
  if (t.mode != PDTarget::MODE_DAMPING || t.kp.size() != 10) return false;
  for (std::size_t m = 0; m < 10; ++m) {
    if (t.kp[m] != 0.0 || t.kd[m] <= 0.0 || t.torque[m] != 0.0) return false;
  }
  return true;
}

bool isControl(const PDTarget& t) { return t.mode == PDTarget::MODE_CONTROL; }

void expectControlResumes(const char* after) {
  const ros::WallTime t = ros::WallTime::now();
  robot.start();
  EXPECT_TRUE(waitFor(t, 2.0, isControl, nullptr)) << "controller did not resume after " << after;
  ros::WallDuration(0.2).sleep();
  std::lock_guard<std::mutex> l(mutex);
  // after recovery every answer is the controller's again
  EXPECT_TRUE(isControl(received.back().msg)) << after;
}

TEST(PolicySafety, AnswersGoodStatesWithTheController) {
  const ros::WallTime t = ros::WallTime::now();
  robot.start();
  Received r;
  ASSERT_TRUE(waitFor(t, 10.0, isControl, &r)) << "no controller target for good states";
  EXPECT_EQ(r.msg.position.size(), 10u);
  EXPECT_GT(r.msg.kp[0], 0.0);
}

TEST(PolicySafety, NanStateGetsDampingWithinTheTimeout) {
  robot.stop();
  const ros::WallTime t = ros::WallTime::now();
  CassieState bad = base;
  bad.step = robot.step() + 1000;
  bad.joint_position[3] = std::nan("");
  state_pub.publish(bad);
  Received r;
  ASSERT_TRUE(waitFor(
      t, stale_timeout + slack, [&](const PDTarget& m) { return m.step == bad.step; }, &r));
  EXPECT_TRUE(isDamping(r.msg)) << "a NaN state must be answered with the damping command";
  std::cout << "NaN state -> damping in " << (r.at - t).toSec() * 1e3 << " ms\n";
  expectControlResumes("a NaN state");
}

TEST(PolicySafety, WrongSizeStateGetsDampingWithinTheTimeout) {
  robot.stop();
  const ros::WallTime t = ros::WallTime::now();
  CassieState bad = base;
  bad.step = robot.step() + 2000;
  bad.joint_velocity.resize(13);
  state_pub.publish(bad);
  Received r;
  ASSERT_TRUE(waitFor(
      t, stale_timeout + slack, [&](const PDTarget& m) { return m.step == bad.step; }, &r));
  EXPECT_TRUE(isDamping(r.msg)) << "a wrong-size state must be answered with the damping command";
  std::cout << "wrong-size state -> damping in " << (r.at - t).toSec() * 1e3 << " ms\n";
  expectControlResumes("a wrong-size state");
}

TEST(PolicySafety, StaleStreamGetsDampingWithinTheTimeoutAndRecovers) {
  robot.start();
  ros::WallDuration(0.3).sleep();
  robot.stop();
  const ros::WallTime t = ros::WallTime::now();
  Received r;
  ASSERT_TRUE(waitFor(t, stale_timeout + slack, isDamping, &r)) << "no damping command on a stale stream";
  const double latency = (r.at - t).toSec();
  EXPECT_GE(latency, stale_timeout * 0.5) << "damping too early: the stream was not stale yet";
  std::cout << "stale stream -> damping " << latency * 1e3 << " ms after the last state (timeout "
            << stale_timeout * 1e3 << " ms)\n";
  // it keeps sending damping while stale
  ros::WallDuration(0.2).sleep();
  {
    std::lock_guard<std::mutex> l(mutex);
    std::size_t damping = 0;
    for (const Received& x : received) damping += (x.at > r.at && isDamping(x.msg));
    EXPECT_GE(damping, 5u);
  }
  expectControlResumes("a stale stream");
}

TEST(PolicySafety, TargetsAreClampedToJointLimits) {
  robot.start();
  ros::WallDuration(0.5).sleep();
  robot.stop();
  const cassie_irl::model::UrdfModel urdf(cassie_irl::sim::resolvePath("urdf/cassie.urdf"));
  std::lock_guard<std::mutex> l(mutex);
  ASSERT_FALSE(clamp_received.empty());
  std::size_t at_limit = 0;
  for (const Received& r : clamp_received) {
    if (r.msg.mode != PDTarget::MODE_CONTROL) continue;
    for (std::size_t m = 0; m < 10; ++m) {
      const auto [lo, hi] = urdf.limits(std::string(cassie_irl::model::kMotorNames[m]));
      EXPECT_GE(r.msg.position[m], lo);
      EXPECT_LE(r.msg.position[m], hi);
      at_limit += (r.msg.position[m] == lo || r.msg.position[m] == hi);
    }
  }
  EXPECT_GT(at_limit, 0u) << "an action scale of 1000 must drive targets to the limits";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_policy_safety");
  ros::NodeHandle nh, pnh("~");
  pnh.getParam("stale_timeout", stale_timeout);
  pnh.getParam("slack", slack);
  // a plausible state: CassieSim's standing reset, as the bridge would publish it
  cassie_irl::sim::CassieSim sim(cassie_irl::sim::SimConfig{});
  sim.reset();
  cassie_irl::graph::StateMeta meta;
  cassie_irl::graph::createStateMsg(sim.sensors(), meta, base);
  state_pub = nh.advertise<CassieState>("/cassie/state", 10);
  clamp_pub = nh.advertise<CassieState>("/clamp/state", 10);
  auto sub = nh.subscribe<PDTarget>("/cassie/pd_target", 1000,
                                    boost::function<void(const PDTarget::ConstPtr&)>([](const PDTarget::ConstPtr& m) {
                                      std::lock_guard<std::mutex> l(mutex);
                                      received.push_back({*m, ros::WallTime::now()});
                                    }),
                                    ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  auto sub2 = nh.subscribe<PDTarget>("/clamp/pd_target", 1000,
                                     boost::function<void(const PDTarget::ConstPtr&)>([](const PDTarget::ConstPtr& m) {
                                       std::lock_guard<std::mutex> l(mutex);
                                       clamp_received.push_back({*m, ros::WallTime::now()});
                                     }));
  ros::AsyncSpinner spinner(2);
  spinner.start();
  // wait for both policies to connect
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
  while (ros::WallTime::now() < deadline && (state_pub.getNumSubscribers() == 0 || clamp_pub.getNumSubscribers() == 0 ||
                                             sub.getNumPublishers() == 0 || sub2.getNumPublishers() == 0)) {
    ros::WallDuration(0.05).sleep();
  }
  const int rc = RUN_ALL_TESTS();
  robot.stop();
  return rc;
}
