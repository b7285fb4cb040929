#include <gtest/gtest.h>

#include <cmath>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/sim/motor_model.h"

using namespace cassie_irl;
using namespace cassie_irl::sim;

TEST(MotorModel, PdTorqueThroughGearWithDelay) {
  MotorModelConfig cfg;
  cfg.delay_steps = 6;
  MotorModel motors(cfg);
  MotorCommand t;
  t.q.fill(0.1);
  t.kp.fill(10.0);
  t.kd.fill(1.0);
  t.tau_ff.fill(0.5);
  MotorArray q{}, qd{}, ctrl{};
  qd.fill(0.2);
  // joint-side tau = 10 * 0.1 + 1 * (0 - 0.2) + 0.5 = 1.3 N m, motor side 1.3 / gear
  for (int step = 0; step <= cfg.delay_steps; ++step) {
    motors.update(t, q.data(), qd.data(), ctrl.data());
    for (std::size_t k = 0; k < model::kNumMotors; ++k) {
      const double expect = step < cfg.delay_steps ? 0.0 : 1.3 / model::motorSpec(k).gear;
      EXPECT_NEAR(ctrl[k], expect, 1e-12) << "step " << step << " motor " << k;
    }
  }
  EXPECT_NEAR(motors.deliveredTorque()[0], 1.3, 1e-12);
}

TEST(MotorModel, SpeedDependentTorqueLimit) {
  MotorModel motors(MotorModelConfig{0, true});
  MotorCommand t;
  t.tau_ff.fill(1e4);  // saturate
  MotorArray q{}, qd{}, ctrl{};
  for (double fraction : {0.0, 0.5, 0.75, 1.0, 1.2}) {
    for (std::size_t k = 0; k < model::kNumMotors; ++k) {
      const auto& s = model::motorSpec(k);
      qd[k] = fraction * s.no_load_rpm * 2 * M_PI / 60 / s.gear;
    }
    motors.update(t, q.data(), qd.data(), ctrl.data());
    for (std::size_t k = 0; k < model::kNumMotors; ++k) {
      const double tmax = model::motorSpec(k).motor_torque_limit;
      const double expect = std::clamp(2 * tmax * (1 - fraction), 0.0, tmax);
      EXPECT_NEAR(ctrl[k], expect, 1e-9) << "speed fraction " << fraction;
    }
  }
}

TEST(MotorCommand, RejectsWrongSizesAndNonFiniteValues) {
  const std::vector<double> ok(10, 0.0), short_v(9, 0.0);
  EXPECT_NO_THROW(MotorCommand::fromVectors(ok, ok, ok, ok, ok));
  try {
    MotorCommand::fromVectors(ok, short_v, ok, ok, ok);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("'velocity' has 9 entries"), std::string::npos) << e.what();
  }
  std::vector<double> nan_v = ok;
  nan_v[3] = std::nan("");
  try {
    MotorCommand::fromVectors(nan_v, ok, ok, ok, ok);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("left_knee"), std::string::npos) << e.what();
  }
  std::vector<double> neg = ok;
  neg[0] = -1.0;
  EXPECT_THROW(MotorCommand::fromVectors(ok, ok, neg, ok, ok), InvalidArgument);
}

TEST(MotorCommand, DampingCommandHasNoStiffness) {
  const MotorCommand d = MotorCommand::damping();
  for (std::size_t k = 0; k < model::kNumMotors; ++k) {
    EXPECT_EQ(d.kp[k], 0.0);
    EXPECT_GT(d.kd[k], 0.0);
    EXPECT_EQ(d.tau_ff[k], 0.0);
  }
}
