// Reward analysis: locomotion features on hand-set states, gait events against the reference
// gait's contact schedule, the value decomposition (monotonic mixer, fit, files) and Integrated
// Gradients (quadrature, exactness on known functions, completeness on the model).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

#include "analysis/integrated_gradients_torch.h"
#include "cassie_irl/analysis/features.h"
#include "cassie_irl/analysis/gait_events.h"
#include "cassie_irl/analysis/integrated_gradients.h"
#include "cassie_irl/analysis/value_decomposition.h"
#include "cassie_irl/common/errors.h"
#include "cassie_irl/control/standing_controller.h"
#include "cassie_irl/gait/reference_trajectory.h"
#include "cassie_irl/model/inverse_dynamics.h"
#include "cassie_irl/sim/cassie_sim.h"

using namespace cassie_irl;
using namespace cassie_irl::analysis;

namespace {

constexpr double kPi = 3.14159265358979323846;

// rotation quaternion (w, x, y, z) of yaw psi then pitch theta (z-y-x Euler, roll 0)
sim::Quat yawPitch(double psi, double theta) {
  const double cy = std::cos(psi / 2), sy = std::sin(psi / 2), cp = std::cos(theta / 2), sp = std::sin(theta / 2);
  return {cy * cp, -sy * sp, cy * sp, sy * cp};
}

sim::Quat multiply(const sim::Quat& a, const sim::Quat& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3], a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1], a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

// Cassie balancing on flat ground under the standing controller, settled for 1.2 s
const sim::SensorSnapshot& standingSnapshot() {
  static const sim::SensorSnapshot snap = [] {
    sim::SimConfig c = sim::loadSimConfig("config/sim.yaml");
    c.start_on_gantry = false;
    c.noise.enabled = false;
    sim::CassieSim s(c);
    s.reset();
    control::StandingController stand;
    for (int i = 0; i < 40; ++i) {
      s.setTarget(stand.act(s.sensors()));
      s.stepControl();
    }
    return s.sensors();
  }();
  return snap;
}

// the same joints with the pelvis set exactly level, facing +x (a hand-set state)
sim::SensorSnapshot levelSnapshot() {
  sim::SensorSnapshot s = standingSnapshot();
  s.pelvis_orientation = {1, 0, 0, 0};
  return s;
}

FeatureSet& features() {
  static FeatureSet f;
  return f;
}

std::vector<FeatureGroup> makeGroups(const std::vector<int>& dims) {
  std::vector<FeatureGroup> g;
  int offset = 0;
  for (std::size_t i = 0; i < dims.size(); ++i) {
    FeatureGroup fg;
    fg.name = "g" + std::to_string(i);
    fg.unit = "1";
    fg.dim = dims[i];
    fg.offset = offset;
    for (int k = 0; k < dims[i]; ++k) fg.components.push_back(std::to_string(k));
    offset += dims[i];
    g.push_back(fg);
  }
  return g;
}

std::vector<double> randomRows(int n, int d, double scale, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, scale);
  std::vector<double> x(static_cast<std::size_t>(n) * d);
  for (double& v : x) v = g(rng);
  return x;
}

std::string tempPath(const std::string& name) {
  return (testing::TempDir().empty() ? std::string("/tmp/") : testing::TempDir()) + name;
}

}  // namespace

// ------------------------------------------------------------------ features

TEST(Features, LayoutNamesUnitsAndSelection) {
  const FeatureSet& f = features();
  EXPECT_EQ(f.dim(), 45);
  ASSERT_EQ(f.groups().size(), allFeatureGroupNames().size());
  int offset = 0;
  for (const FeatureGroup& g : f.groups()) {
    EXPECT_EQ(g.offset, offset) << g.name;
    EXPECT_EQ(static_cast<int>(g.components.size()), g.dim) << g.name;
    EXPECT_FALSE(g.unit.empty()) << g.name;
    offset += g.dim;
  }
  const std::vector<std::string> names = f.dimensionNames();
  ASSERT_EQ(static_cast<int>(names.size()), f.dim());
  EXPECT_EQ(names[f.groups()[f.groupIndex("foot_force")].offset], "foot_force.left");
  EXPECT_EQ(names[f.groups()[f.groupIndex("com_velocity")].offset + 1], "com_velocity.lateral");
  EXPECT_EQ(names[f.groups()[f.groupIndex("pelvis_pitch")].offset], "pelvis_pitch");
  EXPECT_EQ(f.dimensionUnits()[f.groups()[f.groupIndex("foot_force")].offset], "N");

  FeatureSet sub({"foot_force", "pelvis_pitch"});
  EXPECT_EQ(sub.dim(), 3);
  EXPECT_EQ(sub.groups()[0].name, "foot_force");
  EXPECT_EQ(sub.groups()[1].offset, 2);
  const std::vector<double> x = sub.compute(standingSnapshot(), MotorAction{});
  const LocomotionFeatures all = features().computeAll(standingSnapshot(), MotorAction{});
  EXPECT_EQ(x[0], all.foot_force[0]);
  EXPECT_EQ(x[2], all.pelvis_pitch);

  EXPECT_THROW(FeatureSet({"foot_forces"}), ConfigError);
  EXPECT_THROW(FeatureSet({"state", "state"}), ConfigError);
  EXPECT_THROW(f.groupIndex("nope"), ConfigError);
  EXPECT_THROW(FeatureSet({}, "urdf/missing.xml"), ModelError);
}

