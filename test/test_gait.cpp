// Gait generator, full-body IK and the reference trajectory.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/gait/cassie_ik.h"
#include "cassie_irl/gait/reference_trajectory.h"

using namespace cassie_irl;
using namespace cassie_irl::gait;

namespace {

const CassieIk& ik() {
  static const CassieIk instance("urdf/cassie.xml");
  return instance;
}

GaitParams defaultParams() { return loadGaitParams("config/gait/walk.yaml"); }

IkTarget targetAt(const GaitGenerator& gen, double t) {
  const GaitSample g = gen.sample(t);
  IkTarget target;
  target.pelvis_position = g.pelvis_position;
  for (int leg = 0; leg < 2; ++leg) {
    target.feet[leg].position = g.foot_position[leg] + Eigen::Vector3d(0, 0, ik().footPointHeight());
  }
  return target;
}

}  // namespace

TEST(Gait, DefaultGaitIsPlausibleForCassie) {
  // published walking reference: 0.84 s cycle, 0.62 m per cycle, pelvis about 1.0 m
  const GaitParams p = defaultParams();
  EXPECT_GE(p.period(), 0.7);
  EXPECT_LE(p.period(), 1.0);
  EXPECT_GE(p.pelvis_height, 0.9);
  EXPECT_LE(p.pelvis_height, 1.05);
  EXPECT_GE(p.stride, 0.4);
  EXPECT_LE(p.stride, 0.9);
  EXPECT_GE(p.speed(), 0.6);
  EXPECT_LE(p.speed(), 1.0);
}

TEST(Gait, ContactScheduleAndStanceFeetStayPut) {
  const GaitParams p = defaultParams();
  const GaitGenerator gen(p);
  const int n = 1000;
  std::array<int, 2> stance_count{};
  for (int i = 0; i < n; ++i) {
    const double t = p.period() * i / n;
    const GaitSample s = gen.sample(t);
    for (int leg = 0; leg < 2; ++leg) {
      stance_count[leg] += s.stance[leg];
      if (s.stance[leg]) {
        EXPECT_EQ(s.foot_velocity[leg].norm(), 0.0);
        EXPECT_EQ(s.foot_position[leg].z(), 0.0);
        // a stance foot stays where it landed
        const GaitSample later = gen.sample(t + 1e-3);
        if (later.stance[leg]) EXPECT_NEAR((later.foot_position[leg] - s.foot_position[leg]).norm(), 0.0, 1e-12);
      }
    }
    EXPECT_TRUE(s.stance[0] || s.stance[1]) << "no flight phase in walking";
  }
  for (int leg = 0; leg < 2; ++leg) EXPECT_NEAR(stance_count[leg] / double(n), 1.0 - p.swing_fraction, 0.002);
}

TEST(Gait, StandingAndWalkingInPlaceAreSpecialCases) {
  GaitParams p = defaultParams();
  p.stride = 0.0;
  const GaitGenerator in_place(p);
  for (double t : {0.0, 0.1, 0.3, 0.77}) {
    EXPECT_EQ(in_place.sample(t).pelvis_position.x(), 0.0);
    EXPECT_EQ(in_place.sample(t).foot_position[0].x(), 0.0);
  }
  EXPECT_NEAR(in_place.sample(0.5 * p.swing_fraction * p.period()).foot_position[0].z(), p.step_height, 1e-12);
  p.step_height = 0.0;
  p.lateral_sway = 0.0;
  const GaitGenerator stand(p);
  const GaitSample a = stand.sample(0.0), b = stand.sample(0.37);
  EXPECT_EQ(a.pelvis_position, b.pelvis_position);
  EXPECT_EQ(a.foot_position[0], b.foot_position[0]);
  EXPECT_EQ(a.foot_position[1], b.foot_position[1]);
}

