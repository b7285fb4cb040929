// The policy node's ROS-free parts: the fixed-target controller, the MLP file format, the
// policy controller and the mode factory.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/control/controller_factory.h"
#include "cassie_irl/control/fixed_target_controller.h"
#include "cassie_irl/control/policy_network.h"
#include "cassie_irl/control/standing_controller.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/sim/cassie_sim.h"

using namespace cassie_irl;

namespace {

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(FixedTargetController, HoldsCassieSimsStandingTarget) {
  const sim::SimConfig config;
  sim::CassieSim sim(config);
  const sim::MotorCommand expected = sim.standingTarget();
  control::ControllerSpec spec;
  spec.mode = "hold";
  auto controller = control::makeController(spec);
  EXPECT_EQ(controller->name(), "hold");
  const sim::MotorCommand t = controller->act(sim.sensors());
  for (std::size_t m = 0; m < model::kNumMotors; ++m) {
    EXPECT_DOUBLE_EQ(t.q[m], expected.q[m]) << m;
    EXPECT_DOUBLE_EQ(t.kp[m], expected.kp[m]) << m;
    EXPECT_DOUBLE_EQ(t.kd[m], expected.kd[m]) << m;
  }
}

TEST(FixedTargetController, RefusesANonFiniteTarget) {
  sim::MotorCommand t = sim::MotorCommand::damping();
  t.q[2] = std::nan("");
  EXPECT_THROW(control::FixedTargetController c(t), InvalidArgument);
}

TEST(ControllerFactory, StandModeIsTheBalancingController) {
  auto controller = control::makeController({});
  EXPECT_EQ(controller->name(), "stand");
  EXPECT_NE(dynamic_cast<control::StandingController*>(controller.get()), nullptr);
}

TEST(ControllerFactory, UnknownModeNamesTheValidOnes) {
  control::ControllerSpec spec;
  spec.mode = "dance";
  try {
    control::makeController(spec);
    FAIL() << "no exception";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("stand"), std::string::npos) << e.what();
  }
}

TEST(MlpNetwork, EvaluatesAHandWrittenNetwork) {
  // y = relu(W1 x + b1) then linear; x normalised by mean/std
  const std::string path = writeFile("mlp_small.yaml",
                                     "format: cassie_irl_mlp_v1\n"
                                     "input_mean: [1, 0]\n"
                                     "input_std: [2, 1]\n"
                                     "layers:\n"
                                     "  - {activation: relu, weights: [[1, 0], [0, -1]], bias: [0, 0.5]}\n"
                                     "  - {activation: linear, weights: [[2, 3]], bias: [1]}\n");
  auto net = control::loadPolicyNetwork(path);
  ASSERT_EQ(net->inputSize(), 2);
  ASSERT_EQ(net->outputSize(), 1);
  Eigen::VectorXd x(2), y;
  x << 5, 2;  // normalised (2, 2): relu(2, -1.5) = (2, 0): 2*2 + 0 + 1 = 5
  net->evaluate(x, y);
  EXPECT_DOUBLE_EQ(y[0], 5.0);
}

TEST(MlpNetwork, BadFilesAreRefusedWithTheProblemNamed) {
  EXPECT_THROW(control::loadPolicyNetwork("/nonexistent/policy.yaml"), ConfigError);
  const std::string chain = writeFile("mlp_chain.yaml",
                                      "format: cassie_irl_mlp_v1\nlayers:\n"
                                      "  - {weights: [[1, 0]], bias: [0], activation: linear}\n"
                                      "  - {weights: [[1, 0]], bias: [0], activation: linear}\n");
  try {
    control::loadPolicyNetwork(chain);
    FAIL() << "no exception";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("layer 1"), std::string::npos) << e.what();
  }
  const std::string act = writeFile("mlp_act.yaml",
                                    "format: cassie_irl_mlp_v1\nlayers:\n"
                                    "  - {weights: [[1]], bias: [0], activation: swish}\n");
  EXPECT_THROW(control::loadPolicyNetwork(act), ConfigError);
  const std::string fmt = writeFile("mlp_fmt.yaml", "format: onnx\nlayers: []\n");
  EXPECT_THROW(control::loadPolicyNetwork(fmt), ConfigError);
}