TEST(Features, StandingRobotOnBothFeet) {
  const sim::SensorSnapshot& s = standingSnapshot();
  const LocomotionFeatures f = features().computeAll(s, MotorAction{});
  // the kinematics match the simulation's own foot points
  for (int l = 0; l < 2; ++l) {
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(f.foot_point[l][a], s.foot_position[l][a], 1e-9);
  }
  // the weight (33.3 kg) is carried by the two feet, about equally
  const double weight = 33.312 * 9.81;
  EXPECT_NEAR(f.foot_force[0] + f.foot_force[1], weight, 0.1 * weight);
  EXPECT_NEAR(f.foot_force[0], f.foot_force[1], 0.15 * weight);
  // feet flat, pelvis level, CoM over the feet, standing still
  for (int l = 0; l < 2; ++l) EXPECT_NEAR(f.foot_pitch[l], 0.0, 0.02) << l;
  EXPECT_NEAR(f.pelvis_pitch, 0.0, 0.05);
  EXPECT_NEAR(f.com_to_feet_center[0], 0.0, 0.06);
  EXPECT_NEAR(f.com_to_feet_center[1], 0.0, 0.02);
  EXPECT_GT(f.com_to_feet_center[2], 0.6);
  for (double v : f.com_velocity) EXPECT_NEAR(v, 0.0, 0.05);
  // the legs mirror each other
  EXPECT_NEAR(f.leg_roll[0], -f.leg_roll[1], 1e-3);
  EXPECT_NEAR(f.leg_pitch[0], f.leg_pitch[1], 1e-3);
  EXPECT_EQ(f.hip_yaw[0], s.q[1]);
  EXPECT_EQ(f.hip_yaw[1], s.q[8]);
  for (std::size_t j = 0; j < model::kNumJoints; ++j) EXPECT_EQ(f.state[j], s.q[j]);
}

TEST(Features, ZeroFootForceInFlight) {
  sim::SimConfig c = sim::loadSimConfig("config/sim.yaml");
  c.start_on_gantry = true;
  c.gantry_lift = 0.2;
  c.noise.enabled = false;
  sim::CassieSim sim(c);
  sim.reset();
  sim.setTarget(sim.standingTarget());
  for (int i = 0; i < 5; ++i) sim.stepControl();
  const LocomotionFeatures f = features().computeAll(sim.sensors(), MotorAction{});
  EXPECT_EQ(f.foot_force[0], 0.0);
  EXPECT_EQ(f.foot_force[1], 0.0);
  const std::vector<double> x = features().compute(sim.sensors(), MotorAction{});
  const int ff = features().groups()[features().groupIndex("foot_force")].offset;
  EXPECT_EQ(x[ff], 0.0);
  EXPECT_EQ(x[ff + 1], 0.0);
}

TEST(Features, TiltedPelvisPitchAndHeadingInvariance) {
  const sim::SensorSnapshot base = levelSnapshot();
  const LocomotionFeatures upright = features().computeAll(base, MotorAction{});
  const double theta = 0.2, psi = 0.7;
  // the whole robot pitched nose down by theta about the pelvis origin: the pelvis pitch is
  // theta, the legs (pelvis frame) do not change, each foot pitches down by theta
  sim::SensorSnapshot s = base;
  s.pelvis_orientation = yawPitch(0.0, theta);
  const LocomotionFeatures tilted = features().computeAll(s, MotorAction{});
  EXPECT_NEAR(tilted.pelvis_pitch, theta, 1e-12);
  for (int l = 0; l < 2; ++l) {
    EXPECT_NEAR(tilted.leg_pitch[l], upright.leg_pitch[l], 1e-9);
    EXPECT_NEAR(tilted.leg_roll[l], upright.leg_roll[l], 1e-9);
    EXPECT_NEAR(tilted.foot_pitch[l], upright.foot_pitch[l] + theta, 1e-6);
  }
  // a nose-up tilt has a negative pitch
  s.pelvis_orientation = yawPitch(0.0, -0.1);
  EXPECT_NEAR(features().computeAll(s, MotorAction{}).pelvis_pitch, -0.1, 1e-12);

  // the balancing robot's reading turned by a yaw about the world z axis: every heading-frame
  // feature and every angle is unchanged
  const sim::SensorSnapshot standing = standingSnapshot();
  const LocomotionFeatures before = features().computeAll(standing, MotorAction{});
  sim::SensorSnapshot r = standing;
  const double c = std::cos(psi), sn = std::sin(psi);
  auto turn = [&](sim::Vec3& v) {
    const double x = v[0], y = v[1];
    v[0] = c * x - sn * y;
    v[1] = sn * x + c * y;
  };
  turn(r.pelvis_position);
  turn(r.com_position);
  turn(r.com_velocity);
  turn(r.angular_momentum);
  r.pelvis_orientation = multiply(yawPitch(psi, 0.0), standing.pelvis_orientation);
  const LocomotionFeatures turned = features().computeAll(r, MotorAction{});
  EXPECT_NEAR(turned.pelvis_yaw, before.pelvis_yaw + psi, 1e-9);
  EXPECT_NEAR(turned.pelvis_pitch, before.pelvis_pitch, 1e-9);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(turned.com_velocity[a], before.com_velocity[a], 1e-9);
    EXPECT_NEAR(turned.com_to_feet_center[a], before.com_to_feet_center[a], 1e-9);
    EXPECT_NEAR(turned.com_angular_momentum[a], before.com_angular_momentum[a], 1e-9);
  }
  for (int l = 0; l < 2; ++l) {
    EXPECT_NEAR(turned.foot_pitch[l], before.foot_pitch[l], 1e-9);
    EXPECT_NEAR(turned.leg_pitch[l], before.leg_pitch[l], 1e-9);
    EXPECT_NEAR(turned.leg_roll[l], before.leg_roll[l], 1e-9);
  }
  // a velocity along the heading is all sagittal
  r.com_velocity = {0.3 * std::cos(turned.pelvis_yaw), 0.3 * std::sin(turned.pelvis_yaw), 0.05};
  const LocomotionFeatures walking = features().computeAll(r, MotorAction{});
  EXPECT_NEAR(walking.com_velocity[0], 0.3, 1e-12);
  EXPECT_NEAR(walking.com_velocity[1], 0.0, 1e-12);
  EXPECT_NEAR(walking.com_velocity[2], 0.05, 1e-12);
}

