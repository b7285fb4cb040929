// rostests target_intake_realtime.test and target_intake_lockstep.test: sim_bridge applies only
// well-formed, in-range targets from its configured publisher (~accept_targets_from, here this
// test node), counts the rest, and does not damp while valid targets flow; reset_episode refuses
// placements off the terrain map and unknown gantry values.
//
// This node plays the policy: kp = kd = 0 and kTorque of feed-forward on every motor, so a state's
// motor_torque (the delivered joint torque) says whose target the bridge applied: kTorque ours,
// -7 N m the intruder's (hostile_targets.py), anything else the damping command or a target of
// ours that should have been refused.
#include <cassie_irl/BridgeStats.h>
#include <cassie_irl/CassieState.h>
#include <cassie_irl/PDTarget.h>
#include <cassie_irl/ResetEpisode.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cmath>
#include <limits>
#include <mutex>

#include "cassie_irl/ros/conversions.h"

namespace {

using cassie_irl::PDTarget;
constexpr double kTorque = 5.0;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Seen {
  ros::WallTime at;
  std::uint64_t episode, step;
  bool ours;       // every motor delivers kTorque
  double torque0;  // what motor 0 delivers
  bool finite_imu;
};

std::mutex mutex;
std::vector<Seen> states;
cassie_irl::BridgeStats stats;
bool have_stats = false;

PDTarget ourTarget(std::uint64_t episode, std::uint64_t step) {
  cassie_irl::sim::MotorCommand t;
  t.tau_ff.fill(kTorque);  // kp = kd = 0, positions 0 (inert without stiffness)
  PDTarget msg;
  std_msgs::Header h;
  h.stamp = ros::Time(ros::WallTime::now().toSec());
  cassie_irl::graph::createPdTargetMsg(t, h, episode, step, PDTarget::MODE_CONTROL, msg);
  return msg;
}

// the malformed targets a broken or hostile sender might produce, each from the accepted publisher
std::vector<PDTarget> badTargets(std::uint64_t episode, std::uint64_t step) {
  std::vector<PDTarget> bad;
  PDTarget m = ourTarget(episode, step);
  m.position.resize(9);  // wrong size
  bad.push_back(m);
  m = ourTarget(episode, step);
  m.torque[2] = kNaN;
  bad.push_back(m);
  m = ourTarget(episode, step);  // a position far outside the knee's range, with stiffness
  m.kp.assign(10, 100.0);
  m.position[3] = 1e30;
  bad.push_back(m);
  m = ourTarget(episode, step);
  m.torque[0] = 1e30;
  bad.push_back(m);
  m = ourTarget(episode, step);
  m.kd[6] = 1e30;
  bad.push_back(m);
  m = ourTarget(episode, step);
  m.velocity[4] = -1e3;
  bad.push_back(m);
  m = ourTarget(episode, step);
  m.mode = 7;
  bad.push_back(m);
  m = ourTarget(episode, step);
  m.kp.clear();  // empty
  bad.push_back(m);
  return bad;
}

bool finiteImu(const cassie_irl::CassieState& s) {
  const auto& q = s.imu_orientation;
  const auto& w = s.imu_angular_velocity;
  const auto& a = s.imu_linear_acceleration;
  for (double v : {q.x, q.y, q.z, q.w, w.x, w.y, w.z, a.x, a.y, a.z, s.pelvis_pose.position.x}) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

class TargetIntake : public ::testing::Test {
 protected:
  void SetUp() override {
    pub_ = nh_.advertise<PDTarget>("/cassie/pd_target", 100);
    state_sub_ = nh_.subscribe<cassie_irl::CassieState>(
        "/cassie/state", 1000,
        boost::function<void(const cassie_irl::CassieState::ConstPtr&)>([this](const auto& m) { onState(m); }),
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
    stats_sub_ = nh_.subscribe<cassie_irl::BridgeStats>(
        "/cassie/sim_bridge/stats", 10,
        boost::function<void(const cassie_irl::BridgeStats::ConstPtr&)>([](const auto& m) {
          std::lock_guard<std::mutex> l(mutex);
          stats = *m;
          have_stats = true;
        }));
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
    while ((pub_.getNumSubscribers() == 0 || state_sub_.getNumPublishers() == 0) && ros::WallTime::now() < deadline) {
      ros::WallDuration(0.05).sleep();
    }
    ASSERT_GT(pub_.getNumSubscribers(), 0u) << "sim_bridge did not subscribe to /cassie/pd_target";
    std::string accepted;
    ASSERT_TRUE(nh_.getParam("/cassie/sim_bridge/accept_targets_from", accepted));
    ASSERT_EQ(accepted, ros::this_node::getName())
        << "the .test file must name this test node in sim_bridge's ~accept_targets_from";
  }

  // lockstep: answers every state (bad targets first, then ours) when answer_ is set
  virtual void onState(const cassie_irl::CassieState::ConstPtr& m) {
    {
      std::lock_guard<std::mutex> l(mutex);
      bool ours = m->motor_torque.size() == 10;
      for (double t : m->motor_torque) ours = ours && std::abs(t - kTorque) < 1e-3;
      states.push_back({ros::WallTime::now(), m->episode, m->step, ours,
                        m->motor_torque.empty() ? kNaN : m->motor_torque[0], finiteImu(*m)});
    }
    if (!answer_) return;
    for (const PDTarget& b : badTargets(m->episode, m->step)) {
      pub_.publish(b);
      ++bad_sent_;
    }
    pub_.publish(ourTarget(m->episode, m->step));
  }

  cassie_irl::BridgeStats latestStats(double wait_s) {
    ros::WallDuration(wait_s).sleep();  // stats come once a second
    std::lock_guard<std::mutex> l(mutex);
    EXPECT_TRUE(have_stats) << "no message on /cassie/sim_bridge/stats";
    return stats;
  }

  ros::NodeHandle nh_;
  ros::Publisher pub_;
  ros::Subscriber state_sub_, stats_sub_;
  std::atomic<bool> answer_{false};
  std::atomic<std::uint64_t> bad_sent_{0};
};

}  // namespace

// realtime: an intruder floods well-formed targets at 200 Hz and this node sends bursts of
// malformed ones between its valid targets (every 30 ms): every state delivers our torque, the
// watchdog never trips, every bad target is counted
TEST_F(TargetIntake, RealtimeAppliesOnlyValidTargetsOfTheConfiguredPublisher) {
  // the watchdog tripped once already (no target before this test began): count from here
  const std::uint64_t trips_before = latestStats(1.1).watchdog_trips;
  const ros::WallTime start = ros::WallTime::now();
  std::uint64_t sent_bad = 0;
  while (ros::WallTime::now() < start + ros::WallDuration(4.0)) {
    pub_.publish(ourTarget(0, 0));
    ros::WallDuration(0.005).sleep();
    for (const PDTarget& b : badTargets(0, 0)) {  // 8 per valid target: ~270 a second
      pub_.publish(b);
      ++sent_bad;
    }
    ros::WallDuration(0.025).sleep();
  }
  const ros::WallTime stop = ros::WallTime::now();
  const cassie_irl::BridgeStats s = latestStats(1.5);
  // a state delivers ours, the intruder's -7 N m, or (not ours, near zero on the gantry) the
  // damping command
  int during = 0, ours = 0, intruders = 0;
  double worst = kTorque;
  {
    std::lock_guard<std::mutex> l(mutex);
    for (const Seen& x : states) {
      if (x.at < start + ros::WallDuration(0.5) || x.at > stop) continue;
      ++during;
      if (x.ours) {
        ++ours;
      } else if (std::abs(x.torque0 - kTorque) > std::abs(worst - kTorque)) {
        worst = x.torque0;
      }
      if (std::abs(x.torque0 + 7.0) < 1e-3) ++intruders;
    }
  }
  std::cout << "[intake] realtime: " << ours << " of " << during
            << " states delivered our target (worst motor-0 torque " << worst << " N m); rejected "
            << s.rejected_targets << " of " << sent_bad << " malformed, " << s.foreign_targets
            << " foreign, watchdog trips " << s.watchdog_trips - trips_before << "\n";
  EXPECT_GT(during, 90);
  EXPECT_EQ(intruders, 0) << "the intruder's target reached the motors";
  // on a loaded 2-core machine a valid target can come later than the 50 ms watchdog allows (a
  // damped state and a trip, as realtime_watchdog.test tolerates); a flood that forced damping
  // would damp nearly every state (before the intake check: 98 of 118)
  EXPECT_GE(ours, during - 3) << "a foreign or malformed target reached the motors, or the flood forced damping "
                              << "(motor 0 delivered " << worst << " N m)";
  EXPECT_LE(s.watchdog_trips - trips_before, 2u) << "valid targets every 30 ms must keep the watchdog quiet";
  EXPECT_GE(s.rejected_targets, sent_bad * 9 / 10);
  EXPECT_GT(s.foreign_targets, 400u) << "the intruder's 200 Hz targets were not counted as foreign";
}

// lockstep: the intruder answers every state with its episode and step; this node answers with
// its malformed targets first, then the valid one: our target wins every step, none is missed
TEST_F(TargetIntake, LockstepStepsOnlyOnTheConfiguredPublishersValidAnswer) {
  // the bridge publishes the first state once a publisher and a subscriber are connected; the
  // timeout (0.1 s) resends nothing, so answer the next states and skip the first two
  answer_ = true;
  const ros::WallTime start = ros::WallTime::now();
  std::size_t n = 0;
  while (ros::WallTime::now() < start + ros::WallDuration(30.0)) {
    {
      std::lock_guard<std::mutex> l(mutex);
      n = states.size();
    }
    if (n >= 200) break;
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_GE(n, 200u) << "lockstep stepped too slowly";
  const cassie_irl::BridgeStats s = latestStats(1.5);  // still answering: no misses meanwhile
  answer_ = false;
  int ours = 0, checked = 0;
  {
    std::lock_guard<std::mutex> l(mutex);
    for (std::size_t k = 2; k < 200; ++k) {
      ++checked;
      ours += states[k].ours ? 1 : 0;
    }
  }
  std::cout << "[intake] lockstep: " << ours << " of " << checked << " steps applied our target; rejected "
            << s.rejected_targets << ", foreign " << s.foreign_targets << ", missed " << s.missed_steps << "\n";
  EXPECT_EQ(ours, checked) << "a foreign or malformed answer won steps";
  EXPECT_GE(s.rejected_targets, 8u * 190u);
  EXPECT_GE(s.foreign_targets, 150u);
  EXPECT_LE(s.missed_steps, 2u);
}

// reset_episode refuses what it cannot honour, naming the field, the value and the valid range
TEST_F(TargetIntake, ResetEpisodeRefusesPlacementsOffTheMapAndUnknownGantryValues) {
  answer_ = true;
  ros::ServiceClient reset = nh_.serviceClient<cassie_irl::ResetEpisode>("/cassie/reset_episode");
  ASSERT_TRUE(reset.waitForExistence(ros::Duration(10.0)));
  struct Case {
    const char* what;
    double x, y, yaw;
    int gantry;
    std::string terrain;
    std::vector<std::string> says;
  };
  const std::vector<Case> cases = {
      {"x = 1e30", 1e30, 0, 0, 0, "", {"x", "1e+30", "[-30, 30]"}},
      {"y = -1e30", 0, -1e30, 0, 0, "", {"y", "-1e+30", "[-6, 6]"}},
      {"x = 31 m", 31.0, 0, 0, 0, "", {"x", "31", "[-30, 30]"}},
      {"x = NaN", kNaN, 0, 0, 0, "", {"x", "nan"}},
      {"yaw = 1e30", 0, 0, 1e30, 0, "", {"yaw", "1e+30"}},
      {"gantry = 9", 0, 0, 0, 9, "", {"gantry", "9", "0 (default), 1 (hold), 2 (free)"}},
      {"terrain lava", 0, 0, 0, 0, "lava", {"lava", "flat"}},
  };
  for (const Case& c : cases) {
    cassie_irl::ResetEpisode srv;
    srv.request.x = c.x;
    srv.request.y = c.y;
    srv.request.yaw = c.yaw;
    srv.request.gantry = static_cast<std::uint8_t>(c.gantry);
    srv.request.terrain = c.terrain;
    srv.request.seed = -1;
    ASSERT_TRUE(reset.call(srv)) << c.what;
    EXPECT_FALSE(srv.response.success) << c.what << " was accepted: " << srv.response.message;
    for (const std::string& w : c.says) {
      EXPECT_NE(srv.response.message.find(w), std::string::npos)
          << c.what << ": the answer '" << srv.response.message << "' does not name '" << w << "'";
    }
  }
  // a valid placement off the spawn disc (on the gantry: our target holds nothing up) is honoured
  cassie_irl::ResetEpisode ok;
  ok.request.x = 2.0;
  ok.request.y = -1.0;
  ok.request.yaw = 0.5;
  ok.request.gantry = cassie_irl::ResetEpisode::Request::GANTRY_HOLD;
  ok.request.seed = -1;
  ASSERT_TRUE(reset.call(ok));
  EXPECT_TRUE(ok.response.success) << ok.response.message;
  ros::WallDuration(1.0).sleep();
  std::lock_guard<std::mutex> l(mutex);
  int after = 0;
  for (const Seen& x : states) {
    EXPECT_TRUE(x.finite_imu) << "a state with non-finite IMU or pelvis fields (episode " << x.episode << ", step "
                              << x.step << ")";
    if (x.episode == ok.response.episode) ++after;
  }
  EXPECT_GT(after, 5) << "the new episode did not run";
  answer_ = false;
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_target_intake");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