TEST(MlpNetwork, TruncatedNonFiniteMisShapedAndRaggedFilesAreRefusedWithTheFileAndLayer) {
  // what held under fault injection (issue 20) and must keep holding: each damaged copy of a
  // valid two-layer file is refused with the file's path, and the layer where it is about one
  const std::string good =
      "format: cassie_irl_mlp_v1\nlayers:\n"
      "  - {weights: [[1, 0], [0, 1]], bias: [0, 0], activation: tanh}\n"
      "  - {weights: [[1, 1]], bias: [0], activation: linear}\n";
  ASSERT_NO_THROW(control::loadPolicyNetwork(writeFile("mlp_good.yaml", good)));
  auto expectRefused = [](const std::string& name, const std::string& text, const std::string& fragment) {
    const std::string path = writeFile(name, text);
    try {
      control::loadPolicyNetwork(path);
      ADD_FAILURE() << name << ": accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << name << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << name << ": " << e.what();
    }
  };
  expectRefused("mlp_truncated.yaml", good.substr(0, good.find("  - {weights: [[1, 1]]") + 12), "");
  std::string nan = good;
  nan.replace(nan.find("[0, 1]"), 6, "[nan, 1]");
  expectRefused("mlp_nan.yaml", nan, "layers[0]");
  std::string inf = good;
  inf.replace(inf.find("bias: [0]"), 9, "bias: [.inf]");
  expectRefused("mlp_inf.yaml", inf, "layer 1");
  std::string ragged = good;
  ragged.replace(ragged.find("[0, 1]]"), 7, "[0]]");
  expectRefused("mlp_ragged.yaml", ragged, "layers[0]");
  std::string shape = good;
  shape.replace(shape.find("bias: [0, 0]"), 12, "bias: [0, 0, 0]");
  expectRefused("mlp_shape.yaml", shape, "layer");
}

TEST(PolicyController, ExampleNetworkGivesASmallResidualOnTheStandingTarget) {
  control::ControllerSpec spec;
  spec.mode = "policy";
  spec.policy_file = sim::resolvePath("config/policies/example_mlp.yaml");
  auto controller = control::makeController(spec);
  sim::CassieSim sim{sim::SimConfig{}};
  sim.reset();
  const sim::MotorCommand t = controller->act(sim.sensors());
  const sim::MotorCommand base = sim.standingTarget();
  double largest = 0.0;
  for (std::size_t m = 0; m < model::kNumMotors; ++m) {
    ASSERT_TRUE(std::isfinite(t.q[m]));
    largest = std::max(largest, std::abs(t.q[m] - base.q[m]));
  }
  EXPECT_GT(largest, 0.0);
  EXPECT_LT(largest, 0.05);
}

TEST(PolicyController, RefusesANetworkOfTheWrongShape) {
  const std::string path = writeFile("mlp_shape.yaml",
                                     "format: cassie_irl_mlp_v1\nlayers:\n"
                                     "  - {weights: [[1, 2]], bias: [0], activation: linear}\n");
  control::ControllerSpec spec;
  spec.mode = "policy";
  spec.policy_file = path;
  EXPECT_THROW(control::makeController(spec), ConfigError);
}

TEST(ShippedExpert, MeetsTheBarOnFlatGround) {
  // the bar for config/policies/expert_mlp.yaml, as eval_imitation measures it: 10
  // episodes of 400 control steps, no fall, mean per-step r_I >= 0.75 x 0.9, forward CoM speed
  // within 20 % of the reference's. Guards the expert against changes to the model, the motor
  // model, the reference or the MDP.
  const auto net = cassie_irl::control::loadPolicyNetwork("config/policies/expert_mlp.yaml");
  cassie_irl::env::ImitationEnvConfig ec = cassie_irl::env::loadImitationEnvConfig("config/imitation.yaml");
  ec.seed = 20000;
  cassie_irl::env::ImitationEnv env(ec);
  const double dt = ec.sim.control_steps * env.sim().physicsTimestep();
  const double ref_speed = env.reference().forward_progression / env.reference().period();
  Eigen::VectorXd obs(cassie_irl::env::kObsDim), out(cassie_irl::env::kActDim);
  double reward = 0.0, speed = 0.0;
  long steps = 0;
  int falls = 0;
  for (int e = 0; e < 10; ++e) {
    env.reset(obs.data());
    const double x0 = env.sim().sensors().com_position[0];
    int n = 0;
    for (;;) {
      net->evaluate(obs, out);
      cassie_irl::env::Action a{};
      for (int k = 0; k < cassie_irl::env::kActDim; ++k) a[k] = ec.action_scale * out(k);
      const cassie_irl::env::StepResult r = env.step(a, obs.data());
      reward += r.reward;
      ++n;
      if (r.terminated) ++falls;
      if (r.terminated || r.truncated) break;
    }
    steps += n;
    speed += (env.sim().sensors().com_position[0] - x0) / (n * dt) / 10;
  }
  std::cout << "[expert] falls " << falls << ", mean r_I " << reward / steps << ", speed " << speed
            << " m/s (reference " << ref_speed << ")\n";
  EXPECT_EQ(falls, 0);
  EXPECT_EQ(steps, 4000);
  EXPECT_GE(reward / steps, 0.75 * ec.reward.maximum());
  EXPECT_LE(std::abs(speed - ref_speed), 0.2 * ref_speed);
}