TEST(Features, ComToFeetCenterAndActionNorm) {
  sim::SensorSnapshot s = levelSnapshot();
  const double psi = -0.4;
  s.pelvis_orientation = yawPitch(psi, 0.0);
  const LocomotionFeatures f0 = features().computeAll(s, MotorAction{});
  // CoM placed 0.1 m ahead of, 0.05 m to the right of and 0.8 m above the feet's midpoint, in
  // the heading frame
  const double hx = 0.1, hy = -0.05, hz = 0.8;
  for (int a = 0; a < 2; ++a) s.com_position[a] = 0.5 * (f0.foot_point[0][a] + f0.foot_point[1][a]);
  s.com_position[0] += std::cos(psi) * hx - std::sin(psi) * hy;
  s.com_position[1] += std::sin(psi) * hx + std::cos(psi) * hy;
  s.com_position[2] = 0.5 * (f0.foot_point[0][2] + f0.foot_point[1][2]) + hz;
  MotorAction a{};
  a[0] = 3.0, a[9] = -4.0;
  const LocomotionFeatures f = features().computeAll(s, a);
  EXPECT_NEAR(f.com_to_feet_center[0], hx, 1e-12);
  EXPECT_NEAR(f.com_to_feet_center[1], hy, 1e-12);
  EXPECT_NEAR(f.com_to_feet_center[2], hz, 1e-12);
  EXPECT_DOUBLE_EQ(f.action_norm, 5.0);
  EXPECT_EQ(f.action, a);
}

TEST(Features, LegPitchOfALegPushedForwardAndLegRollOfAnAbductedLeg) {
  const sim::SensorSnapshot base = levelSnapshot();
  const LocomotionFeatures f0 = features().computeAll(base, MotorAction{});
  // swing the left hip pitch by 0.3 rad in whichever direction moves the foot forward
  sim::SensorSnapshot s = base;
  s.q[2] += 0.3;
  LocomotionFeatures f = features().computeAll(s, MotorAction{});
  if (f.foot_point[0][0] < f0.foot_point[0][0]) {
    s.q[2] = base.q[2] - 0.3;
    f = features().computeAll(s, MotorAction{});
  }
  ASSERT_GT(f.foot_point[0][0], base.pelvis_position[0] + 0.021 + 0.1);  // foot well ahead of the hip
  // the angle of hip-to-foot (pelvis upright and facing +x: hip = pelvis + (0.021, 0.135, 0))
  const double vx = f.foot_point[0][0] - (base.pelvis_position[0] + 0.021);
  const double vz = f.foot_point[0][2] - base.pelvis_position[2];
  EXPECT_LT(f.leg_pitch[0], -0.2);  // forward = negative pitch
  EXPECT_NEAR(f.leg_pitch[0], std::atan2(-vx, -vz), 1e-9);
  EXPECT_NEAR(f.leg_pitch[1], f0.leg_pitch[1], 1e-12);  // the other leg did not move

  // the hip roll axis is the pelvis x axis through the reference point: an abduction of the left
  // hip by delta rolls the left leg by exactly delta towards +y
  s = base;
  s.q[0] += 0.1;
  f = features().computeAll(s, MotorAction{});
  EXPECT_NEAR(f.leg_roll[0] - f0.leg_roll[0], 0.1, 1e-9);
  EXPECT_NEAR(f.leg_roll[1], f0.leg_roll[1], 1e-12);
  s.q[7] -= 0.1;  // the right hip's abduction is negative roll
  f = features().computeAll(s, MotorAction{});
  EXPECT_NEAR(f.leg_roll[1] - f0.leg_roll[1], -0.1, 1e-9);
}

