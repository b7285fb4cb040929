// The project's Cassie description: MJCF and URDF load cleanly, name the layout's joints in its
// order, weigh 33.3 kg, and place every common link frame identically.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/model/cassie_index.h"
#include "cassie_irl/model/cassie_layout.h"
#include "cassie_irl/model/loop_closure.h"
#include "cassie_irl/model/mujoco_model.h"
#include "cassie_irl/model/urdf_model.h"

using namespace cassie_irl;
using namespace cassie_irl::model;

namespace {
const std::string kScene = "urdf/scene.xml";
const std::string kRobot = "urdf/cassie.xml";
const std::string kUrdf = "urdf/cassie.urdf";
constexpr double kPublishedMass = 33.3;
}  // namespace

TEST(MujocoModel, LoadsWithoutWarningsAndMatchesLayout) {
  for (const std::string& file : {kScene, kRobot}) {
    LoadedModel lm = loadMjcf(file);
    EXPECT_EQ(lm.compiler_warning, "") << file;
    MjDataPtr d = makeData(lm.model.get());
    mj_forward(lm.model.get(), d.get());
    EXPECT_FALSE(hasWarnings(d.get())) << describeWarnings(d.get());
    EXPECT_NO_THROW(CassieIndex::resolve(lm.model.get(), file == kScene));
  }
  LoadedModel lm = loadMjcf(kScene);
  const mjModel* m = lm.model.get();
  // the state joints appear in the model in the layout's order
  std::vector<std::string> state;
  for (int j = 0; j < m->njnt; ++j) {
    const std::string name = mj_id2name(m, mjOBJ_JOINT, j);
    for (auto n : kJointNames) {
      if (name == n) state.push_back(name);
    }
  }
  ASSERT_EQ(state.size(), kNumJoints);
  for (std::size_t j = 0; j < kNumJoints; ++j) EXPECT_EQ(state[j], kJointNames[j]);
  EXPECT_EQ(m->nq, 35);  // free joint 7 + 14 per leg (incl. the rod ball joint)
  EXPECT_EQ(m->nu, 10);
  // four closed loops (achilles and plantar rods) plus the gantry weld
  int connects = 0;
  for (int i = 0; i < m->neq; ++i) connects += m->eq_type[i] == mjEQ_CONNECT;
  EXPECT_EQ(connects, 4);
}

TEST(MujocoModel, MassGearsAndSprings) {
  LoadedModel lm = loadMjcf(kRobot);
  const mjModel* m = lm.model.get();
  EXPECT_NEAR(mj_getTotalmass(m), kPublishedMass, 0.01 * kPublishedMass);
  for (std::size_t k = 0; k < kNumMotors; ++k) {
    const int a = requireId(m, mjOBJ_ACTUATOR, std::string(kMotorNames[k]));
    EXPECT_DOUBLE_EQ(m->actuator_gear[6 * a], motorSpec(k).gear) << kMotorNames[k];
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a + 1], motorSpec(k).motor_torque_limit);
  }
  for (const char* side : {"left", "right"}) {
    const int shin = requireId(m, mjOBJ_JOINT, std::string(side) + "_shin");
    const int heel = requireId(m, mjOBJ_JOINT, std::string(side) + "_heel_spring");
    EXPECT_DOUBLE_EQ(m->jnt_stiffness[shin], kShinSpringStiffness);
    EXPECT_DOUBLE_EQ(m->jnt_stiffness[heel], kHeelSpringStiffness);
  }
}

TEST(UrdfModel, ParsesWithLayoutJointsAndMass) {
  UrdfModel urdf(kUrdf);
  ASSERT_EQ(urdf.movableJoints().size(), kNumJoints);
  for (std::size_t j = 0; j < kNumJoints; ++j) EXPECT_EQ(urdf.movableJoints()[j], kJointNames[j]);
  EXPECT_NEAR(urdf.totalMass(), kPublishedMass, 0.01 * kPublishedMass);
  EXPECT_EQ(urdf.rootLink(), std::string(kPelvisLink));
}

