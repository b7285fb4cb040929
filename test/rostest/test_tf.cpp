// rostest (tf.test): robot_state_publisher's foot frames against the state's foot positions.
#include <cassie_irl/CassieState.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/transform_listener.h>

#include <mutex>

#include "cassie_irl/model/cassie_layout.h"

namespace {

std::mutex mutex;
std::vector<cassie_irl::CassieState::ConstPtr> states;
sensor_msgs::JointState::ConstPtr joints;
sensor_msgs::Imu::ConstPtr imu;
nav_msgs::Odometry::ConstPtr odom;
tf2_ros::Buffer* buffer = nullptr;

TEST(Tf, FootFramesMatchTheSimulatorWithinAMillimetre) {
  // the run: 120 steps (4 s simulated), the gantry lets go at 0.6 s
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(60.0);
  while (ros::WallTime::now() < deadline) {
    {
      std::lock_guard<std::mutex> l(mutex);
      if (states.size() >= 121) break;
    }
    ros::WallDuration(0.05).sleep();
  }
  ros::WallDuration(1.0).sleep();
  std::lock_guard<std::mutex> l(mutex);
  ASSERT_GE(states.size(), 121u);
  double worst = 0.0;
  std::size_t checked = 0, moving = 0, before = 0;
  bool synced = false;
  for (const auto& s : states) {
    // the first states may go out before robot_state_publisher's joint_states subscription or the
    // listener is connected (sim_bridge waits for state subscribers only): from the first state tf
    // can place, every one must be there
    if (!synced) {
      synced = s->step >= 2 && buffer->canTransform("world", "left_foot", s->header.stamp) &&
               buffer->canTransform("world", "right_foot", s->header.stamp);
      if (!synced) {
        ++before;
        continue;
      }
    }
    for (std::size_t leg = 0; leg < 2; ++leg) {
      const std::string frame = leg == 0 ? "left_foot" : "right_foot";
      std::string error;
      ASSERT_TRUE(buffer->canTransform("world", frame, s->header.stamp, ros::Duration(2.0), &error))
          << "step " << s->step << ": " << error;
      const auto t = buffer->lookupTransform("world", frame, s->header.stamp);
      const auto& p = s->foot_position[leg];
      const double dx = t.transform.translation.x - p.x, dy = t.transform.translation.y - p.y,
                   dz = t.transform.translation.z - p.z;
      worst = std::max(worst, std::sqrt(dx * dx + dy * dy + dz * dz));
      ++checked;
    }
    moving += !s->on_gantry;
  }
  EXPECT_LT(before, 40u) << "tf could place no foot frame for the first " << before << " states";
  EXPECT_GT(checked, 160u);
  EXPECT_GT(moving, 50u) << "the test must cover the robot off the gantry too";
  EXPECT_LT(worst, 1e-3) << "tf foot frame vs CassieSim foot position";
  std::cout << "tf: worst foot-frame error " << worst * 1e3 << " mm over " << checked << " frames\n";
}

TEST(Tf, StandardTopicsArePublished) {
  std::lock_guard<std::mutex> l(mutex);
  ASSERT_TRUE(joints);
  ASSERT_EQ(joints->name.size(), cassie_irl::model::kNumJoints);
  for (std::size_t j = 0; j < joints->name.size(); ++j) {
    EXPECT_EQ(joints->name[j], std::string(cassie_irl::model::kJointNames[j]));
  }
  ASSERT_TRUE(imu);
  EXPECT_EQ(imu->header.frame_id, "pelvis");
  ASSERT_TRUE(odom);
  EXPECT_EQ(odom->header.frame_id, "world");
  EXPECT_EQ(odom->child_frame_id, "pelvis");
  // simulated time runs: the stamps follow /clock
  EXPECT_GT(ros::Time::now().toSec(), 3.0);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_tf");
  ros::NodeHandle nh;
  tf2_ros::Buffer tf_buffer(ros::Duration(60.0));
  tf2_ros::TransformListener listener(tf_buffer);
  buffer = &tf_buffer;
  auto s1 = nh.subscribe<cassie_irl::CassieState>(
      "/cassie/state", 1000,
      boost::function<void(const cassie_irl::CassieState::ConstPtr&)>([](const cassie_irl::CassieState::ConstPtr& m) {
        std::lock_guard<std::mutex> l(mutex);
        states.push_back(m);
      }));
  auto s2 = nh.subscribe<sensor_msgs::JointState>(
      "/cassie/joint_states", 10,
      boost::function<void(const sensor_msgs::JointState::ConstPtr&)>([](const sensor_msgs::JointState::ConstPtr& m) {
        std::lock_guard<std::mutex> l(mutex);
        joints = m;
      }));
  auto s3 = nh.subscribe<sensor_msgs::Imu>(
      "/cassie/imu", 10,
      boost::function<void(const sensor_msgs::Imu::ConstPtr&)>([](const sensor_msgs::Imu::ConstPtr& m) {
        std::lock_guard<std::mutex> l(mutex);
        imu = m;
      }));
  auto s4 = nh.subscribe<nav_msgs::Odometry>(
      "/cassie/odom", 10,
      boost::function<void(const nav_msgs::Odometry::ConstPtr&)>([](const nav_msgs::Odometry::ConstPtr& m) {
        std::lock_guard<std::mutex> l(mutex);
        odom = m;
      }));
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