TEST(Features, BadReadingsAreRejected) {
  sim::SensorSnapshot s = standingSnapshot();
  s.q[3] = std::nan("");
  EXPECT_THROW(features().computeAll(s, MotorAction{}), InvalidArgument);
  s = standingSnapshot();
  s.pelvis_orientation = {0, 0, 0, 0};
  EXPECT_THROW(features().computeAll(s, MotorAction{}), InvalidArgument);
  MotorAction a{};
  a[4] = INFINITY;
  EXPECT_THROW(features().computeAll(standingSnapshot(), a), InvalidArgument);
}

// ------------------------------------------------------------------ gait events

TEST(GaitEvents, HysteresisIgnoresRingingAroundAThreshold) {
  GaitEventConfig c;  // 50 N touchdown, 20 N lift-off
  // left: air, touchdown at 3 with ringing 45..55 N, lift-off at 9; right: always on the ground
  const std::vector<double> left = {0, 0, 10, 60, 45, 55, 30, 40, 25, 15, 35, 45, 0};
  std::vector<std::array<double, 2>> f;
  for (double v : left) f.push_back({v, 300.0});
  const std::vector<GaitEvent> e = detectGaitEvents(f, c);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].sample, 3);
  EXPECT_EQ(e[0].leg, 0);
  EXPECT_EQ(e[0].type, GaitEventType::kTouchdown);
  EXPECT_EQ(e[1].sample, 9);
  EXPECT_EQ(e[1].type, GaitEventType::kLiftoff);
  EXPECT_EQ(toString(e[1].type), "liftoff");

  // streaming gives the same events, and the state follows them
  GaitEventDetector d(c);
  std::vector<GaitEvent> streamed;
  for (std::size_t i = 0; i < f.size(); ++i) {
    for (const GaitEvent& ev : d.update(f[i])) streamed.push_back(ev);
    if (i == 5) {
      EXPECT_TRUE(d.inContact()[0]);
    }
  }
  ASSERT_EQ(streamed.size(), e.size());
  EXPECT_FALSE(d.inContact()[0]);
  EXPECT_TRUE(d.inContact()[1]);

  // debouncing: a one-sample spike is not a touchdown when two samples are required, and a
  // confirmed event is dated to its first sample
  c.min_samples = 2;
  const std::vector<GaitEvent> e2 = detectGaitEvents({{0, 0}, {80, 0}, {0, 0}, {80, 0}, {90, 0}, {100, 0}}, c);
  ASSERT_EQ(e2.size(), 1u);
  EXPECT_EQ(e2[0].sample, 3);
}

TEST(GaitEvents, BadConfigAndForcesAreRejected) {
  GaitEventConfig c;
  c.liftoff_force = 60.0;
  EXPECT_THROW(GaitEventDetector{c}, ConfigError);
  c = {};
  c.min_samples = 0;
  EXPECT_THROW(GaitEventDetector{c}, ConfigError);
  GaitEventDetector d;
  EXPECT_THROW(d.update({std::nan(""), 0.0}), InvalidArgument);
}

TEST(GaitEvents, MatchTheContactScheduleOfTheReferenceGait) {
  // vertical foot forces of the shipped reference from Cassie's inverse dynamics (the stance
  // flags say where the ground may push; q-dd by central differences over the periodic cycle)
  const gait::ReferenceTrajectory traj = gait::ReferenceTrajectory::load("config/gait/walk.traj");
  model::LoadedModel lm = model::loadMjcf("urdf/cassie.xml");
  const mjModel* m = lm.model.get();
  const model::CassieIndex ix = model::CassieIndex::resolve(m, false);
  model::MjDataPtr d = model::makeData(m);
  const int n = traj.size();
  std::vector<std::array<double, 2>> cycle(n);
  for (int i = 0; i < n; ++i) {
    const gait::ReferenceSample& s = traj.samples[i];
    const Eigen::VectorXd qacc =
        (traj.samples[(i + 1) % n].qvel - traj.samples[(i + n - 1) % n].qvel) / (2 * traj.control_dt);
    std::copy(s.qpos.data(), s.qpos.data() + s.qpos.size(), d->qpos);
    std::copy(s.qvel.data(), s.qvel.data() + s.qvel.size(), d->qvel);
    const model::InverseDynamicsResult id = model::cassieInverseDynamics(m, d.get(), ix, qacc, s.stance, true);
    cycle[i] = {id.foot_force[0].z(), id.foot_force[1].z()};
  }
  // three cycles, so that every transition (including the one across the cycle's end) is seen
  std::vector<std::array<double, 2>> forces;
  std::vector<std::array<bool, 2>> stance;
  for (int c = 0; c < 3; ++c) {
    for (int i = 0; i < n; ++i) {
      forces.push_back(cycle[i]);
      stance.push_back(traj.samples[i].stance);
    }
  }
  std::vector<GaitEvent> expected;
  for (std::size_t i = 1; i < stance.size(); ++i) {
    for (int l = 0; l < 2; ++l) {
      if (stance[i][l] != stance[i - 1][l]) {
        expected.push_back(
            {static_cast<std::int64_t>(i), l, stance[i][l] ? GaitEventType::kTouchdown : GaitEventType::kLiftoff});
      }
    }
  }
  const std::vector<GaitEvent> got = detectGaitEvents(forces);
  ASSERT_GE(expected.size(), 10u);  // two touchdowns and two lift-offs per cycle
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(got[k].leg, expected[k].leg) << k;
    EXPECT_EQ(got[k].type, expected[k].type) << k;
    // the ground force appears and vanishes with the stance flag, so the events fall on the
    // very samples where the schedule changes
    EXPECT_EQ(got[k].sample, expected[k].sample) << k << " " << toString(got[k].type);
  }
}

