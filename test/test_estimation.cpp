// The state estimator (estimation/): leg kinematics against the simulator, the contact detector,
// the invariant EKF on synthetic IMU data, at rest, on NaN input, and on the expert walking in
// CassieSim at 2 kHz with sensor noise on, open loop (errors against the truth) and closed loop
// (the policy observes the estimate and still walks).
//
// The walking bounds are the figures measured on a 2-vCPU VM (eval_estimator, 10 s, noise on,
// seed 1) with a margin; see the README's state-estimator paragraph for the measured values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/control/imitation_policy_controller.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/estimation/contact_ekf.h"
#include "cassie_irl/gait/reference_start.h"
#include "cassie_irl/gait/reference_trajectory.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;
using estimation::ContactEkf;
using estimation::Estimate;
using estimation::EstimatorInput;

namespace {

Eigen::Vector3d vec(const sim::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
Eigen::Quaterniond quat(const sim::Quat& q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]); }
double yawOf(const Eigen::Matrix3d& r) { return std::atan2(r(1, 0), r(0, 0)); }
double tiltDeg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Vector3d za = a.toRotationMatrix().transpose().col(2), zb = b.toRotationMatrix().transpose().col(2);
  return std::acos(std::clamp(za.dot(zb), -1.0, 1.0)) * 180.0 / M_PI;
}

// the expert walking in a CassieSim stepped one physics tick at a time; the estimator sees the
// IMU and encoders of every tick
struct Walk {
  env::ImitationEnvConfig env_config;
  std::unique_ptr<sim::CassieSim> sim;
  std::unique_ptr<control::ImitationPolicyController> controller;
  std::unique_ptr<ContactEkf> ekf;
  std::uint64_t control_step = 0;
  long tick = 0;

  explicit Walk(bool noise, std::uint64_t seed = 1) {
    env_config = env::loadImitationEnvConfig("config/imitation.yaml");
    env_config.sim.noise.enabled = noise;
    env_config.sim.noise.seed = seed;
    sim = std::make_unique<sim::CassieSim>(env_config.sim);
    control::ImitationPolicyConfig pc;
    pc.policy_file = "config/policies/expert_mlp.yaml";
    controller = std::make_unique<control::ImitationPolicyController>(pc);
    ekf = std::make_unique<ContactEkf>(estimation::loadEstimatorConfig("config/estimator.yaml"));
    const gait::ReferenceTrajectory ref = gait::ReferenceTrajectory::load("config/gait/walk.traj");
    const gait::ReferenceSample& s0 = ref.samples[0];
    gait::placeOnReference(*sim, s0);
    const sim::SensorSnapshot& t = truth();
    ekf->reset(vec(t.pelvis_position), quat(t.pelvis_orientation), vec(t.pelvis_linear_velocity));
    ekf->update(estimation::inputFromSnapshot(t, 0.0));
  }
  const sim::SensorSnapshot& truth() const { return sim->sensors(); }
  double dt() const { return sim->physicsTimestep(); }
  // one physics tick; the policy acts every control period on the truth or on the estimate
  bool step(bool closed_loop, const std::function<void(EstimatorInput&)>& tamper = {}) {
    if (tick % env_config.sim.control_steps == 0) {
      sim::SensorSnapshot state = truth();
      state.step = control_step++;
      if (closed_loop) estimation::applyEstimate(ekf->estimate(), state);
      sim->setTargetSafe(controller->act(state));
    }
    ++tick;
    if (sim->stepPhysics(1) != sim::StepStatus::kOk) return false;
    EstimatorInput in = estimation::inputFromSnapshot(truth(), dt());
    if (tamper) tamper(in);
    ekf->update(in);
    return truth().pelvis_position[2] > env_config.min_height;
  }
};

