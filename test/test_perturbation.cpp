// Perturbations of the simulated robot and its sensing (sim/perturbation.h) and domain
// randomisation (env/imitation.h): each parameter does what it says, the nominal one leaves the
// dynamics bit-identical, the draws are seeded and within their ranges, and bad values are
// refused by name.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <cmath>
#include <fstream>
#include <numeric>
#include <set>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/env/robustness.h"
#include "cassie_irl/env/rollout.h"
#include "cassie_irl/hw/sim_robot.h"
#include "cassie_irl/sim/cassie_sim.h"

using namespace cassie_irl;
using namespace cassie_irl::sim;

namespace {

SimConfig simConfig() { return loadSimConfig("config/sim.yaml"); }

double totalMass(const mjModel* m) { return std::accumulate(m->body_mass + 1, m->body_mass + m->nbody, 0.0); }

// the body's inertia tensor about its centre of mass, body frame
Eigen::Matrix3d inertiaTensor(const mjModel* m, int b) {
  mjtNum r[9];
  mju_quat2Mat(r, m->body_iquat + 4 * b);
  const Eigen::Matrix3d rot = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r);
  return rot * Eigen::Vector3d(m->body_inertia + 3 * b).asDiagonal() * rot.transpose();
}

// released from standing with the standing target held; the pelvis positions of n control steps
std::vector<double> standingRun(CassieSim& s, int n) {
  s.reset();
  s.releaseGantry();
  std::vector<double> out;
  for (int i = 0; i < n; ++i) {
    s.stepControl();
    for (int k = 0; k < s.model()->nq; ++k) out.push_back(s.data()->qpos[k]);
  }
  return out;
}

}  // namespace

TEST(Perturbation, UnknownNamesAndOutOfRangeValuesAreRefusedByName) {
  Perturbation p;
  try {
    setPerturbationParameter(p, "payload_mas", 5.0, "test");
    FAIL() << "an unknown name was accepted";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("did you mean 'payload_mass'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("motor_delay"), std::string::npos) << "the valid names are listed: " << msg;
  }
  try {
    setPerturbationParameter(p, "friction", -1.0, "sweep 'friction', level 0");
    FAIL() << "a negative friction was accepted";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("sweep 'friction', level 0"), std::string::npos) << msg;
    EXPECT_NE(msg.find("valid range"), std::string::npos) << msg;
  }
  EXPECT_THROW(setPerturbationParameter(p, "mass_scale", std::nan(""), "test"), ConfigError);
  setPerturbationParameter(p, "payload_mass", 5.0, "test");
  EXPECT_EQ(p.payload_mass, 5.0);
  EXPECT_EQ(describePerturbation(p), "payload_mass 5 kg");
  EXPECT_EQ(describePerturbation(Perturbation{}), "nominal");
}

TEST(Perturbation, TheSimConfigReadsAPerturbationSection) {
  const std::string path = ::testing::TempDir() + "/perturbed_sim.yaml";
  std::ofstream("" + path) << "perturbation:\n  payload_mass: 5\n  motor_delay: 10\n";
  const SimConfig c = loadSimConfig(path);
  EXPECT_EQ(c.perturbation.payload_mass, 5.0);
  EXPECT_EQ(c.perturbation.motor_delay, 10.0);
  std::ofstream("" + path) << "perturbation:\n  motor_dealy: 10\n";
  try {
    loadSimConfig(path);
    FAIL() << "a misspelt parameter was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("motor_delay"), std::string::npos) << e.what();
  }
}

TEST(Perturbation, TheNominalPerturbationRestoresTheModelBitForBit) {
  CassieSim fresh(simConfig());
  CassieSim restored(simConfig());
  Perturbation p;
  p.mass_scale = 1.3;
  p.payload_mass = 5.0;
  p.payload_z = 0.1;
  p.friction = 0.5;
  p.spring_stiffness = 0.5;
  p.motor_strength = 0.8;
  p.motor_delay = 10.0;
  p.pd_gain_scale = 1.2;
  restored.setPerturbation(p);
  standingRun(restored, 5);
  restored.setPerturbation(Perturbation{});
  const std::vector<double> a = standingRun(fresh, 100), b = standingRun(restored, 100);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "qpos entry " << i;
}

