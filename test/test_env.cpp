// The imitation MDP: reward, observation, episodes, and N-environment stepping.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/env/vec_env.h"
#include "cassie_irl/gait/cassie_ik.h"
#include "cassie_irl/gait/reference_start.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;
using namespace cassie_irl::env;

namespace {

ImitationEnvConfig config() { return loadImitationEnvConfig("config/imitation.yaml"); }

// the sensor snapshot of the robot placed exactly on reference sample i
sim::SensorSnapshot onReference(ImitationEnv& e, int i) {
  const gait::ReferenceSample& s = e.reference().samples[i];
  gait::placeOnReference(e.sim(), s);
  return e.sim().sensors();
}

}  // namespace

TEST(ImitationReward, MaximalOnTheReferenceAndDecreasingInEachTerm) {
  ImitationEnv e(config());
  const ImitationRewardConfig& c = e.config().reward;
  const auto& ix = e.sim().index();
  for (int i : {0, 7, 20}) {
    const sim::SensorSnapshot s = onReference(e, i);
    const ImitationTerms t = imitationReward(s, e.reference().samples[i], ix, 0.0, c);
    EXPECT_NEAR(t.total, c.maximum(), 1e-6) << "sample " << i;
    EXPECT_NEAR(t.joint, c.c_joint, 1e-9);
    EXPECT_NEAR(t.com, c.c_com, 1e-6);
    EXPECT_NEAR(t.orient, c.c_orient, 1e-9);
  }
  const sim::SensorSnapshot base = onReference(e, 3);
  const gait::ReferenceSample& ref = e.reference().samples[3];
  double last_joint = 1e9, last_com = 1e9, last_orient = 1e9;
  for (double eps : {0.0, 0.01, 0.05, 0.1, 0.3}) {
    sim::SensorSnapshot s = base;
    s.q[model::kMotorToJoint[2]] += eps;  // hip pitch
    const ImitationTerms tj = imitationReward(s, ref, ix, 0.0, c);
    s = base;
    s.com_position[1] += eps;
    const ImitationTerms tc = imitationReward(s, ref, ix, 0.0, c);
    s = base;
    const double a = eps / 2;  // rotate the pelvis about x by eps
    const sim::Quat q0 = s.pelvis_orientation;
    s.pelvis_orientation = {q0[0] * std::cos(a) - q0[1] * std::sin(a), q0[1] * std::cos(a) + q0[0] * std::sin(a),
                            q0[2] * std::cos(a) + q0[3] * std::sin(a), q0[3] * std::cos(a) - q0[2] * std::sin(a)};
    const ImitationTerms to = imitationReward(s, ref, ix, 0.0, c);
    if (eps > 0) {
      EXPECT_LT(tj.joint, last_joint);
      EXPECT_LT(tc.com, last_com);
      EXPECT_LT(to.orient, last_orient);
      // each perturbation moves only its own term
      EXPECT_NEAR(tj.com + tj.orient, c.c_com + c.c_orient, 1e-6);
      EXPECT_NEAR(tc.joint + tc.orient, c.c_joint + c.c_orient, 1e-6);
      EXPECT_NEAR(to.joint + to.com, c.c_joint + c.c_com, 1e-6);
    }
    last_joint = tj.joint, last_com = tc.com, last_orient = to.orient;
  }
  // a flipped quaternion sign is the same orientation
  sim::SensorSnapshot s = base;
  for (double& v : s.pelvis_orientation) v = -v;
  EXPECT_NEAR(imitationReward(s, ref, ix, 0.0, c).orient, c.c_orient, 1e-9);
}