struct Errors {
  double vel_sum2[3] = {0, 0, 0};
  double tilt_max = 0, height_max = 0, yaw_max = 0, height_sum2 = 0;
  long n = 0, agree = 0, feet = 0;
  void add(const sim::SensorSnapshot& t, const Estimate& e) {
    const Eigen::Vector3d ev = e.linear_velocity - vec(t.pelvis_linear_velocity);
    for (int a = 0; a < 3; ++a) vel_sum2[a] += ev[a] * ev[a];
    tilt_max = std::max(tilt_max, tiltDeg(e.orientation, quat(t.pelvis_orientation)));
    const double eh = e.position.z() - t.pelvis_position[2];
    height_max = std::max(height_max, std::abs(eh));
    height_sum2 += eh * eh;
    yaw_max = std::max(yaw_max, std::abs(std::remainder(yawOf(e.orientation.toRotationMatrix()) -
                                                            yawOf(quat(t.pelvis_orientation).toRotationMatrix()),
                                                        2.0 * M_PI)) *
                                    180.0 / M_PI);
    for (std::size_t l = 0; l < 2; ++l) {
      agree += (t.foot_wrench[l][2] > env::kStanceForce) == e.contact[l] ? 1 : 0;
      ++feet;
    }
    ++n;
  }
  double velRms(int a) const { return std::sqrt(vel_sum2[a] / n); }
  double heightRms() const { return std::sqrt(height_sum2 / n); }
  double agreement() const { return 100.0 * agree / feet; }
};

}  // namespace

// ------------------------------------------------------------------------- leg kinematics

TEST(LegKinematics, FootPointMatchesTheSimulatorsFootSiteWhileWalking) {
  Walk w(/*noise=*/false);
  estimation::LegKinematics kin;
  const int imu = w.sim->index().imu_site;
  for (int k = 0; k < 2000; ++k) {
    ASSERT_TRUE(w.step(false));
    if (k % 97) continue;
    ASSERT_TRUE(kin.update(w.truth().q));
    const mjData* d = w.sim->data();
    Eigen::Matrix3d R;
    for (int i = 0; i < 9; ++i) R(i / 3, i % 3) = d->site_xmat[9 * imu + i];
    for (std::size_t l = 0; l < 2; ++l) {
      const Eigen::Vector3d expected =
          R.transpose() * (vec(w.truth().foot_position[l]) - Eigen::Vector3d(d->site_xpos + 3 * imu));
      EXPECT_LT((kin.footPosition(l) - expected).norm(), 1e-9) << "leg " << l << " tick " << k;
    }
  }
}

TEST(LegKinematics, JacobianMatchesFiniteDifferences) {
  estimation::LegKinematics kin;
  sim::JointArray q{};
  const double pose[7] = {0.05, -0.03, 0.5, -1.2, -0.02, 1.4, -1.5};
  for (std::size_t l = 0; l < 2; ++l) {
    for (int j = 0; j < 7; ++j) q[7 * l + j] = pose[j];
  }
  ASSERT_TRUE(kin.update(q));
  const estimation::FootJacobian J0 = kin.footJacobian(0), J1 = kin.footJacobian(1);
  const Eigen::Vector3d f0 = kin.footPosition(0), f1 = kin.footPosition(1);
  const double h = 1e-6;
  for (int j = 0; j < 7; ++j) {
    sim::JointArray qp = q;
    qp[j] += h;
    qp[7 + j] += h;
    ASSERT_TRUE(kin.update(qp));
    EXPECT_LT(((kin.footPosition(0) - f0) / h - J0.col(j)).norm(), 1e-5) << "left joint " << j;
    EXPECT_LT(((kin.footPosition(1) - f1) / h - J1.col(j)).norm(), 1e-5) << "right joint " << j;
  }
}

TEST(LegKinematics, HeelSpringFromTheRodClosureFollowsTheSimulatorsHeelJoint) {
  Walk w(/*noise=*/false);
  estimation::LegKinematics kin;
  const mjModel* m = w.sim->model();
  const int heel = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "left_heel_spring")];
  // at the start (springs at rest, loops closed) the closure gives rest
  ASSERT_TRUE(kin.update(w.truth().q));
  EXPECT_NEAR(kin.heelSpringDeflection(0), w.sim->data()->qpos[heel], 2e-3);
  double sxy = 0, sxx = 0, syy = 0;
  for (int k = 0; k < 4000; ++k) {
    ASSERT_TRUE(w.step(false));
    ASSERT_TRUE(kin.update(w.truth().q));
    const double x = w.sim->data()->qpos[heel], y = kin.heelSpringDeflection(0);
    sxy += x * y;
    sxx += x * x;
    syy += y * y;
  }
  // the simulator's rod constraint is soft (it stretches under load), so the rigid-rod closure
  // reads a larger angle than the heel joint's: the same sign and shape, a scale of about 1.8
  // (measured) that the contact force map's heel_gain absorbs
  const double corr = sxy / std::sqrt(sxx * syy), scale = sxy / sxx;
  EXPECT_GT(corr, 0.99);
  EXPECT_GT(scale, 1.0);
  EXPECT_LT(scale, 2.5);
}

