// CassieSim: gantry holding on every terrain, release behaviour, determinism, sensors, and bad
// input. The fixture owns every simulation a test makes and fails the test in TearDown when one
// of them is left with a MuJoCo warning.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/hw/sim_robot.h"
#include "cassie_irl/sim/cassie_sim.h"

using namespace cassie_irl;
using namespace cassie_irl::sim;

namespace {

class CassieSimTest : public ::testing::Test {
 protected:
  static SimConfig config() { return loadSimConfig("config/sim.yaml"); }
  // a simulation owned by the fixture: TearDown fails the test when any of them ends with a
  // MuJoCo warning (every test makes its simulations here, so none is left unchecked)
  CassieSim& make(const SimConfig& c) {
    sims_.push_back(std::make_unique<CassieSim>(c));
    return *sims_.back();
  }
  // the warnings of every simulation made so far ("" when there are none)
  std::string warningsOfAll() const {
    std::string w;
    for (std::size_t i = 0; i < sims_.size(); ++i) {
      if (model::hasWarnings(sims_[i]->data())) {
        w += "simulation " + std::to_string(i) + ": " + model::describeWarnings(sims_[i]->data()) + "; ";
      }
    }
    return w;
  }
  void TearDown() override { EXPECT_EQ(warningsOfAll(), "") << "MuJoCo warnings left behind"; }
  // checked now as well as at the end (a loop over terrains names the one that warned)
  void expectClean(const CassieSim& s) {
    EXPECT_FALSE(model::hasWarnings(s.data())) << model::describeWarnings(s.data());
  }
  static double maxMotorError(const SensorSnapshot& s, const MotorCommand& t) {
    double e = 0.0;
    for (std::size_t k = 0; k < model::kNumMotors; ++k)
      e = std::max(e, std::abs(s.q[model::kMotorToJoint[k]] - t.q[k]));
    return e;
  }
  static bool finite(const SensorSnapshot& s) {
    for (double v : s.q)
      if (!std::isfinite(v)) return false;
    for (double v : s.qd)
      if (!std::isfinite(v)) return false;
    for (double v : s.com_position)
      if (!std::isfinite(v)) return false;
    return true;
  }

 private:
  std::vector<std::unique_ptr<CassieSim>> sims_;
};

}  // namespace

TEST_F(CassieSimTest, GantryHoldsStandingTargetForTenSecondsOnEveryTerrain) {
  for (const char* terrain : kTerrainNames) {
    SimConfig c = config();
    c.terrain = terrain;
    c.terrain_seed = 4;
    CassieSim& s = make(c);
    ASSERT_TRUE(s.onGantry());
    const MotorCommand stand = s.standingTarget();
    double worst = 0.0;
    const int periods = static_cast<int>(10.0 / (c.control_steps * s.physicsTimestep()));
    for (int i = 0; i < periods; ++i) {
      ASSERT_EQ(s.stepControl(), StepStatus::kOk) << terrain << ": " << s.lastError();
      ASSERT_TRUE(finite(s.sensors())) << terrain;
      worst = std::max(worst, maxMotorError(s.sensors(), stand));
    }
    EXPECT_NEAR(s.sensors().time, 10.0, 0.04);
    EXPECT_LT(worst, 0.02) << terrain;
    expectClean(s);
    std::cout << "[ gantry ] " << terrain << ": worst motor error over 10 s " << worst << " rad\n";
  }
}

TEST_F(CassieSimTest, FixedTargetsDoNotKeepCassieUpAfterRelease) {
  // published fact (Menagerie model): fixed-target PD cannot balance Cassie. The figure goes in
  // the README; a balancing controller comes with the gait issue.
  CassieSim& s = make(config());
  for (int i = 0; i < 33; ++i) s.stepControl();
  s.releaseGantry();
  const double released = s.sensors().time;
  double fell = -1.0;
  while (s.sensors().time < released + 10.0) {
    ASSERT_EQ(s.stepControl(), StepStatus::kOk);
    if (s.sensors().pelvis_position[2] < 0.55) {
      fell = s.sensors().time - released;
      break;
    }
  }
  std::cout << "[ release ] fixed standing PD targets: pelvis below 0.55 m after " << fell << " s\n";
  EXPECT_GT(fell, 0.0);
  expectClean(s);
}

TEST_F(CassieSimTest, GantryHoldsThePelvisAndReleaseDropsIt) {
  SimConfig c = config();
  c.gantry_lift = 0.05;  // feet off the ground
  CassieSim& s = make(c);
  const double z0 = s.sensors().pelvis_position[2];
  for (int i = 0; i < 33; ++i) s.stepControl();
  EXPECT_NEAR(s.sensors().pelvis_position[2], z0, 2e-3);
  EXPECT_EQ(s.sensors().foot_wrench[0][2], 0.0);  // hanging: no ground contact
  EXPECT_EQ(s.sensors().foot_touch[1], 0.0);
  // at rest the IMU reads the specific force of gravity, upwards
  EXPECT_NEAR(s.sensors().imu_accelerometer[2], 9.81, 0.3);
  s.releaseGantry();
  EXPECT_FALSE(s.onGantry());
  for (int i = 0; i < 3; ++i) s.stepControl();
  EXPECT_LT(s.sensors().pelvis_position[2], z0 - 0.01);
  expectClean(s);
}