TEST(ImitationEnv, ObservationLayout) {
  ImitationEnv e(config());
  std::vector<double> obs(kObsDim);
  e.reset(obs.data());
  const sim::SensorSnapshot& s = e.sim().sensors();
  const gait::ReferenceSample& next = e.nextReference();
  EXPECT_EQ(obs[0], s.q[0]);
  EXPECT_EQ(obs[14 + 3], s.qd[3]);
  EXPECT_EQ(obs[28], s.pelvis_orientation[0]);
  EXPECT_EQ(obs[32], s.pelvis_angular_velocity[0]);
  EXPECT_NEAR(obs[35], s.pelvis_position[2], 1e-3);  // flat terrain, feet on the ground: the kinematic height
  EXPECT_EQ(obs[36], s.pelvis_linear_velocity[0]);
  EXPECT_EQ(obs[39 + 3], next.qpos(e.sim().index().joint_qpos[3]));
  EXPECT_EQ(obs[53 + 6], next.qvel(e.sim().index().joint_dof[6]));
  EXPECT_NEAR(obs[67] * obs[67] + obs[68] * obs[68], 1.0, 1e-12);
}

TEST(ImitationEnv, EpisodesTerminateAndTruncate) {
  ImitationEnvConfig c = config();
  c.episode_steps = 5;
  ImitationEnv e(c);
  std::vector<double> obs(kObsDim);
  e.reset(obs.data());
  EXPECT_GE(e.phase(), 0);
  EXPECT_LT(e.phase(), e.reference().size());
  StepResult r;
  for (int i = 0; i < 5; ++i) r = e.step(Action{}, obs.data());
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  // a large residual on the knees throws Cassie off the reference
  c.episode_steps = 400;
  ImitationEnv bad(c);
  bad.reset(obs.data());
  Action kick{};
  kick[3] = kick[8] = 0.8;
  int steps = 0;
  do {
    r = bad.step(kick, obs.data());
    ++steps;
  } while (!r.terminated && !r.truncated);
  EXPECT_TRUE(r.terminated);
  EXPECT_LT(steps, 100);
}

TEST(ImitationEnv, PlayingTheReferenceTargetsIsTheBaselineToBeat) {
  // delta-a = 0 on flat ground: the figure is reported in the README
  ImitationEnvConfig c = config();
  c.random_phase = false;
  ImitationEnv e(c);
  std::vector<double> obs(kObsDim);
  e.reset(obs.data());
  StepResult r;
  double total = 0.0;
  do {
    r = e.step(Action{}, obs.data());
    total += r.reward;
  } while (!r.terminated && !r.truncated);
  std::cout << "[ baseline ] reference targets with delta-a = 0 survive " << e.steps() << " control steps (return "
            << total << ")\n";
  // the README's figure (38 steps, return 26.1, since the kinematic pelvis height of the
  // adaptation work; 18 steps before): deterministic on flat ground, so a change in the physics,
  // the reference or the termination shows here; the tolerance covers other MuJoCo builds
  EXPECT_NEAR(e.steps(), 38, 4);
  EXPECT_NEAR(total, 26.1, 3.0);
  EXPECT_TRUE(r.terminated) << "the baseline falls; an episode's 600 steps are the policy's to earn";
}

TEST(ImitationEnv, InverseDynamicsFeedForwardHoldsTheRobotUpLonger) {
  // delta-a = 0 from every third phase, with the shipped reference (feed-forward torque and
  // velocity targets) and with the same gait as position targets alone
  ImitationEnvConfig c = config();
  c.random_phase = true;
  c.min_reward = 0.0;  // only falls end an episode
  const auto with = std::make_shared<const gait::ReferenceTrajectory>(gait::ReferenceTrajectory::load(c.trajectory));
  gait::GaitParams p = with->params;
  p.pd_feedforward = false;
  const auto without = std::make_shared<const gait::ReferenceTrajectory>(
      gait::buildReference(p, gait::CassieIk(sim::resolvePath("urdf/cassie.xml"))));
  auto run = [&](std::shared_ptr<const gait::ReferenceTrajectory> ref, double* mean_reward) {
    double steps = 0, reward = 0;
    for (std::uint64_t seed = 0; seed < 9; ++seed) {
      c.seed = seed;
      ImitationEnv e(c, ref);
      std::vector<double> obs(kObsDim);
      e.reset(obs.data());
      StepResult r;
      do {
        r = e.step(Action{}, obs.data());
        reward += r.reward;
      } while (!r.terminated && !r.truncated);
      steps += e.steps();
    }
    *mean_reward = reward / steps;
    return steps / 9;
  };
  double r_with, r_without;
  const double s_with = run(with, &r_with), s_without = run(without, &r_without);
  std::cout << "[ feed-forward ] delta-a = 0 survives " << s_with << " control steps on average (mean r_I " << r_with
            << ") against " << s_without << " (" << r_without << ") with position targets alone\n";
  EXPECT_GT(s_with, 1.2 * s_without);
  EXPECT_GT(r_with, r_without + 0.05);
}