TEST(CassieIk, JacobianMatchesFiniteDifferences) {
  const GaitGenerator gen(defaultParams());
  const mjModel* m = ik().model();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (double t : {0.05, 0.2, 0.5}) {
    const IkTarget target = targetAt(gen, t);
    Eigen::VectorXd q = ik().standingQpos();
    ik().solve(target, q);
    // away from the solution too, so every row is non-trivial
    std::vector<mjtNum> kick(m->nv);
    for (auto& k : kick) k = u(rng);
    mj_integratePos(m, q.data(), kick.data(), 1.0);
    const Eigen::MatrixXd J = ik().jacobian(target, q);
    const double eps = 1e-6;
    double worst = 0.0;
    for (int dof = 0; dof < m->nv; ++dof) {
      std::vector<mjtNum> dq(m->nv, 0.0);
      dq[dof] = eps;
      Eigen::VectorXd qp = q, qm = q;
      mj_integratePos(m, qp.data(), dq.data(), 1.0);
      dq[dof] = -eps;
      mj_integratePos(m, qm.data(), dq.data(), 1.0);
      const Eigen::VectorXd fd = (ik().residual(target, qp) - ik().residual(target, qm)) / (2 * eps);
      worst = std::max(worst, (fd - J.col(dof)).lpNorm<Eigen::Infinity>());
    }
    EXPECT_LT(worst, 1e-6) << "t = " << t;
  }
}

TEST(CassieIk, EverySampleOfTheDefaultGaitMeetsItsTargets) {
  const GaitParams p = defaultParams();
  const GaitGenerator gen(p);
  ReferenceReport rep;
  const ReferenceTrajectory traj = buildReference(p, ik(), &rep);
  EXPECT_TRUE(rep.all_converged);
  EXPECT_TRUE(rep.within_limits);
  EXPECT_LT(rep.max_foot_error, 1e-3);
  EXPECT_LT(rep.max_loop_violation, 1e-3);
  EXPECT_LT(rep.max_foot_orientation_error, 0.01);
  const model::CassieIndex& ix = ik().index();
  for (const ReferenceSample& s : traj.samples) {
    const GaitSample g = gen.sample(s.time);
    EXPECT_LT((s.qpos.segment<3>(ix.pelvis_qpos) - g.pelvis_position).norm(), 1e-3);
    const Eigen::Quaterniond q(s.qpos(3), s.qpos(4), s.qpos(5), s.qpos(6));
    EXPECT_LT(q.angularDistance(Eigen::Quaterniond::Identity()), 0.01);
    // the loops are closed in the model itself, not only in the solver's residual
    const Eigen::VectorXd r = ik().residual(targetAt(gen, s.time), s.qpos);
    EXPECT_LT(r.lpNorm<Eigen::Infinity>(), 1e-6);
  }
  // the shipped file is what the shipped parameters make
  const ReferenceTrajectory shipped = ReferenceTrajectory::load("config/gait/walk.traj");
  ASSERT_EQ(shipped.size(), traj.size());
  for (int i = 0; i < traj.size(); ++i) {
    EXPECT_LT((shipped.samples[i].qpos - traj.samples[i].qpos).lpNorm<Eigen::Infinity>(), 1e-8);
  }
}

TEST(ReferenceTrajectory, PeriodicUpToTheForwardOffset) {
  const GaitParams p = defaultParams();
  const ReferenceTrajectory traj = buildReference(p, ik());
  const GaitGenerator gen(p);
  Eigen::VectorXd q = traj.samples.back().qpos;
  const IkResult res = ik().solve(targetAt(gen, p.period()), q);  // one full cycle later
  ASSERT_TRUE(res.converged);
  Eigen::VectorXd expect = traj.samples.front().qpos;
  expect(0) += traj.forward_progression;
  // the pelvis and every state joint (the rod's spin about its own axis is free, so the ball
  // joint's quaternion is not compared)
  EXPECT_LT((q.head<7>() - expect.head<7>()).lpNorm<Eigen::Infinity>(), 1e-6);
  for (std::size_t j = 0; j < model::kNumJoints; ++j) {
    const int a = ik().index().joint_qpos[j];
    EXPECT_NEAR(q(a), expect(a), 1e-6) << model::kJointNames[j];
  }
}

TEST(ReferenceTrajectory, VelocitiesMatchFiniteDifferences) {
  // a finely sampled cycle so the central difference is accurate
  GaitParams p = defaultParams();
  p.samples_per_cycle = 810;
  p.control_dt = 0.001;
  const ReferenceTrajectory traj = buildReference(p, ik());
  const mjModel* m = ik().model();
  const int n = traj.size();
  double worst = 0.0, scale = 0.0;
  for (int i = 1; i + 1 < n; ++i) {
    std::vector<mjtNum> fd(m->nv);
    // mj_differentiatePos is not in MuJoCo 2.2's API: difference the joints by hand
    const Eigen::VectorXd& a = traj.samples[i - 1].qpos;
    const Eigen::VectorXd& b = traj.samples[i + 1].qpos;
    for (std::size_t j = 0; j < model::kNumJoints; ++j) {
      const int qa = ik().index().joint_qpos[j], da = ik().index().joint_dof[j];
      const double v_fd = (b(qa) - a(qa)) / (2 * p.control_dt);
      worst = std::max(worst, std::abs(v_fd - traj.samples[i].qvel(da)));
      scale = std::max(scale, std::abs(traj.samples[i].qvel(da)));
    }
    for (int k = 0; k < 3; ++k) {
      const double v_fd = (b(k) - a(k)) / (2 * p.control_dt);
      worst = std::max(worst, std::abs(v_fd - traj.samples[i].qvel(k)));
    }
  }
  EXPECT_LT(worst, 0.01 * scale) << "worst " << worst << " of peak joint speed " << scale;
}