TEST_F(CassieSimTest, FootWrenchesBalanceTheMomentum) {
  // Released at the standing pose, only the feet touch the ground for the first 0.2 s, so the
  // impulse of the two foot wrenches minus gravity equals the change of the CoM momentum.
  SimConfig c = config();
  c.start_on_gantry = false;
  CassieSim& s = make(c);
  const double mass = mj_getTotalmass(s.model());
  const double dt = s.physicsTimestep();
  const Vec3 v0 = s.sensors().com_velocity;
  Vec3 impulse{};
  double touch = 0.0, normal = 0.0;
  for (int i = 0; i < 400; ++i) {
    // forces at the start of each step act over that step
    const SensorSnapshot& snap = s.sensors();
    for (int a = 0; a < 3; ++a) impulse[a] += (snap.foot_wrench[0][a] + snap.foot_wrench[1][a]) * dt;
    impulse[2] -= mass * 9.81 * dt;
    touch += snap.foot_touch[0] + snap.foot_touch[1];
    normal += snap.foot_wrench[0][2] + snap.foot_wrench[1][2];
    ASSERT_EQ(s.stepPhysics(1), StepStatus::kOk);
  }
  const Vec3 v1 = s.sensors().com_velocity;
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(impulse[a], mass * (v1[a] - v0[a]), 0.02 * mass * 9.81 * 0.2) << "axis " << a;
  }
  EXPECT_GT(normal / 400, 0.3 * mass * 9.81);  // the feet carry a good part of the weight
  EXPECT_NEAR(touch, normal, 0.02 * normal);   // the touch sensors see the same normal force
}

TEST_F(CassieSimTest, StandingPoseHasClosedLoopsAndFeetOnTheGround) {
  SimConfig c = config();
  c.start_on_gantry = false;
  CassieSim& s = make(c);
  const SensorSnapshot& snap = s.sensors();
  for (std::size_t l = 0; l < model::kNumLegs; ++l) EXPECT_NEAR(snap.foot_position[l][2], 0.02, 0.01);
  EXPECT_GT(snap.pelvis_position[2], 0.95);
  EXPECT_LT(snap.pelvis_position[2], 1.05);
  // left and right legs mirror each other
  EXPECT_NEAR(snap.foot_position[0][1], -snap.foot_position[1][1], 1e-9);
  EXPECT_NEAR(snap.q[model::kMotorToJoint[2]], 0.4973, 1e-12);
}

TEST_F(CassieSimTest, SameSeedSameRunDifferentNoiseSeedDiffers) {
  SimConfig c = config();
  c.noise.enabled = true;
  c.start_on_gantry = false;
  auto run = [&](std::uint64_t noise_seed) {
    SimConfig cc = c;
    cc.noise.seed = noise_seed;
    CassieSim& s = make(cc);
    std::vector<double> trace;
    for (int i = 0; i < 40; ++i) {
      s.stepControl();
      trace.insert(trace.end(), s.sensors().q.begin(), s.sensors().q.end());
      trace.insert(trace.end(), s.sensors().imu_gyro.begin(), s.sensors().imu_gyro.end());
    }
    return trace;
  };
  EXPECT_EQ(run(5), run(5));
  EXPECT_NE(run(5), run(6));
}

TEST_F(CassieSimTest, TerrainSwitchesAtReset) {
  CassieSim& s = make(config());
  EXPECT_EQ(s.terrain(), TerrainType::kFlat);
  ResetOptions r;
  r.terrain = "sine";
  r.terrain_seed = 9;
  s.reset(r);
  EXPECT_EQ(s.terrain(), TerrainType::kSine);
  EXPECT_NEAR(s.heightfield().maxHeight(), 0.4, 0.004);
  EXPECT_NEAR(s.model()->hfield_size[2], 0.4, 1e-12);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(s.stepControl(), StepStatus::kOk);
  EXPECT_THROW(s.reset(ResetOptions{std::string("moon")}), ConfigError);
  EXPECT_EQ(s.terrain(), TerrainType::kSine);  // a bad name changes nothing
  expectClean(s);
}

TEST_F(CassieSimTest, BadTargetsAreRefusedAndTheSimKeepsRunning) {
  CassieSim& s = make(config());
  MotorCommand bad = s.standingTarget();
  bad.q[2] = std::nan("");
  EXPECT_THROW(s.setTarget(bad), InvalidArgument);
  EXPECT_EQ(s.target().kp[0], s.standingTarget().kp[0]);  // unchanged by a refused target
  EXPECT_FALSE(s.setTargetSafe(bad));
  EXPECT_NE(s.lastError().find("not finite"), std::string::npos);
  EXPECT_EQ(s.target().kp[2], 0.0);  // damping command
  for (int i = 0; i < 10; ++i) EXPECT_EQ(s.stepControl(), StepStatus::kOk);
  EXPECT_TRUE(finite(s.sensors()));
  EXPECT_TRUE(s.setTargetSafe(s.standingTarget()));
  expectClean(s);
}