TEST(Perturbation, MassScaleAndPayloadChangeTheMassAndInertiaAsStated) {
  CassieSim s(simConfig());
  const mjModel* m = s.model();
  const int pelvis = s.index().pelvis_body;
  const double m0 = totalMass(m), pelvis_mass = m->body_mass[pelvis];
  const Eigen::Vector3d c0(m->body_ipos + 3 * pelvis);
  const Eigen::Matrix3d i0 = inertiaTensor(m, pelvis);
  const double leg_inertia = m->body_inertia[3 * s.index().foot_body[0]];

  Perturbation p;
  p.mass_scale = 1.15;
  s.setPerturbation(p);
  EXPECT_NEAR(totalMass(m), 1.15 * m0, 1e-9 * m0);
  EXPECT_NEAR(m->body_subtreemass[pelvis], 1.15 * m0, 1e-9 * m0) << "the derived masses are recomputed";
  EXPECT_NEAR(m->body_inertia[3 * s.index().foot_body[0]], 1.15 * leg_inertia, 1e-12);

  p = Perturbation{};
  p.payload_mass = 5.0;
  p.payload_x = 0.05;
  p.payload_z = 0.2;
  s.setPerturbation(p);
  EXPECT_NEAR(totalMass(m), m0 + 5.0, 1e-9);
  const Eigen::Vector3d at(0.05, 0.0, 0.2);
  const Eigen::Vector3d c = (pelvis_mass * c0 + 5.0 * at) / (pelvis_mass + 5.0);
  EXPECT_NEAR((Eigen::Vector3d(m->body_ipos + 3 * pelvis) - c).norm(), 0.0, 1e-12);
  // the combined tensor, by the parallel-axis theorem
  auto shift = [](double mass, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  const Eigen::Matrix3d expect = i0 + shift(pelvis_mass, c0 - c) + shift(5.0, at - c);
  EXPECT_NEAR((inertiaTensor(m, pelvis) - expect).norm(), 0.0, 1e-9 * expect.norm());

  s.setPerturbation(Perturbation{});
  EXPECT_EQ(totalMass(m), m0);
}

TEST(Perturbation, FrictionReachesTheContacts) {
  CassieSim s(simConfig());
  Perturbation p;
  p.friction = 0.5;
  s.setPerturbation(p);
  s.reset();
  s.releaseGantry();
  s.stepControl();
  ASSERT_GT(s.data()->ncon, 0) << "the feet touch the ground";
  for (int i = 0; i < s.data()->ncon; ++i) EXPECT_EQ(s.data()->contact[i].friction[0], 0.5) << "contact " << i;
}

TEST(Perturbation, SpringStiffnessScalesTheSpringJoints) {
  CassieSim s(simConfig());
  const mjModel* m = s.model();
  std::vector<double> k0(m->jnt_stiffness, m->jnt_stiffness + m->njnt);
  ASSERT_GT(*std::max_element(k0.begin(), k0.end()), 0.0);
  Perturbation p;
  p.spring_stiffness = 0.7;
  s.setPerturbation(p);
  for (int j = 0; j < m->njnt; ++j) EXPECT_NEAR(m->jnt_stiffness[j], 0.7 * k0[j], 1e-9) << "joint " << j;
}

TEST(Perturbation, MotorDelayOfKStepsDelaysTheDeliveredTorqueByKSteps) {
  for (int k : {0, 6, 20}) {
    MotorModel motors;
    motors.setPerturbation(1.0, 1.0, k);
    EXPECT_EQ(motors.delaySteps(), k);
    MotorCommand t;
    t.tau_ff.fill(1.0);
    MotorArray q{}, qd{}, ctrl{};
    for (int step = 0; step <= k + 2; ++step) {
      motors.update(t, q.data(), qd.data(), ctrl.data());
      EXPECT_EQ(motors.deliveredTorque()[0] != 0.0, step >= k) << "delay " << k << ", update " << step;
    }
  }
  // through the simulation: 10 ms of delay is 20 physics steps of 0.5 ms
  CassieSim s(simConfig());
  Perturbation p;
  p.motor_delay = 10.0;
  s.setPerturbation(p);
  s.reset();
  MotorCommand t;
  t.tau_ff.fill(1.0);
  s.setTarget(t);
  int first = -1;
  for (int step = 0; step < 40 && first < 0; ++step) {
    s.stepPhysics(1);
    if (s.sensors().motor_torque[0] != 0.0) first = step;
  }
  EXPECT_EQ(first, 20);
}

TEST(Perturbation, MotorStrengthScalesTheTorqueLimitAndGainScaleThePdTorque) {
  MotorModelConfig cfg;
  cfg.delay_steps = 0;
  cfg.speed_limit = false;
  MotorModel motors(cfg);
  motors.setPerturbation(0.85, 1.0, 0);
  MotorCommand t;
  t.tau_ff.fill(1e4);  // saturates
  MotorArray q{}, qd{}, ctrl{};
  motors.update(t, q.data(), qd.data(), ctrl.data());
  for (std::size_t k = 0; k < model::kNumMotors; ++k) {
    EXPECT_NEAR(ctrl[k], 0.85 * model::motorSpec(k).motor_torque_limit, 1e-12) << "motor " << k;
  }
  motors.setPerturbation(1.0, 1.2, 0);
  MotorCommand pd;
  pd.q.fill(0.01);
  pd.kp.fill(100.0);  // 1 N m joint side, well inside the limits
  motors.update(pd, q.data(), qd.data(), ctrl.data());
  EXPECT_NEAR(motors.deliveredTorque()[0], 1.2, 1e-12);
}

TEST(Perturbation, ObservationDelayShowsTheStateOfThatLongAgo) {
  for (double delay_ms : {10.0, 40.0}) {
    CassieSim delayed(simConfig()), truth(simConfig());
    Perturbation p;
    p.observation_delay = delay_ms;
    delayed.setPerturbation(p);
    delayed.reset();
    truth.reset();
    delayed.releaseGantry();
    truth.releaseGantry();
    const int d = static_cast<int>(std::lround(delay_ms / 0.5)), period = delayed.config().control_steps;
    // the delayed sim's observation after period k is the truth after k * period - d physics steps
    std::vector<std::vector<double>> truth_q = {
        std::vector<double>(truth.sensors().q.begin(), truth.sensors().q.end())};
    for (int step = 0; step < 6 * period; ++step) {
      truth.stepPhysics(1);
      truth_q.emplace_back(truth.sensors().q.begin(), truth.sensors().q.end());
    }
    for (int k = 1; k <= 6; ++k) {
      delayed.stepControl();
      const int at = std::max(0, k * period - d);
      EXPECT_NEAR(delayed.observed().time, at * 0.0005, 1e-9) << delay_ms << " ms, period " << k;
      for (std::size_t j = 0; j < model::kNumJoints; ++j) {
        // to rounding: the delayed sim reads its sensors inside the period, which leaves the dynamics
        // unchanged to ~1e-15 (not bit for bit), far below one physics step of motion
        ASSERT_NEAR(delayed.observed().q[j], truth_q[at][j], 1e-9)
            << delay_ms << " ms, period " << k << ", joint " << j;
        ASSERT_NEAR(delayed.sensors().q[j], truth_q[k * period][j], 1e-9) << "sensors() stays the truth";
      }
    }
  }
}

TEST(Perturbation, SensorBiasAndNoiseReachOnlyTheObservation) {
  CassieSim s(simConfig());
  Perturbation p;
  p.encoder_bias = 0.02;
  p.imu_bias = 0.05;
  p.velocity_bias = 0.1;
  s.setPerturbation(p, 3);
  s.reset();
  s.releaseGantry();
  s.stepControl();
  const SensorSnapshot &seen = s.observed(), &real = s.sensors();
  for (std::size_t j = 0; j < model::kNumJoints; ++j) EXPECT_NEAR(std::abs(seen.q[j] - real.q[j]), 0.02, 1e-12);
  double dot = 0.0;
  for (int i = 0; i < 4; ++i) dot += seen.pelvis_orientation[i] * real.pelvis_orientation[i];
  EXPECT_NEAR(2.0 * std::acos(std::min(1.0, std::abs(dot))), 0.05, 1e-6) << "the tilt is the bias";
  EXPECT_NEAR(std::hypot(seen.pelvis_linear_velocity[0] - real.pelvis_linear_velocity[0],
                         seen.pelvis_linear_velocity[1] - real.pelvis_linear_velocity[1]),
              0.1, 1e-12);

  p = Perturbation{};
  p.encoder_noise = 0.01;
  p.gyro_noise = 0.05;
  s.setPerturbation(p, 4);
  s.reset();
  double sq = 0.0, sq_gyro = 0.0;
  int n = 0;
  for (int i = 0; i < 200; ++i) {
    s.stepControl();
    for (std::size_t j = 0; j < model::kNumJoints; ++j) sq += std::pow(s.observed().q[j] - s.sensors().q[j], 2);
    for (int a = 0; a < 3; ++a) {
      sq_gyro += std::pow(s.observed().pelvis_angular_velocity[a] - s.sensors().pelvis_angular_velocity[a], 2);
    }
    ++n;
  }
  EXPECT_NEAR(std::sqrt(sq / (n * model::kNumJoints)), 0.01, 0.001);
  EXPECT_NEAR(std::sqrt(sq_gyro / (n * 3)), 0.05, 0.005);
}

TEST(Perturbation, APushChangesTheMomentumByItsImpulse) {
  // in the air (released from 0.3 m above standing): no contact shares the push
  SimConfig c = simConfig();
  c.gantry_lift = 0.3;
  CassieSim pushed(c), free(c);
  const double mass = totalMass(pushed.model());
  for (CassieSim* s : {&pushed, &free}) {
    s->reset();
    s->releaseGantry();
  }
  pushed.push({0.0, 30.0, 0.0}, 0.1);  // 3 N s to the left
  pushed.stepPhysics(240);
  free.stepPhysics(240);
  EXPECT_FALSE(pushed.pushing());
  EXPECT_NEAR(pushed.sensors().com_velocity[1] - free.sensors().com_velocity[1], 3.0 / mass, 0.02 * 3.0 / mass);
  EXPECT_NEAR(pushed.sensors().com_velocity[0] - free.sensors().com_velocity[0], 0.0, 0.01 * 3.0 / mass);
}

TEST(DomainRandomisation, DrawsAreSeededWithinTheirRangesAndLeaveTheEpisodesStarts) {
  env::ImitationEnvConfig c = env::loadImitationEnvConfig("config/imitation.yaml");
  c.randomisation.ranges = {
      {"mass_scale", 0.85, 1.15}, {"motor_delay", 3.0, 10.0}, {"friction", 0.5, 1.2}, {"push_impulse", 0.0, 3.0}};
  env::ImitationEnvConfig plain = env::loadImitationEnvConfig("config/imitation.yaml");
  env::ImitationEnv a(c), b(c), nominal(plain);
  c.seed = 1;
  env::ImitationEnv other(c);
  std::vector<double> obs(env::kObsDim);
  std::set<double> masses;
  bool differs = false;
  for (int e = 0; e < 20; ++e) {
    a.reset(obs.data());
    b.reset(obs.data());
    other.reset(obs.data());
    nominal.reset(obs.data());
    const Perturbation &pa = a.sim().perturbation(), &pb = b.sim().perturbation();
    EXPECT_EQ(pa.mass_scale, pb.mass_scale) << "the same seed draws the same";
    EXPECT_EQ(pa.motor_delay, pb.motor_delay);
    differs |= other.sim().perturbation().mass_scale != pa.mass_scale;
    EXPECT_GE(pa.mass_scale, 0.85);
    EXPECT_LE(pa.mass_scale, 1.15);
    EXPECT_GE(pa.motor_delay, 3.0);
    EXPECT_LE(pa.motor_delay, 10.0);
    EXPECT_GE(pa.friction, 0.5);
    EXPECT_LE(pa.friction, 1.2);
    EXPECT_GE(pa.push_impulse, 0.0);
    EXPECT_LE(pa.push_impulse, 3.0);
    EXPECT_EQ(pa.observation_delay, 0.0) << "a parameter without a range keeps the sim config's value";
    EXPECT_EQ(a.phase(), nominal.phase()) << "randomisation has its own stream";
    masses.insert(pa.mass_scale);
  }
  EXPECT_TRUE(differs) << "another seed draws otherwise";
  EXPECT_EQ(masses.size(), 20u) << "a fresh draw every episode";
}

TEST(DomainRandomisation, TheEnvConfigRefusesBadRangesByName) {
  const std::string path = ::testing::TempDir() + "/randomised_env.yaml";
  auto refused = [&](const std::string& section, const std::string& expect) {
    std::ofstream("" + path) << "sim_config: config/sim.yaml\nrandomisation:\n" << section;
    try {
      env::loadImitationEnvConfig(path);
      ADD_FAILURE() << "accepted: " << section;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
    }
  };
  refused("  mass_scal: [0.9, 1.1]\n", "mass_scale");
  refused("  mass_scale: [1.1, 0.9]\n", "lo <= hi");
  refused("  mass_scale: 1.1\n", "range [lo, hi]");
  refused("  friction: [0.0, 1.0]\n", "valid range");
  std::ofstream("" + path) << "sim_config: config/sim.yaml\nrandomisation:\n  payload_mass: [0, 5]\n";
  const env::ImitationEnvConfig c = env::loadImitationEnvConfig(path);
  ASSERT_EQ(c.randomisation.ranges.size(), 1u);
  EXPECT_EQ(c.randomisation.ranges[0].parameter, "payload_mass");
  EXPECT_EQ(c.randomisation.ranges[0].hi, 5.0);
}

TEST(DomainRandomisation, TheEnvPushesAtTheScheduledTimeAndPhase) {
  env::ImitationEnvConfig c = env::loadImitationEnvConfig("config/imitation.yaml");
  c.random_phase = false;
  c.min_reward = 0.0;
  c.sim.perturbation.push_impulse = 3.0;
  c.sim.perturbation.push_time = 0.3;
  c.sim.perturbation.push_phase = 0.5;
  env::ImitationEnv e(c);
  std::vector<double> obs(env::kObsDim);
  e.reset(obs.data());
  const env::Action zero{};
  const int n = e.reference().size();
  const double dt = c.sim.control_steps * e.sim().physicsTimestep();
  for (int k = 0; k < 3 * n && e.pushedAt() < 0; ++k) {
    if (e.step(zero, obs.data()).terminated) break;
  }
  ASSERT_GE(e.pushedAt(), 0) << "the push happened";
  EXPECT_GE(e.pushedAt() * dt, 0.3);
  EXPECT_EQ(e.phase(), static_cast<int>(0.5 * n)) << "at the phase asked for";
}

TEST(Robustness, TheShippedPlanLoadsAndBadPlansAreRefusedByName) {
  const env::RobustnessPlan plan = env::loadRobustnessPlan("config/robustness/sweep.yaml");
  EXPECT_GE(plan.sweeps.size(), 15u);
  std::set<std::string> parameters;
  for (const env::RobustnessSweep& s : plan.sweeps) parameters.insert(s.terrain.empty() ? s.parameter : "terrain");
  for (const char* p :
       {"mass_scale", "payload_mass", "friction", "motor_strength", "motor_delay", "observation_delay", "pd_gain_scale",
        "spring_stiffness", "encoder_noise", "encoder_bias", "imu_noise", "imu_bias", "push_impulse", "terrain"}) {
    EXPECT_TRUE(parameters.count(p)) << "the plan sweeps " << p;
  }
  const std::string path = ::testing::TempDir() + "/plan.yaml";
  auto refused = [&](const std::string& text, const std::string& expect) {
    std::ofstream("" + path) << text;
    try {
      env::loadRobustnessPlan(path);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
    }
  };
  refused("sweeps:\n  - {name: m, parameter: mass_scal, levels: [1]}\n", "mass_scale");
  refused("sweeps:\n  - {name: m, parameter: mass_scale, levels: [1, 9]}\n", "sweep 'm', level 1");
  refused("sweeps:\n  - {name: m, parameter: mass_scale, terrain: gravel, levels: [1]}\n", "exactly one of");
  refused("sweeps:\n  - {name: g, terrain: flat, levels: [0.1]}\n", "rough terrain");
  refused("sweeps:\n  - {name: g, terrain: gravel, levels: [0, 0.1]}\n", "height cap");
  refused("sweeps:\n  - {name: m, parameter: mass_scale, levels: [1]}\naim:\n  - {sweep: mas, lo: 1, hi: 1}\n",
          "not a sweep");
}

TEST(Robustness, TheEnvelopeIsTheFallFreeRangeAroundTheNominalLevel) {
  env::RobustnessSweep s;
  s.name = "mass";
  s.parameter = "mass_scale";
  s.levels = {0.7, 0.85, 1.0, 1.15, 1.3};
  auto results = [&](std::vector<int> falls) {
    std::vector<env::RobustnessResult> r;
    for (std::size_t i = 0; i < falls.size(); ++i) {
      env::RobustnessResult x;
      x.sweep = "mass";
      x.level = s.levels[i];
      x.episodes = 10;
      x.falls = falls[i];
      r.push_back(x);
    }
    return r;
  };
  auto e = env::robustnessEnvelope(s, results({3, 0, 0, 0, 1}), 3.0);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->lo, 0.85);
  EXPECT_EQ(e->hi, 1.15);
  EXPECT_FALSE(env::robustnessEnvelope(s, results({0, 0, 2, 0, 0}), 3.0)) << "the nominal level falls";
  s.parameter = "motor_delay";
  s.levels = {0, 3, 5, 10};
  EXPECT_EQ(env::nominalLevel(s, 3.0).value_or(-1), 3.0) << "a delay sweep's nominal is the sim config's delay";
}