TEST(UrdfModel, AgreesWithMjcfOnRandomConfigurations) {
  UrdfModel urdf(kUrdf);
  LoadedModel lm = loadMjcf(kRobot);
  const mjModel* m = lm.model.get();
  MjDataPtr d = makeData(m);
  const CassieIndex ix = CassieIndex::resolve(m, false);
  std::mt19937 rng(7);
  std::vector<std::string> links(kJointLinks.begin(), kJointLinks.end());
  links.push_back(std::string(kPelvisLink));
  double worst_pos = 0.0, worst_rot = 0.0;
  for (int trial = 0; trial < 100; ++trial) {
    mj_resetData(m, d.get());
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
    root.translation() << u(rng), u(rng), 1.0 + 0.2 * u(rng);
    const Eigen::Quaterniond q = Eigen::Quaterniond::UnitRandom();
    root.linear() = q.toRotationMatrix();
    mjtNum* fq = d->qpos + ix.pelvis_qpos;
    fq[0] = root.translation().x(), fq[1] = root.translation().y(), fq[2] = root.translation().z();
    fq[3] = q.w(), fq[4] = q.x(), fq[5] = q.y(), fq[6] = q.z();
    std::map<std::string, double> angles;
    for (std::size_t j = 0; j < kNumJoints; ++j) {
      const auto [lo, hi] = urdf.limits(std::string(kJointNames[j]));
      const int jid = requireId(m, mjOBJ_JOINT, std::string(kJointNames[j]));
      EXPECT_NEAR(m->jnt_range[2 * jid], lo, 1e-6);
      EXPECT_NEAR(m->jnt_range[2 * jid + 1], hi, 1e-6);
      const double a = lo + (hi - lo) * 0.5 * (u(rng) + 1.0);
      angles[std::string(kJointNames[j])] = a;
      d->qpos[ix.joint_qpos[j]] = a;
    }
    mj_kinematics(m, d.get());
    const auto poses = urdf.linkPoses(root, angles);
    for (const std::string& link : links) {
      const int b = requireId(m, mjOBJ_BODY, link);
      const Eigen::Isometry3d& t = poses.at(link);
      const Eigen::Vector3d p(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
      Eigen::Matrix3d r;
      for (int i = 0; i < 9; ++i) r(i / 3, i % 3) = d->xmat[9 * b + i];
      worst_pos = std::max(worst_pos, (p - t.translation()).norm());
      worst_rot = std::max(worst_rot, Eigen::AngleAxisd(r.transpose() * t.linear()).angle());
    }
  }
  EXPECT_LT(worst_pos, 1e-3);
  EXPECT_LT(worst_rot, 0.01);
  std::cout << "[ URDF/MJCF ] worst link frame gap over 100 configurations: " << worst_pos * 1e3 << " mm, " << worst_rot
            << " rad\n";
}

TEST(MujocoModel, LoopsCloseAtTheDesignPose) {
  LoadedModel lm = loadMjcf(kRobot);
  MjDataPtr d = makeData(lm.model.get());
  EXPECT_LT(connectViolation(lm.model.get(), d.get()), 1e-9);
}

TEST(MujocoModel, BadFilesGiveClearErrors) {
  try {
    loadMjcf("/nonexistent/cassie.xml");
    FAIL() << "a missing file must throw";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/cassie.xml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("model_path"), std::string::npos);
  }
  const std::string bad = "/tmp/cassie_irl_test_bad.xml";
  std::ofstream(bad) << "<mujoco><worldbody><body><geom type='nonsense'/></body></worldbody>";
  EXPECT_THROW(loadMjcf(bad), ModelError);
  EXPECT_THROW(UrdfModel("/nonexistent/cassie.urdf"), ModelError);
  std::ofstream(bad) << "<robot name='x'><link name='a'/><joint name='j' type='revolute'></joint>";
  EXPECT_THROW(UrdfModel{bad}, ModelError);
  // a model without Cassie's joints is refused, naming what is missing
  LoadedModel other = loadMjcfString(
      "<mujoco><worldbody><body name='pelvis'><freejoint/>"
      "<geom size='0.1'/></body></worldbody></mujoco>");
  try {
    CassieIndex::resolve(other.model.get(), false);
    FAIL() << "a model without Cassie's joints must be refused";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("left_hip_roll"), std::string::npos);
  }
}