TEST_F(CassieSimTest, BadConfigurationsGiveClearErrors) {
  SimConfig c = config();
  c.model_path = "urdf/missing.xml";
  try {
    CassieSim& s = make(c);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.xml"), std::string::npos);
  }
  c = config();
  c.terrain = "swamp";
  EXPECT_THROW(CassieSim{c}, ConfigError);
  c = config();
  c.model_path = "urdf/cassie.xml";  // the bare robot has no floor, heightfield or gantry
  try {
    CassieSim& s = make(c);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("floor"), std::string::npos) << e.what();
  }
}

TEST_F(CassieSimTest, SkippingSensorsInsideTheControlPeriodLeavesTheDynamicsUnchanged) {
  // CassieSim integrates with sensors skipped and reads them once per period; the trajectory
  // must be bit-identical to plain mj_step under the same PD/motor loop
  SimConfig c = config();
  c.start_on_gantry = false;
  CassieSim& s = make(c);
  const mjModel* m = s.model();
  mjData* ref = mj_copyData(nullptr, m, s.data());
  MotorModel motors(c.motor);
  const MotorCommand target = s.standingTarget();
  const model::CassieIndex& ix = s.index();
  for (int period = 0; period < 5; ++period) {
    ASSERT_EQ(s.stepControl(), StepStatus::kOk);
    for (int i = 0; i < c.control_steps; ++i) {
      MotorArray q{}, qd{}, ctrl{};
      for (std::size_t k = 0; k < model::kNumMotors; ++k) {
        q[k] = ref->qpos[ix.motor_qpos[k]];
        qd[k] = ref->qvel[ix.motor_dof[k]];
      }
      motors.update(target, q.data(), qd.data(), ctrl.data());
      for (std::size_t k = 0; k < model::kNumMotors; ++k) ref->ctrl[ix.motor_actuator[k]] = ctrl[k];
      mj_step(m, ref);
    }
    mj_forward(m, ref);  // as the snapshot does (it also sets the solver's warm start)
    for (int i = 0; i < m->nq; ++i) ASSERT_EQ(s.data()->qpos[i], ref->qpos[i]) << "period " << period << " qpos " << i;
    for (int i = 0; i < m->nv; ++i) ASSERT_EQ(s.data()->qvel[i], ref->qvel[i]) << "period " << period << " qvel " << i;
  }
  mj_deleteData(ref);
}

TEST_F(CassieSimTest, RealtimeTicksSkipTheSensorsAndMatchTheLockstepPeriodBitForBit) {
  // sim_bridge's realtime robot steps one physics step per tick without the sensors and reads
  // them when the robot side asks, once per control period: the same dynamics as stepControl
  SimConfig c = config();
  c.start_on_gantry = false;
  CassieSim& lockstep = make(c);
  CassieSim& realtime = make(c);
  hw::SimRobot robot(realtime, 2000.0);
  for (int period = 0; period < 5; ++period) {
    ASSERT_EQ(lockstep.stepControl(), StepStatus::kOk);
    for (int i = 0; i < c.control_steps; ++i) {
      robot.write();
      ASSERT_TRUE(realtime.sensorsStale()) << "a tick reads no sensors";
    }
    const SensorSnapshot& seen = robot.sensors();
    EXPECT_FALSE(realtime.sensorsStale());
    ASSERT_EQ(robot.lastStatus(), StepStatus::kOk);
    for (int i = 0; i < lockstep.model()->nq; ++i) {
      ASSERT_EQ(realtime.data()->qpos[i], lockstep.data()->qpos[i]) << "period " << period << " qpos " << i;
    }
    for (std::size_t j = 0; j < model::kNumJoints; ++j) ASSERT_EQ(seen.q[j], lockstep.sensors().q[j]);
    EXPECT_EQ(seen.time, lockstep.sensors().time);
  }
}

TEST_F(CassieSimTest, TheFixtureSeesAWarningOfAnySimulationItMade) {
  CassieSim& quiet = make(config());
  CassieSim& warned = make(config());
  ASSERT_EQ(quiet.stepControl(), StepStatus::kOk);
  EXPECT_EQ(warningsOfAll(), "");
  // a warning MuJoCo would raise (an unstable acceleration), set by hand on the second one
  warned.data()->warning[mjWARN_BADQACC].number = 1;
  const std::string w = warningsOfAll();
  EXPECT_NE(w.find("simulation 1"), std::string::npos) << w;
  warned.data()->warning[mjWARN_BADQACC].number = 0;  // TearDown then passes
}