TEST(ImitationEnv, BadActionsAndFilesAreRefused) {
  ImitationEnv e(config());
  std::vector<double> obs(kObsDim);
  e.reset(obs.data());
  EXPECT_THROW(e.step(std::vector<double>(9, 0.0), obs.data()), InvalidArgument);
  Action nan{};
  nan[4] = std::nan("");
  try {
    e.step(nan, obs.data());
    FAIL();
  } catch (const InvalidArgument& err) {
    EXPECT_NE(std::string(err.what()).find("left_foot"), std::string::npos);
  }
  EXPECT_NO_THROW(e.step(Action{}, obs.data()));  // the env is still usable
  ImitationEnvConfig c = config();
  c.trajectory = "config/gait/missing.traj";
  EXPECT_THROW(ImitationEnv{c}, ConfigError);
  c = config();
  c.sim.control_steps = 50;  // the reference is sampled every 30 ms
  EXPECT_THROW(ImitationEnv{c}, ConfigError);
}

TEST(VecEnv, MatchesSteppingEachEnvironmentAlone) {
  ImitationEnvConfig c = config();
  c.episode_steps = 12;  // exercise auto-reset
  const int n = 3, steps = 30;
  VecEnv vec(c, n, 2);
  std::vector<std::unique_ptr<ImitationEnv>> solo;
  std::vector<std::vector<double>> solo_obs(n, std::vector<double>(kObsDim));
  for (int i = 0; i < n; ++i) {
    ImitationEnvConfig ci = c;
    ci.seed = c.seed + i;
    solo.push_back(std::make_unique<ImitationEnv>(ci));
    solo[i]->reset(solo_obs[i].data());
  }
  vec.reset();
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 0.05);
  for (int t = 0; t < steps; ++t) {
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < kObsDim; ++k)
        ASSERT_EQ(vec.obs()[i * kObsDim + k], solo_obs[i][k]) << "t " << t << " env " << i;
    }
    std::vector<double> actions(n * kActDim);
    for (double& a : actions) a = noise(rng);
    vec.step(actions);
    for (int i = 0; i < n; ++i) {
      Action a{};
      std::copy_n(actions.begin() + i * kActDim, kActDim, a.begin());
      const StepResult r = solo[i]->step(a, solo_obs[i].data());
      ASSERT_EQ(vec.rewards()[i], r.reward);
      ASSERT_EQ(bool(vec.terminated()[i]), r.terminated);
      ASSERT_EQ(bool(vec.truncated()[i]), r.truncated);
      if (r.terminated || r.truncated) solo[i]->reset(solo_obs[i].data());
    }
  }
  EXPECT_THROW(vec.step(std::vector<double>(5, 0.0)), InvalidArgument);
}

TEST(ImitationEnv, RunsOnEveryTerrain) {
  for (const char* terrain : sim::kTerrainNames) {
    ImitationEnvConfig c = config();
    c.sim.terrain = terrain;
    c.sim.terrain_seed = 5;
    ImitationEnv e(c);
    std::vector<double> obs(kObsDim);
    e.reset(obs.data());
    EXPECT_NEAR(obs[35], e.sim().sensors().pelvis_position[2], 1e-9) << "spawn area is flat";
    for (int i = 0; i < 5; ++i) {
      const StepResult r = e.step(Action{}, obs.data());
      for (double v : obs) ASSERT_TRUE(std::isfinite(v)) << terrain;
      EXPECT_GT(r.reward, 0.0);
      if (r.terminated) break;
    }
    EXPECT_FALSE(model::hasWarnings(e.sim().data())) << terrain;
  }
}