TEST(Robustness, APayloadTheExpertCannotCarryFellsItWhereTheNominalRobotWalks) {
  // the sweep's own path: the level's env config and the shared episode loop, on the shipped expert
  const control::ImitationPolicyFile policy =
      control::loadImitationPolicyFile("config/policies/expert_mlp.yaml", env::kObsDim, env::kActDim);
  const env::ImitationEnvConfig base = env::loadImitationEnvConfig("config/imitation.yaml");
  env::RobustnessPlan plan;
  env::RobustnessSweep payload;
  payload.name = "payload";
  payload.parameter = "payload_mass";
  payload.with.payload_z = 0.1;
  env::ImitationEnv nominal(env::robustnessLevelConfig(base, plan, payload, 0.0));
  env::ImitationEnv heavy(env::robustnessLevelConfig(base, plan, payload, 10.0));
  EXPECT_EQ(heavy.sim().perturbation().payload_mass, 10.0);
  EXPECT_EQ(heavy.sim().perturbation().payload_z, 0.1);
  const env::EpisodeSummary walk = env::runEpisode(nominal, *policy.network, policy.action_scale);
  const env::EpisodeSummary fall = env::runEpisode(heavy, *policy.network, policy.action_scale);
  EXPECT_FALSE(walk.fell) << walk.ended;
  EXPECT_EQ(walk.length, base.episode_steps);
  EXPECT_GT(walk.speed, 0.6);
  EXPECT_TRUE(fall.fell) << "a 10 kg payload 0.1 m above the pelvis: " << fall.length << " steps";
  EXPECT_LT(fall.length, 200);
}