TEST(ReferenceTrajectory, SaveLoadRoundTripAndBadFiles) {
  const ReferenceTrajectory traj = ReferenceTrajectory::load("config/gait/walk.traj");
  const std::string path = "/tmp/cassie_irl_test.traj";
  traj.save(path);
  const ReferenceTrajectory back = ReferenceTrajectory::load(path);
  ASSERT_EQ(back.size(), traj.size());
  EXPECT_EQ(back.nq, traj.nq);
  EXPECT_NEAR(back.forward_progression, traj.forward_progression, 1e-12);
  EXPECT_NEAR((back.samples[5].qvel - traj.samples[5].qvel).norm(), 0.0, 1e-9);
  EXPECT_EQ(back.samples[5].stance, traj.samples[5].stance);
  EXPECT_NEAR(back.params.stride, traj.params.stride, 1e-12);
  for (std::size_t k = 0; k < model::kNumMotors; ++k) {
    EXPECT_NEAR(back.samples[5].motor_torque[k], traj.samples[5].motor_torque[k], 1e-9);
    EXPECT_NEAR(back.samples[5].motor_velocity[k], traj.samples[5].motor_velocity[k], 1e-9);
  }
  EXPECT_TRUE(back.params.pd_feedforward);
  // the command of a sample: the PD delivers the feed-forward torque at the reference state
  const sim::MotorCommand cmd = referenceCommand(traj.samples[5]);
  double largest = 0.0;
  for (std::size_t k = 0; k < model::kNumMotors; ++k) {
    EXPECT_EQ(cmd.q[k], traj.samples[5].motor_target[k]);
    EXPECT_EQ(cmd.qd[k], traj.samples[5].motor_velocity[k]);
    EXPECT_EQ(cmd.tau_ff[k], traj.samples[5].motor_torque[k]);
    largest = std::max(largest, std::abs(cmd.tau_ff[k]));
  }
  EXPECT_GT(largest, 20.0);  // a stance leg carries the robot

  auto expectError = [&](const std::string& contents, const std::string& fragment) {
    std::ofstream(path) << contents;
    try {
      ReferenceTrajectory::load(path);
      FAIL() << "expected an error containing '" << fragment << "'";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  EXPECT_THROW(ReferenceTrajectory::load("/nonexistent.traj"), ConfigError);
  expectError("hello\n", "not a cassie_irl reference trajectory");
  std::ifstream in("config/gait/walk.traj");
  std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string truncated = good.substr(0, good.rfind(',', good.size() - 2)) + "\n";
  expectError(truncated, "columns");
  std::string with_nan = good;
  with_nan.replace(with_nan.rfind(",0") + 1, 1, "nan");
  expectError(with_nan, "not a finite number");
  expectError("# cassie_irl reference trajectory v1\n# nq: 35\n", "header lacks");
}

TEST(CassieIk, UnreachableTargetReturnsBestEffortWithoutThrowing) {
  IkTarget target;
  target.pelvis_position = {0, 0, 1.0};
  target.feet[0].position = {0.0, 0.14, -1.0};  // a metre below reach
  target.feet[1].position = {0.0, -0.14, 0.02};
  Eigen::VectorXd q = ik().standingQpos();
  IkResult res;
  ASSERT_NO_THROW(res = ik().solve(target, q));
  EXPECT_FALSE(res.converged);
  EXPECT_GT(res.foot_position_error, 0.5);
  EXPECT_TRUE(res.within_limits);  // it stops at the joint limits
  EXPECT_TRUE(q.allFinite());
  Eigen::VectorXd wrong(3);
  EXPECT_THROW(ik().solve(target, wrong), InvalidArgument);
}
