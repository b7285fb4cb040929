// Stage four's machinery: reward terms, terrain maps, the kinematic height, locomotion metrics.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>

#include "cassie_irl/analysis/locomotion_metrics.h"
#include "cassie_irl/common/errors.h"
#include "cassie_irl/control/policy_network.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/env/rewards.h"
#include "cassie_irl/gait/reference_start.h"
#include "cassie_irl/rl/reward_model.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;
using namespace cassie_irl::env;

namespace {

ImitationEnvConfig adaptationConfig() { return loadImitationEnvConfig("config/adaptation/base.yaml"); }

RewardTermsConfig termsFrom(const std::string& yaml) {
  return loadRewardTermsConfig(YAML::Load(yaml)["reward_terms"], "inline");
}

// the snapshot of the robot placed exactly on reference sample i
sim::SensorSnapshot onReference(ImitationEnv& e, int i) {
  const gait::ReferenceSample& s = e.reference().samples[i];
  gait::placeOnReference(e.sim(), s);
  return e.sim().sensors();
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/cassie_irl_test_" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(HandReward, IsSpeedPlusAliveMinusControlCost) {
  sim::SensorSnapshot s;
  double zero[10] = {}, ones[10];
  std::fill(ones, ones + 10, 1.0);
  const HandRewardConfig c;  // the authors' 0.5 (0.25 v_x) + 0.5 - 0.1 |a|^2
  s.com_velocity = {1.0, 0.3, 0.0};
  EXPECT_NEAR(handReward(s, zero, 10, c), 0.625, 1e-12);
  EXPECT_NEAR(handReward(s, ones, 10, c), 0.625 - 1.0, 1e-12);
  s.com_velocity = {-1.0, 0.0, 0.0};
  EXPECT_NEAR(handReward(s, zero, 10, c), 0.375, 1e-12);  // walking backwards earns less than standing
  s.com_velocity = {0.0, 0.0, 0.0};
  EXPECT_NEAR(handReward(s, zero, 10, c), 0.5, 1e-12);  // the survival bonus alone
  HandRewardConfig scaled;
  scaled.speed = 1.0;
  scaled.alive = 0.0;
  scaled.control = 0.0;
  s.com_velocity = {0.7, 0.0, 0.0};
  EXPECT_NEAR(handReward(s, ones, 10, scaled), 0.7, 1e-12);
}

TEST(Regulariser, EachTermIsOneOnTheReferenceAndFallsAwayFromIt) {
  ImitationEnv e(adaptationConfig());
  const auto& ix = e.sim().index();
  const auto vref = referenceComVelocities(e.reference());
  for (int i : {0, 9, 21}) {
    sim::SensorSnapshot s = onReference(e, i);
    const gait::ReferenceSample& ref = e.reference().samples[i];
    s.com_velocity = {vref[i](0), vref[i](1), vref[i](2)};
    const RegulariserTerms t = regulariserReward(s, ref, vref[i], ix, {RegulariserForm::kPaper});
    EXPECT_NEAR(t.orientation, 1.0, 1e-9);
    EXPECT_NEAR(t.pitch, 1.0, 1e-9);
    EXPECT_NEAR(t.velocity, 1.0, 1e-9);
    EXPECT_NEAR(t.total, 3.0, 1e-9);  // the maximum
    // the paper's plain norms: e^{-|dv|} for a 0.5 m/s lateral error
    sim::SensorSnapshot off = s;
    off.com_velocity[1] += 0.5;
    EXPECT_NEAR(regulariserReward(off, ref, vref[i], ix, {RegulariserForm::kPaper}).velocity, std::exp(-0.5), 1e-9);
    // pitch the pelvis forward by 0.2 rad: orientation and pitch terms drop, pitch by e^{-0.2}
    off = s;
    const double a = 0.1;
    const sim::Quat q = s.pelvis_orientation;  // q * (cos a, 0, sin a, 0): a rotation about the body's y
    off.pelvis_orientation = {q[0] * std::cos(a) - q[2] * std::sin(a), q[1] * std::cos(a) - q[3] * std::sin(a),
                              q[2] * std::cos(a) + q[0] * std::sin(a), q[3] * std::cos(a) + q[1] * std::sin(a)};
    const RegulariserTerms p = regulariserReward(off, ref, vref[i], ix, {RegulariserForm::kPaper});
    EXPECT_LT(p.orientation, 1.0);
    EXPECT_NEAR(p.pitch, std::exp(-0.2), 0.02);  // exact for a level pelvis; the reference's roll/yaw are small
  }
  // the walking reference moves forward at about its progression per period
  double mean_vx = 0.0;
  for (const auto& v : vref) mean_vx += v(0) / vref.size();
  EXPECT_NEAR(mean_vx, e.reference().forward_progression / e.reference().period(), 1e-6);
}

TEST(Regulariser, CodeFormUsesSquaredNormsIdentityOrientationAndMotorVelocities) {
  ImitationEnv e(adaptationConfig());
  const auto& ix = e.sim().index();
  const gait::ReferenceSample& ref = e.reference().samples[5];
  sim::SensorSnapshot s;
  s.pelvis_orientation = {1, 0, 0, 0};
  for (std::size_t m = 0; m < model::kNumMotors; ++m) s.qd[model::kMotorToJoint[m]] = ref.motor_velocity[m];
  const RegulariserTerms t = regulariserReward(s, ref, Eigen::Vector3d::Zero(), ix, {RegulariserForm::kCode});
  EXPECT_NEAR(t.total, 3.0, 1e-12);
  s.qd[model::kMotorToJoint[3]] += 0.5;  // a knee 0.5 rad/s off: e^{-0.25}
  EXPECT_NEAR(regulariserReward(s, ref, Eigen::Vector3d::Zero(), ix, {RegulariserForm::kCode}).velocity,
              std::exp(-0.25), 1e-12);
  s.pelvis_orientation = {std::cos(0.15), 0, std::sin(0.15), 0};  // pitch 0.3 rad: e^{-0.09}
  EXPECT_NEAR(regulariserReward(s, ref, Eigen::Vector3d::Zero(), ix, {RegulariserForm::kCode}).pitch, std::exp(-0.09),
              1e-12);
}

TEST(RewardSum, IsTheWeightedSumOfItsTermsAndScalesTheLearnedReward) {
  ImitationEnv e(adaptationConfig());
  const RewardTermsConfig c = termsFrom(
      "reward_terms: {imitation: {weight: 0.5}, hand: {weight: 2.0}, regulariser: {weight: 0.25, form: paper},"
      " learned: {weight: 0.02, file: test/data/reward_small_a.yaml}}");
  auto reference = std::make_shared<const gait::ReferenceTrajectory>(e.reference());
  RewardSum sum(c, reference, e.sim().index(), kObsDim, kActDim);
  const rl::RewardModel direct = rl::RewardModel::fromFile("test/data/reward_small_a.yaml", kObsDim, kActDim);
  double obs[kObsDim], act[kActDim];
  e.reset(obs);
  for (int k = 0; k < kActDim; ++k) act[k] = 0.1 * (k - 5);
  const RewardBreakdown b = sum.evaluate(obs, act, e.sim().sensors(), 3, 0.7);
  EXPECT_NEAR(b.learned, direct.evaluate(obs, act), 1e-12);
  EXPECT_NEAR(b.hand, handReward(e.sim().sensors(), act, kActDim, c.hand), 1e-12);
  EXPECT_NEAR(b.total, 0.5 * 0.7 + 2.0 * b.hand + 0.25 * b.regulariser + 0.02 * b.learned, 1e-12);
  EXPECT_GT(b.regulariser, 0.0);
  EXPECT_LE(b.regulariser, 3.0);
  EXPECT_EQ(sum.describe(), "0.5*r_I + 2*r_h + 0.02*r_theta(test/data/reward_small_a.yaml) + 0.25*r_v(paper)");
}

TEST(RewardSum, TheEnvironmentRewardsTheConfiguredSum) {
  ImitationEnvConfig c = adaptationConfig();
  c.terrain = "flat";
  c.sim.terrain = "flat";
  c.reward_terms = termsFrom("reward_terms: {hand: {weight: 1.0}, regulariser: {weight: 0.5}}");
  ImitationEnv e(c);
  double obs[kObsDim];
  e.reset(obs);
  env::Action a{};
  a[2] = 0.05;  // rad; 0.2 in policy units at action_scale 0.25
  const StepResult r = e.step(a, obs);
  const RewardBreakdown& b = e.lastRewards();
  double act[kActDim] = {};
  act[2] = 0.05 / c.action_scale;
  EXPECT_NEAR(b.hand, handReward(e.sim().sensors(), act, kActDim, c.reward_terms.hand), 1e-12);
  EXPECT_NEAR(r.reward, b.hand + 0.5 * b.regulariser, 1e-12);
  EXPECT_NEAR(b.imitation, e.lastTerms().total, 1e-12);  // logged, weight 0
  EXPECT_TRUE(std::isnan(b.learned));                    // no learned reward configured
  // the stage-one config is r_I alone, exactly as before
  ImitationEnv stage_one(loadImitationEnvConfig("config/imitation.yaml"));
  stage_one.reset(obs);
  const StepResult r1 = stage_one.step(a, obs);
  EXPECT_EQ(r1.reward, stage_one.lastTerms().total);
}

TEST(RewardTermsConfig, RefusesBadTermsByName) {
  auto message = [](const std::string& yaml) {
    try {
      RewardTermsConfig c = termsFrom(yaml);
      ImitationEnv e(adaptationConfig());
      RewardSum(c, std::make_shared<const gait::ReferenceTrajectory>(e.reference()), e.sim().index(), kObsDim, kActDim);
    } catch (const ConfigError& err) {
      return std::string(err.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("reward_terms: {speed: {weight: 1}}").find("unknown key 'reward_terms.speed'"), std::string::npos);
  EXPECT_NE(message("reward_terms: {hand: {weight: 1, sped: 2}}").find("reward_terms.hand.sped"), std::string::npos);
  EXPECT_NE(message("reward_terms: {hand: {speed: 2}}").find("needs a weight"), std::string::npos);
  EXPECT_NE(message("reward_terms: {regulariser: {weight: 1, form: squared}}").find("paper or code"),
            std::string::npos);
  EXPECT_NE(message("reward_terms: {learned: {weight: 0.1}}").find("needs a file"), std::string::npos);
  EXPECT_NE(message("reward_terms: {learned: {weight: 0.1, file: config/rewards/missing.yaml}}").find("missing.yaml"),
            std::string::npos);
  // a reward of another input size: a policy file (69 -> 10) is not a reward on (69, 10)
  const std::string other = writeTemp(
      "reward_other_size.yaml",
      "format: cassie_irl_mlp_v1\nkind: reward\ninput: state_action\nobs_dim: 41\n"
      "act_dim: 10\nlayers:\n  - weights: [[" +
          [] {
            std::string w;
            for (int i = 0; i < 51; ++i) w += std::string(i ? ", " : "") + "0.1";
            return w;
          }() +
          "]]\n    bias: [0]\n    activation: linear\n");
  const std::string m = message("reward_terms: {learned: {weight: 0.1, file: " + other + "}}");
  EXPECT_NE(m.find(other), std::string::npos) << m;
  EXPECT_NE(m.find("69"), std::string::npos) << m;
  EXPECT_EQ(message("reward_terms: {hand: {weight: 1}, learned: {weight: 0.02, file: config/rewards/reward_mlp.yaml}}"),
            "accepted");
}

TEST(TerrainMaps, TheMapCoversTheLongestEpisodeAhead) {
  ImitationEnv e(adaptationConfig());
  const sim::Heightfield& f = e.sim().heightfield();
  const double longest = e.config().episode_steps * e.config().sim.control_steps * e.sim().physicsTimestep();
  EXPECT_NEAR(longest, 18.0, 1e-9);
  // at 1.5 m/s (twice the expert's speed) with 2 m of margin, from the spawn point at the origin
  EXPECT_GE(f.half_x, 1.5 * longest + 2.0);
  EXPECT_GE(f.half_y, 5.0);
  EXPECT_NEAR(f.maxHeight(), e.config().sim.terrain_config.gravel_cap, 1e-3);
  EXPECT_EQ(f.heightAt(0.0, 0.0), 0.0);  // the spawn disc
  double far_ahead = 0.0;                // stones 25-27 m ahead
  for (double x = 25.0; x <= 27.0; x += 0.05) {
    for (double y = -1.0; y <= 1.0; y += 0.05) far_ahead = std::max(far_ahead, f.heightAt(x, y));
  }
  EXPECT_GT(far_ahead, 0.05);
}

TEST(TerrainMaps, TrainingAndEvaluationMapSeedsNeverMeet) {
  std::set<std::uint64_t> train;
  for (std::uint64_t s = 0; s < 50; ++s) {
    for (std::uint64_t ep = 0; ep < 400; ++ep) {
      const std::uint64_t m = sim::trainingMapSeed(s, ep);
      EXPECT_FALSE(sim::isEvaluationMapSeed(m));
      train.insert(m);
    }
  }
  EXPECT_EQ(train.size(), 50u * 400u);  // distinct maps
  for (std::uint64_t k = 0; k < 2000; ++k) {
    EXPECT_TRUE(sim::isEvaluationMapSeed(sim::evaluationMapSeed(k)));
    EXPECT_EQ(train.count(sim::evaluationMapSeed(k)), 0u);
  }
  // the environments draw from their stream
  ImitationEnvConfig c = adaptationConfig();
  double obs[kObsDim];
  ImitationEnv training(c);
  std::set<std::uint64_t> seen;
  for (int ep = 0; ep < 4; ++ep) {
    training.reset(obs);
    EXPECT_FALSE(sim::isEvaluationMapSeed(training.mapSeed()));
    seen.insert(training.mapSeed());
  }
  EXPECT_EQ(seen.size(), 4u);  // a fresh map each episode
  c.evaluation_maps = true;
  c.first_eval_map = 7;
  ImitationEnv eval(c);
  eval.reset(obs);
  EXPECT_EQ(eval.mapSeed(), sim::evaluationMapSeed(7));
  const std::vector<float> first_map = eval.sim().heightfield().height;
  eval.reset(obs);
  EXPECT_EQ(eval.mapSeed(), sim::evaluationMapSeed(8));
  EXPECT_NE(eval.sim().heightfield().height, first_map);  // another map was drawn
  // static: one map for the run
  c.evaluation_maps = false;
  c.terrain_maps = TerrainMaps::kStatic;
  ImitationEnv fixed(c);
  fixed.reset(obs);
  const std::uint64_t first = fixed.mapSeed();
  fixed.reset(obs);
  EXPECT_EQ(fixed.mapSeed(), first);
  // mixed: the terrains of terrain_mix
  c.terrain_maps = TerrainMaps::kPerEpisode;
  c.terrain = "mixed";
  ImitationEnv mixed(c);
  std::set<std::string> terrains;
  for (int ep = 0; ep < 12; ++ep) {
    mixed.reset(obs);
    terrains.insert(mixed.mapTerrain());
  }
  EXPECT_EQ(terrains, (std::set<std::string>{"random", "gradual", "gravel"}));
}

TEST(KinematicHeight, EqualsTheTrueHeightOnFlatGroundAndStaysBoundedOnGravel) {
  const control::ImitationPolicyFile expert =
      control::loadImitationPolicyFile(sim::resolvePath("config/policies/expert_mlp.yaml"), kObsDim, kActDim);
  for (const std::string terrain : {"flat", "gravel"}) {  // (PelvisHeight's contract, env/pelvis_height.h)
    ImitationEnvConfig c = adaptationConfig();
    c.terrain = terrain;
    c.sim.terrain = terrain;
    c.evaluation_maps = true;
    ImitationEnv e(c);
    const PelvisHeight height;
    Eigen::VectorXd obs(kObsDim), out(kActDim);
    double worst = 0.0;
    int compared = 0;
    for (int ep = 0; ep < 2; ++ep) {
      e.reset(obs.data());
      for (int k = 0; k < 150; ++k) {
        expert.network->evaluate(obs, out);
        env::Action a{};
        for (int m = 0; m < kActDim; ++m) a[m] = expert.action_scale * out(m);
        const StepResult r = e.step(a, obs.data());
        const sim::SensorSnapshot& s = e.sim().sensors();
        EXPECT_EQ(obs(35), height(s));  // the observation's height term
        if (std::max(s.foot_wrench[0][2], s.foot_wrench[1][2]) >= kStanceForce) {
          const double truth =
              s.pelvis_position[2] - e.sim().heightfield().heightAt(s.pelvis_position[0], s.pelvis_position[1]);
          worst = std::max(worst, std::abs(height(s) - truth));
          ++compared;
        }
        if (r.terminated || r.truncated) break;
      }
    }
    EXPECT_GT(compared, 100) << terrain;
    if (terrain == "flat")
      EXPECT_LT(worst, 0.01) << "worst " << worst << " m on flat ground";
    else
      EXPECT_LT(worst, c.sim.terrain_config.gravel_cap + 0.01) << "worst " << worst << " m on gravel";
    std::cout << "[kinematic height] " << terrain << ": worst |h_kin - h_true| " << worst << " m over " << compared
              << " stance steps\n";
  }
}

TEST(LocomotionMetrics, SyntheticTracesGiveTheKnownAnswers) {
  analysis::LocomotionTrace t;
  t.com_x0 = 1.0;
  t.com_y0 = 0.5;
  for (int k = 0; k < 600; ++k) {
    t.com_vx.push_back(0.5);
    t.com_x.push_back(1.0 + 0.5 * 0.03 * (k + 1));
    t.com_vy.push_back(k % 2 ? 0.1 : -0.1);  // std 0.1
    t.com_y.push_back(0.5 + (k == 300 ? -0.4 : 0.01 * k / 600.0));
    t.force_left.push_back(k % 4 == 0 ? 0.0 : 200.0);
    t.force_right.push_back(k % 4 == 0 ? 5.0 : 0.0);  // every 4th step both feet under 10 N
  }
  analysis::LocomotionMetrics m = analysis::computeLocomotionMetrics(t, 600);
  EXPECT_EQ(m.length, 600);
  EXPECT_FALSE(m.fell);
  EXPECT_NEAR(m.mean_speed, 0.5, 1e-12);
  EXPECT_NEAR(m.mean_speed_walking, 0.5, 1e-12);
  EXPECT_NEAR(m.travel, 9.0, 1e-9);
  EXPECT_NEAR(m.drift_final, 0.01 * 599 / 600.0, 1e-12);
  EXPECT_NEAR(m.drift_max, 0.4, 1e-12);
  EXPECT_NEAR(m.lateral_velocity_std, 0.1, 1e-12);
  EXPECT_NEAR(m.flight_fraction, 0.25, 1e-12);
  // a fall at step 300: the steps not walked count 0 in the mean speed
  for (auto* v : {&t.com_x, &t.com_y, &t.com_vx, &t.com_vy, &t.force_left, &t.force_right}) v->resize(300);
  t.fell = true;
  m = analysis::computeLocomotionMetrics(t, 600);
  EXPECT_TRUE(m.fell);
  EXPECT_EQ(m.length, 300);
  EXPECT_NEAR(m.mean_speed, 0.25, 1e-12);
  EXPECT_NEAR(m.mean_speed_walking, 0.5, 1e-12);
  EXPECT_NEAR(m.travel, 4.5, 1e-9);
  EXPECT_NEAR(m.drift_max, 0.01 * 299 / 600.0, 1e-12);
  t.com_vx.pop_back();
  EXPECT_THROW(analysis::computeLocomotionMetrics(t, 600), InvalidArgument);
}

TEST(LocomotionMetrics, IntervalsAreStudentTOverSeeds) {
  const analysis::Interval i = analysis::meanInterval95({1.0, 2.0, 3.0});
  EXPECT_EQ(i.n, 3);
  EXPECT_NEAR(i.mean, 2.0, 1e-12);
  EXPECT_NEAR(i.half_width, 4.303 * 1.0 / std::sqrt(3.0), 1e-9);
  EXPECT_EQ(analysis::meanInterval95({0.7}).half_width, 0.0);
  EXPECT_TRUE(std::isnan(analysis::meanInterval95({}).mean));
  EXPECT_NEAR(analysis::studentT95(1), 12.706, 1e-9);
  EXPECT_NEAR(analysis::studentT95(1000), 1.96, 1e-9);
}