TEST(Perturbation, TheSimulatedRobotReportsTheObservationNotTheTruth) {
  // sim_bridge's realtime robot (and its lockstep publishing) hand on what the robot reports
  SimConfig c = simConfig();
  c.perturbation.encoder_bias = 0.01;
  CassieSim s(c);
  hw::SimRobot robot(s, 2000.0);
  robot.write();
  for (std::size_t j = 0; j < model::kNumJoints; ++j) {
    EXPECT_NEAR(std::abs(robot.sensors().q[j] - s.sensors().q[j]), 0.01, 1e-12) << "joint " << j;
    EXPECT_EQ(robot.sensors().q[j], s.observed().q[j]);
  }
}

TEST(ShippedRandomisedExpert, MeetsTheBarAndCarriesAPayloadThatFellsTheNominalExpert) {
  // config/policies/expert_dr_mlp.yaml (trained on config/imitation_randomised.yaml): its
  // recorded evaluation on the nominal robot (expert_dr_eval.yaml) and a 7.5 kg payload 0.1 m
  // above the pelvis, which fells the nominal expert in every episode of the sweep
  const control::ImitationPolicyFile dr =
      control::loadImitationPolicyFile("config/policies/expert_dr_mlp.yaml", env::kObsDim, env::kActDim);
  const control::ImitationPolicyFile nominal =
      control::loadImitationPolicyFile("config/policies/expert_mlp.yaml", env::kObsDim, env::kActDim);
  env::ImitationEnvConfig base = env::loadImitationEnvConfig("config/imitation.yaml");
  base.seed = 20000;  // eval_imitation's episodes
  const YAML::Node recorded = YAML::LoadFile("config/policies/expert_dr_eval.yaml");
  env::ImitationEnv e(base);
  double reward = 0.0;
  int steps = 0;
  for (int k = 0; k < 10; ++k) {
    const env::EpisodeSummary ep = env::runEpisode(e, *dr.network, dr.action_scale);
    EXPECT_FALSE(ep.fell) << "episode " << k << ": " << ep.ended;
    reward += ep.r_i;
    steps += ep.length;
  }
  EXPECT_NEAR(reward / steps, recorded["mean_step_reward"].as<double>(), 2e-3) << "the recorded evaluation";
  EXPECT_GE(reward / steps, 0.75 * base.reward.maximum()) << "the expert bar";

  env::RobustnessPlan plan;
  env::RobustnessSweep payload;
  payload.name = "payload";
  payload.parameter = "payload_mass";
  payload.with.payload_z = 0.1;
  env::ImitationEnv carry_dr(env::robustnessLevelConfig(base, plan, payload, 7.5));
  env::ImitationEnv carry_nominal(env::robustnessLevelConfig(base, plan, payload, 7.5));
  const env::EpisodeSummary with_dr = env::runEpisode(carry_dr, *dr.network, dr.action_scale);
  const env::EpisodeSummary with_nominal = env::runEpisode(carry_nominal, *nominal.network, nominal.action_scale);
  EXPECT_FALSE(with_dr.fell) << "the randomised expert with 7.5 kg: " << with_dr.ended << " at " << with_dr.length;
  EXPECT_TRUE(with_nominal.fell) << "the nominal expert with 7.5 kg walked " << with_nominal.length << " steps";
}