TEST(LegKinematics, NonFiniteAnglesKeepThePreviousResult) {
  estimation::LegKinematics kin;
  sim::JointArray q{};
  ASSERT_TRUE(kin.update(q));
  const Eigen::Vector3d before = kin.footPosition(0);
  q[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(kin.update(q));
  EXPECT_EQ(kin.footPosition(0), before);
}

// ------------------------------------------------------------------------- contact detector

TEST(ContactDetector, HysteresisAndDebounce) {
  estimation::ContactConfig c;
  c.shin_gain = 1000.0;
  c.heel_gain = 0.0;
  c.force_on = 60.0;
  c.force_off = 30.0;
  c.min_ticks = 3;
  estimation::ContactDetector det(c);
  // 100 N of compression: contact after min_ticks ticks, not before
  EXPECT_FALSE(det.update(0, -0.1, 0.0));
  EXPECT_FALSE(det.update(0, -0.1, 0.0));
  EXPECT_TRUE(det.update(0, -0.1, 0.0));
  EXPECT_NEAR(det.force(0), 100.0, 1e-9);
  // 45 N, inside the band: stays in contact
  for (int k = 0; k < 10; ++k) EXPECT_TRUE(det.update(0, -0.045, 0.0));
  // one tick below force_off is not enough
  EXPECT_TRUE(det.update(0, -0.01, 0.0));
  EXPECT_TRUE(det.update(0, -0.045, 0.0));
  // three are
  det.update(0, -0.01, 0.0);
  det.update(0, -0.01, 0.0);
  EXPECT_FALSE(det.update(0, -0.01, 0.0));
  // extension (positive deflection) is no force, never negative
  det.update(0, 0.05, 0.0);
  EXPECT_EQ(det.force(0), 0.0);
  // the other leg is independent, NaN keeps the state
  EXPECT_FALSE(det.contact(1));
  EXPECT_FALSE(det.update(1, std::numeric_limits<double>::quiet_NaN(), 0.0));
}

// ------------------------------------------------------------------------- filter, synthetic

// a synthetic trajectory with a known solution: constant body rate, world acceleration
// A (sin t, cos t, 0); no foot in contact (all joints 0: springs at rest), so the filter is pure
// IMU integration and must reproduce the kinematics to the integration error of a 0.5 ms step
TEST(ContactEkf, PureImuPropagationMatchesIntegratedKinematics) {
  ContactEkf ekf;
  const Eigen::Vector3d w(0.3, -0.2, 0.5), v0(0.5, -0.1, 0.2), p0(1.0, 2.0, 1.0);
  const double A = 1.5, g = ekf.config().gravity, dt = 0.0005;
  const Eigen::Matrix3d R0 = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector3d r = ekf.kinematics().imuInPelvis();
  auto rot = [&](double t) { return Eigen::Matrix3d(R0 * Eigen::AngleAxisd(w.norm() * t, w.normalized())); };
  auto acc = [&](double t) { return Eigen::Vector3d(A * std::sin(t), A * std::cos(t), 0.0); };
  auto vel = [&](double t) { return Eigen::Vector3d(v0 + Eigen::Vector3d(A * (1 - std::cos(t)), A * std::sin(t), 0)); };
  auto pos = [&](double t) {
    return Eigen::Vector3d(p0 + v0 * t + Eigen::Vector3d(A * (t - std::sin(t)), A * (1 - std::cos(t)), 0));
  };
  // the filter is reset at the pelvis: the IMU trajectory above, moved by the mounting offset
  // (reset() sets the IMU's velocity to the one given: it has no angular velocity yet)
  ekf.reset(p0 - R0 * r, Eigen::Quaterniond(R0), v0);
  EstimatorInput in;
  in.q.fill(0.0);
  const int n = 4000;  // 2 s
  for (int k = 0; k <= n; ++k) {
    const double t = k * dt;
    in.dt = k == 0 ? 0.0 : dt;
    in.gyro = w;
    in.accelerometer = rot(t).transpose() * (acc(t) + Eigen::Vector3d(0, 0, g));
    const Estimate& e = ekf.update(in);
    ASSERT_FALSE(e.contact[0] || e.contact[1]);
    if (k % 400) continue;
    const Eigen::Matrix3d R = e.orientation.toRotationMatrix();
    const Eigen::Vector3d p_imu = e.position + R * r;
    const Eigen::Vector3d v_imu = e.linear_velocity + R * e.angular_velocity.cross(r);
    EXPECT_LT(Eigen::AngleAxisd(R.transpose() * rot(t)).angle(), 1e-9) << "t " << t;
    EXPECT_LT((v_imu - vel(t)).norm(), 2e-3) << "t " << t;
    EXPECT_LT((p_imu - pos(t)).norm(), 2e-3) << "t " << t;
  }
}

TEST(ContactEkf, NonFiniteInputIsFlaggedNeverPropagatedAndRecovered) {
  Walk w(/*noise=*/true);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < 2000; ++k) ASSERT_TRUE(w.step(false));
  // 20 ticks of NaN gyro, then 20 of NaN joint angles, then clean input again
  for (int k = 0; k < 40; ++k) {
    ASSERT_TRUE(w.step(false, [&](EstimatorInput& in) {
      if (k < 20)
        in.gyro.x() = nan;
      else
        in.q[3] = nan;
    }));
    const Estimate& e = w.ekf->estimate();
    EXPECT_FALSE(e.input_valid);
    EXPECT_TRUE(e.healthy);
    EXPECT_TRUE(e.position.allFinite() && e.linear_velocity.allFinite() && e.orientation.coeffs().allFinite());
    EXPECT_TRUE(w.ekf->covariance().allFinite());
  }
  EXPECT_EQ(w.ekf->estimate().rejected_inputs, 40u);
  Errors err;
  for (int k = 0; k < 2000; ++k) {
    ASSERT_TRUE(w.step(false));
    err.add(w.truth(), w.ekf->estimate());
  }
  EXPECT_TRUE(w.ekf->estimate().input_valid);
  for (int a = 0; a < 3; ++a) EXPECT_LT(err.velRms(a), 0.15) << "axis " << a;
  EXPECT_LT(err.tilt_max, 3.0);
}

