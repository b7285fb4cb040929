// The policy node's ROS-free parts: the fixed-target controller, the MLP file format, the
// policy controller and the mode factory.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/control/controller_factory.h"
#include "cassie_irl/control/standing_controller.h"
#include "cassie_irl/control/fixed_target_controller.h"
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
  const sim::PdTarget expected = sim.standingTarget();
  control::ControllerSpec spec;
  spec.mode = "hold";
  auto controller = control::makeController(spec);
  EXPECT_EQ(controller->name(), "hold");
  const sim::PdTarget t = controller->act(sim.sensors());
  for (std::size_t m = 0; m < model::kNumMotors; ++m) {
    EXPECT_DOUBLE_EQ(t.q[m], expected.q[m]) << m;
    EXPECT_DOUBLE_EQ(t.kp[m], expected.kp[m]) << m;
    EXPECT_DOUBLE_EQ(t.kd[m], expected.kd[m]) << m;
  }
}

TEST(FixedTargetController, RefusesANonFiniteTarget) {
  sim::PdTarget t = sim::PdTarget::damping();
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
                                      "  - {weights: [[1, 0]], bias: [0]}\n"
                                      "  - {weights: [[1, 0]], bias: [0]}\n");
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

TEST(PolicyController, ExampleNetworkGivesASmallResidualOnTheStandingTarget) {
  control::ControllerSpec spec;
  spec.mode = "policy";
  spec.policy_file = sim::resolvePath("config/policies/example_mlp.yaml");
  auto controller = control::makeController(spec);
  sim::CassieSim sim{sim::SimConfig{}};
  sim.reset();
  const sim::PdTarget t = controller->act(sim.sensors());
  const sim::PdTarget base = sim.standingTarget();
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
                                     "  - {weights: [[1, 2]], bias: [0]}\n");
  control::ControllerSpec spec;
  spec.mode = "policy";
  spec.policy_file = path;
  EXPECT_THROW(control::makeController(spec), ConfigError);
}