// ------------------------------------------------------------------ quadrature

TEST(Quadrature, GaussLegendreKnownNodesAndWeights) {
  std::vector<double> x, w;
  gaussLegendre(1, &x, &w);
  EXPECT_EQ(x[0], 0.0);
  EXPECT_NEAR(w[0], 2.0, 1e-15);
  gaussLegendre(2, &x, &w);
  EXPECT_NEAR(x[0], -1.0 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(x[1], 1.0 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(w[0], 1.0, 1e-15);
  EXPECT_NEAR(w[1], 1.0, 1e-15);
  gaussLegendre(3, &x, &w);
  EXPECT_NEAR(x[0], -std::sqrt(0.6), 1e-15);
  EXPECT_EQ(x[1], 0.0);
  EXPECT_NEAR(x[2], std::sqrt(0.6), 1e-15);
  EXPECT_NEAR(w[0], 5.0 / 9.0, 1e-15);
  EXPECT_NEAR(w[1], 8.0 / 9.0, 1e-15);
  gaussLegendre(5, &x, &w);  // the textbook 5-point rule
  EXPECT_NEAR(x[4], std::sqrt(5.0 + 2.0 * std::sqrt(10.0 / 7.0)) / 3.0, 1e-15);
  EXPECT_NEAR(x[3], std::sqrt(5.0 - 2.0 * std::sqrt(10.0 / 7.0)) / 3.0, 1e-15);
  EXPECT_NEAR(w[2], 128.0 / 225.0, 1e-15);
  EXPECT_NEAR(w[3], (322.0 + 13.0 * std::sqrt(70.0)) / 900.0, 1e-15);
  EXPECT_NEAR(w[4], (322.0 - 13.0 * std::sqrt(70.0)) / 900.0, 1e-15);
  EXPECT_THROW(gaussLegendre(0, &x, &w), InvalidArgument);
}

TEST(Quadrature, GaussLegendreIntegratesPolynomialsOfDegree2nMinus1) {
  for (int n : {1, 2, 3, 4, 7, 10, 20, 50, 64}) {
    std::vector<double> x, w;
    gaussLegendre(n, &x, &w);
    double sum = 0.0;
    for (int k = 0; k < n; ++k) {
      sum += w[k];
      if (k > 0) {
        EXPECT_LT(x[k - 1], x[k]) << n;
      }
      EXPECT_NEAR(x[k], -x[n - 1 - k], 1e-15) << n;
    }
    EXPECT_NEAR(sum, 2.0, 1e-13) << n;
    for (int p = 0; p <= 2 * n - 1; ++p) {
      double q = 0.0;
      for (int k = 0; k < n; ++k) q += w[k] * std::pow(x[k], p);
      const double exact = p % 2 ? 0.0 : 2.0 / (p + 1);
      EXPECT_NEAR(q, exact, 1e-13) << "n " << n << ", degree " << p;
    }
    // and not degree 2n: x^(2n) is where the rule first errs
    double q = 0.0;
    for (int k = 0; k < n; ++k) q += w[k] * std::pow(x[k], 2 * n);
    if (n <= 10) {
      EXPECT_GT(std::abs(q - 2.0 / (2 * n + 1)), 1e-6) << n;
    }
  }
}

TEST(Quadrature, RulesOnTheUnitInterval) {
  for (IgMethod m : {IgMethod::kGaussLegendre, IgMethod::kRiemannLeft, IgMethod::kRiemannRight,
                     IgMethod::kRiemannMiddle, IgMethod::kRiemannTrapezoid}) {
    const QuadratureRule r = quadratureRule(m, 50);
    ASSERT_EQ(r.alphas.size(), 50u);
    double sum = 0.0;
    for (std::size_t k = 0; k < r.alphas.size(); ++k) {
      sum += r.weights[k];
      EXPECT_GE(r.alphas[k], 0.0);
      EXPECT_LE(r.alphas[k], 1.0);
    }
    EXPECT_NEAR(sum, 1.0, 1e-14) << toString(m);
    EXPECT_EQ(parseIgMethod(toString(m)), m);
  }
  EXPECT_EQ(quadratureRule(IgMethod::kRiemannLeft, 4).alphas, (std::vector<double>{0, 0.25, 0.5, 0.75}));
  EXPECT_EQ(quadratureRule(IgMethod::kRiemannRight, 4).alphas, (std::vector<double>{0.25, 0.5, 0.75, 1}));
  EXPECT_EQ(quadratureRule(IgMethod::kRiemannTrapezoid, 3).weights, (std::vector<double>{0.25, 0.5, 0.25}));
  EXPECT_THROW(quadratureRule(IgMethod::kRiemannTrapezoid, 1), InvalidArgument);
  EXPECT_THROW(parseIgMethod("simpson"), ConfigError);
}

// ------------------------------------------------------------------ Integrated Gradients

TEST(IntegratedGradients, LinearFunctionIsExactInDoublePrecision) {
  torch::manual_seed(3);
  const int d = 7, b = 5;
  const torch::Tensor w = torch::randn({d}, torch::kFloat64);
  const torch::Tensor x = torch::randn({b, d}, torch::kFloat64) * 3.0;
  const torch::Tensor x0 = torch::randn({b, d}, torch::kFloat64);
  const DifferentiableFunction f = [&](const torch::Tensor& in) { return in.matmul(w) + 1.5; };
  for (IgMethod m : {IgMethod::kGaussLegendre, IgMethod::kRiemannLeft, IgMethod::kRiemannRight,
                     IgMethod::kRiemannMiddle, IgMethod::kRiemannTrapezoid}) {
    IgConfig c;
    c.method = m;
    const TensorAttributions a = integratedGradients(f, x, x0, c);
    const torch::Tensor exact = (x - x0) * w;
    const double rel = ((a.attributions - exact).abs().max() / exact.abs().max()).item<double>();
    EXPECT_LE(rel, 1e-9) << toString(m);
    EXPECT_LE(a.delta.abs().max().item<double>(), 1e-9 * exact.abs().sum().item<double>()) << toString(m);
  }
  // zero baseline by default
  const TensorAttributions z = integratedGradients(f, x, torch::Tensor());
  EXPECT_LE(((z.attributions - x * w).abs().max() / (x * w).abs().max()).item<double>(), 1e-9);
  EXPECT_NEAR(z.baseline_output[0].item<double>(), 1.5, 1e-15);
}

TEST(IntegratedGradients, QuadraticShowsEachRulesError) {
  // F = sum x_i^2 from a zero baseline: IG_i = x_i^2 exactly; the integrand 2 a x_i^2 is linear
  // in a, so Gauss-Legendre, midpoint and trapezoid are exact and left / right Riemann sums are
  // off by -1/n and +1/n
  const torch::Tensor x = torch::tensor({{0.5, -2.0, 3.0}}, torch::kFloat64);
  const DifferentiableFunction f = [](const torch::Tensor& in) { return in.pow(2).sum(1); };
  const int n = 10;
  auto ig = [&](IgMethod m) {
    IgConfig c;
    c.method = m;
    c.steps = n;
    return integratedGradients(f, x, torch::Tensor(), c).attributions;
  };
  const torch::Tensor exact = x.pow(2);
  EXPECT_TRUE(torch::allclose(ig(IgMethod::kGaussLegendre), exact, 1e-13, 1e-13));
  EXPECT_TRUE(torch::allclose(ig(IgMethod::kRiemannMiddle), exact, 1e-13, 1e-13));
  EXPECT_TRUE(torch::allclose(ig(IgMethod::kRiemannTrapezoid), exact, 1e-13, 1e-13));
  EXPECT_TRUE(torch::allclose(ig(IgMethod::kRiemannLeft), exact * (1.0 - 1.0 / n), 1e-13, 1e-13));
  EXPECT_TRUE(torch::allclose(ig(IgMethod::kRiemannRight), exact * (1.0 + 1.0 / n), 1e-13, 1e-13));
}

TEST(IntegratedGradients, CompletenessOnQmixWithFiftyGaussLegendreSteps) {
  // a random QMIX over the full locomotion layout, on inputs spread like standardised features
  ValueDecompositionConfig vc;
  vc.seed = 11;
  const ValueDecomposition model(features().groups(), vc);
  const int n = 32;
  const std::vector<double> x = randomRows(n, model.inputDim(), 1.5, 5);
  const Attributions a = integratedGradients(model, x);
  ASSERT_EQ(a.samples, n);
  ASSERT_EQ(a.dim, 45);
  ASSERT_EQ(a.groups, 12);
  const std::vector<double> direct = model.evaluate(x);
  for (int i = 0; i < n; ++i) {
    const double change = a.output[i] - a.baseline_output[i];
    EXPECT_NEAR(a.output[i], direct[i], 1e-5);
    EXPECT_LE(std::abs(a.delta[i]), 0.01 * std::abs(change) + 1e-6) << "sample " << i << ", change " << change;
    // group sums add up to the dimension sums
    double dims = 0.0, groups = 0.0;
    for (int j = 0; j < a.dim; ++j) dims += a.feature(i, j);
    for (int g = 0; g < a.groups; ++g) groups += a.groupValue(i, g);
    EXPECT_NEAR(dims, groups, 1e-5);
  }
  // the abs() mixing weights of Rashid et al. make the integrand jump where a hypernetwork output
  // changes sign on the path: completeness still holds for the typical sample, less tightly
  vc.mixing_weights = "abs";
  const ValueDecomposition abs_model(features().groups(), vc);
  const Attributions b = integratedGradients(abs_model, x);
  std::vector<double> rel;
  for (int i = 0; i < n; ++i) rel.push_back(std::abs(b.delta[i]) / std::abs(b.output[i] - b.baseline_output[i]));
  std::sort(rel.begin(), rel.end());
  EXPECT_LE(rel[n / 2], 0.01);
  // a baseline equal to the input attributes nothing
  IgConfig same;
  same.baseline.assign(x.begin(), x.begin() + model.inputDim());
  const Attributions none = integratedGradients(model, std::vector<double>(same.baseline), same);
  for (double v : none.features) EXPECT_EQ(v, 0.0);
}

// ------------------------------------------------------------------ value decomposition

TEST(ValueDecomposition, QmixMixerIsMonotonicInEveryUtility) {
  ValueDecompositionConfig vc;
  vc.seed = 2;
  const std::vector<FeatureGroup> groups = makeGroups({3, 1, 2, 4});
  const ValueDecomposition model(groups, vc);
  const int n = 64, g = model.numGroups();
  const std::vector<double> x = randomRows(n, model.inputDim(), 2.0, 8);
  std::vector<double> u = randomRows(n, g, 3.0, 9);
  std::vector<double> grad;
  const std::vector<double> y0 = model.mix(u, x, &grad);
  for (double v : grad) EXPECT_GE(v, 0.0);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> step(0.0, 2.0);
  for (int k = 0; k < g; ++k) {
    std::vector<double> up = u;
    for (int i = 0; i < n; ++i) up[i * g + k] += step(rng);
    const std::vector<double> y1 = model.mix(up, x);
    for (int i = 0; i < n; ++i) EXPECT_GE(y1[i], y0[i] - 1e-5) << "group " << k << ", sample " << i;
  }
  // the decomposition's own utilities reproduce the output, with non-negative weights
  const Decomposition dec = model.decompose(x);
  const std::vector<double> out = model.evaluate(x);
  const std::vector<double> again = model.mix(dec.utilities, x);
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(dec.output[i], out[i], 1e-5);
    EXPECT_NEAR(again[i], out[i], 1e-5);
  }
  for (double v : dec.mixer_weights) EXPECT_GE(v, 0.0);

  // the same with Rashid et al.'s abs() weights
  vc.mixing_weights = "abs";
  const ValueDecomposition abs_model(groups, vc);
  std::vector<double> abs_grad;
  abs_model.mix(u, x, &abs_grad);
  for (double v : abs_grad) EXPECT_GE(v, 0.0);
  vc.mixing_weights = "softplus";

  // VDN: every mixing weight is exactly one
  vc.mixer = MixerType::kVdn;
  const ValueDecomposition vdn(groups, vc);
  for (double v : vdn.decompose(x).mixer_weights) EXPECT_NEAR(v, 1.0, 1e-6);
}

TEST(ValueDecomposition, VdnRecoversAnAdditiveFunctionAndIgRanksItsDominantGroupFirst) {
  // r = 2 sin(x0) + 1.5 x1 (dominant) + 0.5 x2^2 + 0.25 tanh(x3 - x4 + x5)
  const std::vector<FeatureGroup> groups = makeGroups({2, 1, 3});
  const int n = 3000, d = 6;
  const std::vector<double> x = randomRows(n, d, 1.0, 21);
  std::vector<double> y(n);
  for (int i = 0; i < n; ++i) {
    const double* r = &x[i * d];
    y[i] = 2.0 * std::sin(r[0]) + 1.5 * r[1] + 0.5 * r[2] * r[2] + 0.25 * std::tanh(r[3] - r[4] + r[5]);
  }
  ValueDecompositionConfig vc;
  vc.mixer = MixerType::kVdn;
  vc.utility_hidden = {32, 32};
  vc.seed = 1;
  ValueDecomposition model(groups, vc);
  FitConfig fc;
  fc.batch = 64;
  fc.epochs = 100;
  fc.seed = 1;
  const FitReport r = model.fit(x, y, fc);
  EXPECT_GE(r.holdout.r2, 0.99) << "held-out RMSE " << r.holdout.rmse << " after " << r.seconds << " s";
  EXPECT_EQ(r.holdout_samples, 600);
  EXPECT_EQ(r.train_samples, 2400);

  // attribute a fresh sequence: the dominant group carries the largest mean |IG|
  const std::vector<double> xt = randomRows(200, d, 1.0, 22);
  const Attributions a = integratedGradients(model, xt);
  const std::vector<RankedFeature> rank = rankGroups(a, model.groups());
  EXPECT_EQ(rank[0].name, "g0");
  EXPECT_GT(rank[0].mean_abs, rank[1].mean_abs);
  EXPECT_EQ(rank.back().name, "g2");
  for (int i = 0; i < a.samples; ++i) {
    EXPECT_LE(std::abs(a.delta[i]), 0.01 * std::abs(a.output[i] - a.baseline_output[i]) + 1e-4);
  }
  // the same data fitted with the QMIX mixer also fits well
  vc.mixer = MixerType::kQmix;
  ValueDecomposition qmix(groups, vc);
  fc.epochs = 30;
  EXPECT_GE(qmix.fit(x, y, fc).holdout.r2, 0.97);
  // and its attributions are complete to 1% with 50 Gauss-Legendre steps, from the zero baseline
  // and from the average reading
  double mean = 0.0, spread = 0.0;  // the reward's standard deviation
  for (double v : y) mean += v / n;
  for (double v : y) spread += (v - mean) * (v - mean) / n;
  spread = std::sqrt(spread);
  for (const std::vector<double>& baseline : {std::vector<double>{}, qmix.featureMean()}) {
    IgConfig c;
    c.baseline = baseline;
    const Attributions q = integratedGradients(qmix, xt, c);
    for (int i = 0; i < q.samples; ++i) {
      const double change = std::abs(q.output[i] - q.baseline_output[i]);
      // 1% of the change; a sample whose output barely changes (here down to 0.5% of the reward's
      // spread) is held to 1e-4 of that spread instead, as 1% of almost nothing is below the
      // quadrature's resolution
      EXPECT_LE(std::abs(q.delta[i]), 0.01 * change + 1e-4 * spread) << "sample " << i << ", change " << change;
    }
  }
}

TEST(ValueDecomposition, SaveLoadRoundTripAndClearErrors) {
  const std::vector<FeatureGroup> groups = makeGroups({2, 3});
  ValueDecompositionConfig vc;
  vc.seed = 5;
  ValueDecomposition model(groups, vc);
  const std::vector<double> x = randomRows(100, 5, 1.0, 1);
  std::vector<double> y(100);
  for (int i = 0; i < 100; ++i) y[i] = x[i * 5] - x[i * 5 + 3];
  FitConfig fc;
  fc.epochs = 2;
  model.fit(x, y, fc);
  const std::string path = tempPath("cassie_irl_vd_model.pt");
  model.save(path);
  EXPECT_FALSE(std::ifstream(path + ".tmp").good());  // written whole, then renamed

  ValueDecomposition other(groups, [] {
    ValueDecompositionConfig c;
    c.seed = 99;
    return c;
  }());
  other.load(path);
  EXPECT_EQ(other.evaluate(x), model.evaluate(x));
  const ValueDecomposition restored = ValueDecomposition::fromFile(path);
  EXPECT_EQ(restored.evaluate(x), model.evaluate(x));
  EXPECT_EQ(restored.groups()[1].name, "g1");
  EXPECT_EQ(restored.featureMean(), model.featureMean());

  // another feature layout: the message names both
  ValueDecomposition wrong_layout(makeGroups({2, 4}), vc);
  try {
    wrong_layout.load(path);
    FAIL() << "loaded a model of another input size";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("5 inputs"), std::string::npos) << what;
    EXPECT_NE(what.find("6 inputs"), std::string::npos) << what;
  }
  // another network shape
  ValueDecompositionConfig wider = vc;
  wider.utility_hidden = {16};
  ValueDecomposition wrong_shape(groups, wider);
  EXPECT_THROW(wrong_shape.load(path), ConfigError);
  ValueDecompositionConfig relu = vc;
  relu.hypernet_activation = "relu";
  ValueDecomposition wrong_activation(groups, relu);
  EXPECT_THROW(wrong_activation.load(path), ConfigError);
  ValueDecompositionConfig abs_weights = vc;
  abs_weights.mixing_weights = "abs";
  ValueDecomposition wrong_weights(groups, abs_weights);
  EXPECT_THROW(wrong_weights.load(path), ConfigError);
  // corrupt, truncated and missing files
  const std::string bad = tempPath("cassie_irl_vd_corrupt.pt");
  std::ofstream(bad) << "not a model";
  EXPECT_THROW(model.load(bad), ConfigError);
  {
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(bad, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  EXPECT_THROW(model.load(bad), ConfigError);
  EXPECT_THROW(ValueDecomposition::fromFile("/nonexistent/model.pt"), ConfigError);
  EXPECT_THROW(model.save("/nonexistent/dir/model.pt"), ConfigError);
  std::remove(path.c_str());
  std::remove(bad.c_str());
}

TEST(ValueDecomposition, BadInputGivesClearErrors) {
  const std::vector<FeatureGroup> groups = makeGroups({2, 3});
  ValueDecomposition model(groups);
  try {
    model.evaluate(std::vector<double>(7, 0.0));
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("5 inputs"), std::string::npos) << e.what();
  }
  EXPECT_THROW(model.evaluateOne(std::vector<double>(4, 0.0)), InvalidArgument);
  EXPECT_THROW(model.fit(std::vector<double>(50, 0.0), std::vector<double>(9, 0.0)), InvalidArgument);
  EXPECT_THROW(model.fit(std::vector<double>(25, 0.0), std::vector<double>(5, 0.0)), InvalidArgument);  // < 10
  std::vector<double> nan_x(50, 0.0);
  nan_x[7] = std::nan("");
  EXPECT_THROW(model.fit(nan_x, std::vector<double>(10, 0.0)), InvalidArgument);
  IgConfig c;
  c.baseline = {0.0, 0.0};
  EXPECT_THROW(integratedGradients(model, std::vector<double>(5, 0.0), c), InvalidArgument);
  EXPECT_THROW(integratedGradients(model, std::vector<double>(6, 0.0)), InvalidArgument);
  c = {};
  c.steps = 0;
  EXPECT_THROW(integratedGradients(model, std::vector<double>(5, 0.0), c), ConfigError);
  // layouts that do not tile the feature vector, bad configs
  std::vector<FeatureGroup> gap = groups;
  gap[1].offset = 3;
  EXPECT_THROW(ValueDecomposition{gap}, ConfigError);
  EXPECT_THROW(ValueDecomposition{std::vector<FeatureGroup>{}}, ConfigError);
  ValueDecompositionConfig vc;
  vc.utility_activation = "gelu";
  EXPECT_THROW(ValueDecomposition(groups, vc), ConfigError);
  EXPECT_THROW(parseMixerType("sum"), ConfigError);
  EXPECT_EQ(parseMixerType("vdn"), MixerType::kVdn);
}