TEST(ContactEkf, InfiniteDtAndAllNanTickDoNotCorruptTheState) {
  ContactEkf ekf;
  ekf.reset(Eigen::Vector3d(0, 0, 1), Eigen::Quaterniond::Identity());
  EstimatorInput in;
  in.accelerometer = Eigen::Vector3d(0, 0, ekf.config().gravity);
  in.dt = std::numeric_limits<double>::infinity();
  ekf.update(in);
  in.dt = 0.0005;
  in.gyro.fill(std::numeric_limits<double>::quiet_NaN());
  in.accelerometer.fill(std::numeric_limits<double>::quiet_NaN());
  in.q.fill(std::numeric_limits<double>::quiet_NaN());
  const Estimate& e = ekf.update(in);
  EXPECT_FALSE(e.input_valid);
  EXPECT_TRUE(e.healthy);
  EXPECT_TRUE(e.position.allFinite());
  EXPECT_EQ(e.rejected_inputs, 2u);
}

// ------------------------------------------------------------------------- at rest

// hanging on the gantry, feet just touching: velocity ~ 0, no position drift over 5 s, with the
// simulator's sensor noise on
TEST(ContactEkf, StaticRobotOnTheGantryHasNoVelocityAndNoDrift) {
  sim::SimConfig sc = sim::loadSimConfig("config/sim.yaml");
  sc.noise.enabled = true;
  sim::CassieSim sim(sc);
  sim.reset();
  ASSERT_TRUE(sim.onGantry());
  sim.setTarget(sim.standingTarget());
  ContactEkf ekf(estimation::loadEstimatorConfig("config/estimator.yaml"));
  const sim::SensorSnapshot& t = sim.sensors();
  ekf.reset(vec(t.pelvis_position), quat(t.pelvis_orientation));
  ekf.update(estimation::inputFromSnapshot(t, 0.0));
  const Eigen::Vector3d p0 = vec(t.pelvis_position);
  double vmax = 0.0;
  for (int k = 0; k < 10000; ++k) {
    sim.stepPhysics(1);
    const Estimate& e = ekf.update(estimation::inputFromSnapshot(t, sim.physicsTimestep()));
    vmax = std::max(vmax, e.linear_velocity.norm());
  }
  const Estimate& e = ekf.estimate();
  EXPECT_LT(vmax, 0.05);
  EXPECT_LT((e.position - p0).norm(), 0.02);
  EXPECT_LT(tiltDeg(e.orientation, quat(t.pelvis_orientation)), 0.5);
  EXPECT_TRUE(e.healthy);
}

