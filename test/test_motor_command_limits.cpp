// MotorCommandLimits / checkMotorCommand: the bounds sim_bridge's target intake applies (ROS-free).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/gait/reference_trajectory.h"
#include "cassie_irl/sim/cassie_sim.h"
#include "cassie_irl/sim/motor_command_limits.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;
using sim::MotorCommand;
using sim::MotorCommandLimits;

namespace {

class MotorCommandLimitsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { sim_ = new sim::CassieSim(sim::loadSimConfig("config/sim.yaml")); }
  static void TearDownTestSuite() {
    delete sim_;
    sim_ = nullptr;
  }
  static MotorCommandLimits limits() { return MotorCommandLimits::fromModel(sim_->model(), sim_->index()); }
  static std::string rejected(const MotorCommand& t, const MotorCommandLimits& l = limits()) {
    std::string error;
    EXPECT_FALSE(sim::checkMotorCommand(t, l, &error));
    return error;
  }
  static sim::CassieSim* sim_;
};
sim::CassieSim* MotorCommandLimitsTest::sim_ = nullptr;

}  // namespace

TEST_F(MotorCommandLimitsTest, RangesComeFromTheModelAndTorquesFromTheLayout) {
  const MotorCommandLimits l = limits();
  // left knee: the MJCF range -2.862 .. -0.6458 rad; the foot's output limit 50 x 0.9 = 45 N m
  EXPECT_NEAR(l.position_lower[3], -2.86233997, 1e-6);
  EXPECT_NEAR(l.position_upper[3], -0.645771823, 1e-6);
  EXPECT_NEAR(l.max_torque[4], 3.0 * 45.0, 1e-9);
  EXPECT_NEAR(l.max_torque[2], 3.0 * 16.0 * 12.2, 1e-9);
  EXPECT_NO_THROW(l.validate());
}

TEST_F(MotorCommandLimitsTest, AcceptsWhatTheProjectsControllersSend) {
  const MotorCommandLimits l = limits();
  std::string error;
  EXPECT_TRUE(sim::checkMotorCommand(sim_->standingTarget(), l, &error)) << error;
  // the damping command's positions are zeros with kp = 0, outside the knee's range
  EXPECT_TRUE(sim::checkMotorCommand(MotorCommand::damping(), l, &error)) << error;
  EXPECT_TRUE(sim::checkMotorCommand(MotorCommand::damping(2.0), l, &error)) << error;
  // every command of the shipped reference gait (velocities up to 4.8 rad/s, the foot's
  // feed-forward at its 45 N m limit)
  const gait::ReferenceTrajectory ref = gait::ReferenceTrajectory::load("config/gait/walk.traj");
  ASSERT_GT(ref.size(), 0);
  for (const gait::ReferenceSample& s : ref.samples) {
    EXPECT_TRUE(sim::checkMotorCommand(gait::referenceCommand(s), l, &error)) << error;
  }
}

TEST_F(MotorCommandLimitsTest, RejectsEveryFieldOutOfRangeNamingFieldMotorValueAndRange) {
  const MotorCommand ok = sim_->standingTarget();
  MotorCommand t = ok;
  t.q[3] = 1e30;
  std::string e = rejected(t);
  EXPECT_NE(e.find("position[3] (left_knee) = 1e+30 rad"), std::string::npos) << e;
  EXPECT_NE(e.find("[-2.962, -0.5458]"), std::string::npos) << e;
  t = ok;
  t.q[0] = limits().position_upper[0] + 0.11;  // beyond the 0.1 rad margin
  EXPECT_NE(rejected(t).find("position[0] (left_hip_roll)"), std::string::npos);
  t.q[0] = limits().position_upper[0] + 0.09;  // inside it
  EXPECT_TRUE(sim::checkMotorCommand(t, limits(), nullptr));
  t = ok;
  t.qd[7] = -25.0;
  EXPECT_NE(rejected(t).find("velocity[7] (right_hip_pitch) = -25 rad/s is outside [-20, 20]"), std::string::npos);
  t = ok;
  t.kp[5] = 1e30;
  EXPECT_NE(rejected(t).find("kp[5] (right_hip_roll)"), std::string::npos);
  t = ok;
  t.kp[5] = -1.0;
  EXPECT_NE(rejected(t).find("kp[5] (right_hip_roll) = -1"), std::string::npos);
  t = ok;
  t.kd[9] = 101.0;
  EXPECT_NE(rejected(t).find("kd[9] (right_foot) = 101"), std::string::npos);
  t = ok;
  t.tau_ff[4] = 136.0;  // the foot: 3 x 45 = 135
  e = rejected(t);
  EXPECT_NE(e.find("torque[4] (left_foot) = 136 N m is outside [-135, 135]"), std::string::npos) << e;
  t.tau_ff[0] = 187.9;  // what the standing controller asked of a hip roll (1.7 x 112.5): accepted
  t.tau_ff[4] = 0.0;
  EXPECT_TRUE(sim::checkMotorCommand(t, limits(), &e)) << e;
  t.tau_ff[4] = -1e30;
  EXPECT_NE(rejected(t).find("torque[4] (left_foot)"), std::string::npos);
}

TEST_F(MotorCommandLimitsTest, RejectsNonFiniteValuesInEveryField) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const MotorCommand ok = sim_->standingTarget();
  for (double bad : {nan, inf, -inf}) {
    for (sim::MotorArray MotorCommand::*field :
         {&MotorCommand::q, &MotorCommand::qd, &MotorCommand::kp, &MotorCommand::kd, &MotorCommand::tau_ff}) {
      MotorCommand t = ok;
      (t.*field)[6] = bad;
      const std::string e = rejected(t);
      EXPECT_NE(e.find("[6] (right_hip_yaw)"), std::string::npos) << e;
      EXPECT_NE(e.find("is not finite"), std::string::npos) << e;
    }
  }
  // a position without stiffness is inert but still bounded and finite
  MotorCommand t = MotorCommand::damping();
  t.q[2] = nan;
  EXPECT_NE(rejected(t).find("position[2]"), std::string::npos);
  t.q[2] = 1e30;
  EXPECT_NE(rejected(t).find("widened to 0 as kp = 0"), std::string::npos);
}

TEST_F(MotorCommandLimitsTest, ConfiguredBoundsApplyAndBadBoundsAreRefused) {
  MotorCommandLimits l = limits();
  MotorCommand t = sim_->standingTarget();
  l.max_kp = 50.0;  // below the published 100
  EXPECT_NE(rejected(t, l).find("kp[0] (left_hip_roll) = 100 N m/rad is outside [0, 50] (max_kp)"), std::string::npos);
  l = limits();
  l.position_margin = -0.1;
  EXPECT_THROW(l.validate(), InvalidArgument);
  l = limits();
  l.max_velocity = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(l.validate(), InvalidArgument);
  l = limits();
  std::swap(l.position_lower[1], l.position_upper[1]);
  l.position_lower[1] += 1.0;
  EXPECT_THROW(l.validate(), InvalidArgument);
  EXPECT_THROW(MotorCommandLimits::fromModel(sim_->model(), sim_->index(), 0.0), InvalidArgument);
  EXPECT_THROW(MotorCommandLimits::fromModel(sim_->model(), sim_->index(), std::nan("")), InvalidArgument);
}