// ------------------------------------------------------------------------- walking

TEST(ContactEkf, WalkingTenSecondsWithSensorNoiseStaysWithinTheMeasuredBounds) {
  Walk w(/*noise=*/true);
  Errors err;
  const Eigen::Vector3d start = vec(w.truth().pelvis_position);
  for (int k = 0; k < 20000; ++k) {
    ASSERT_TRUE(w.step(false)) << "the expert fell at tick " << k;
    err.add(w.truth(), w.ekf->estimate());
  }
  const Estimate& e = w.ekf->estimate();
  const double walked = (vec(w.truth().pelvis_position) - start).head<2>().norm();
  const double drift = (e.position - vec(w.truth().pelvis_position)).head<2>().norm();
  std::cout << "[walking 10 s, noise on] walked " << walked << " m; velocity rms " << err.velRms(0) << " "
            << err.velRms(1) << " " << err.velRms(2) << " m/s; tilt max " << err.tilt_max << " deg; yaw max "
            << err.yaw_max << " deg; height rms " << err.heightRms() << " max " << err.height_max << " m; drift "
            << drift << " m; contact agreement " << err.agreement() << " %\n";
  EXPECT_GT(walked, 5.0);
  // measured (2-vCPU VM, seed 1): velocity rms 0.013 / 0.026 / 0.012 m/s, tilt max 0.26 deg,
  // yaw max 0.08 deg, height max 0.023 m, drift 0.185 m of 7.33 m, contact agreement 97.5 %
  EXPECT_LT(err.velRms(0), 0.03);
  EXPECT_LT(err.velRms(1), 0.05);
  EXPECT_LT(err.velRms(2), 0.03);
  EXPECT_LT(err.tilt_max, 1.0);
  EXPECT_LT(err.yaw_max, 0.5);
  EXPECT_LT(err.height_max, 0.05);
  EXPECT_LT(drift, 0.4);
  EXPECT_GT(err.agreement(), 95.0);
  EXPECT_TRUE(e.healthy);
  EXPECT_EQ(e.rejected_inputs, 0u);
}

// the real proof: the policy's observation takes the pelvis orientation, velocities and the
// stance foot's force from the estimate, and the expert still walks 10 s
TEST(ContactEkf, ExpertWalksTenSecondsOnTheEstimate) {
  Walk w(/*noise=*/true, /*seed=*/2);
  const Eigen::Vector3d start = vec(w.truth().pelvis_position);
  for (int k = 0; k < 20000; ++k) {
    ASSERT_TRUE(w.step(true)) << "fell at " << k * w.dt() << " s walking on the estimate";
  }
  EXPECT_GT((vec(w.truth().pelvis_position) - start).head<2>().norm(), 5.0);
  EXPECT_TRUE(w.ekf->estimate().healthy);
}

// ------------------------------------------------------------------------- config

TEST(EstimatorConfig, ShippedFileLoadsAndBadKeysAreRefused) {
  const estimation::EstimatorConfig c = estimation::loadEstimatorConfig("config/estimator.yaml");
  EXPECT_GT(c.contact.force_on, c.contact.force_off);
  const std::string dir = ::testing::TempDir();
  auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = dir + "/" + name;
    std::ofstream(path) << text;
    return path;
  };
  auto message = [](const std::string& path) {
    try {
      estimation::loadEstimatorConfig(path);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string misspelt = message(write("est_misspelt.yaml", "gyro_nosie: 0.01\n"));
  EXPECT_NE(misspelt.find("gyro_nosie"), std::string::npos) << misspelt;
  EXPECT_NE(misspelt.find("gyro_noise"), std::string::npos) << misspelt;
  const std::string nested = message(write("est_nested.yaml", "contact:\n  force_onn: 10\n"));
  EXPECT_NE(nested.find("contact.force_onn"), std::string::npos) << nested;
  const std::string range = message(write("est_range.yaml", "contact:\n  force_on: 20\n  force_off: 50\n"));
  EXPECT_NE(range.find("contact.force_off"), std::string::npos) << range;
  const std::string negative = message(write("est_negative.yaml", "foot_slip: -1\n"));
  EXPECT_NE(negative.find("foot_slip"), std::string::npos) << negative;
}
