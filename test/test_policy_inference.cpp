// The deployed policy's float32 inference (control/policy_network.h, issue 16 item 5) against the
// double reference (MlpNetwork::evaluateDouble): within 1e-5 on the shipped policies over recorded
// and random observations up to MlpNetwork::kFloatInputRange, the double evaluation itself beyond
// it, all-NaN outputs for a non-finite input; a reward network stays in double.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "cassie_irl/control/policy_network.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;
using control::MlpNetwork;

namespace {

constexpr double kTolerance = 1e-5;

std::unique_ptr<control::PolicyNetwork> load(const std::string& path) {
  return control::loadPolicyNetwork(sim::resolvePath(path));
}

const MlpNetwork& mlp(const std::unique_ptr<control::PolicyNetwork>& p) { return dynamic_cast<const MlpNetwork&>(*p); }

// the largest |evaluate - evaluateDouble| over the inputs
double worstDifference(const MlpNetwork& net, const std::vector<Eigen::VectorXd>& inputs) {
  Eigen::VectorXd fast, ref;
  double worst = 0.0;
  for (const Eigen::VectorXd& x : inputs) {
    net.evaluate(x, fast);
    net.evaluateDouble(x, ref);
    EXPECT_EQ(fast.size(), ref.size());
    EXPECT_TRUE(fast.allFinite());
    worst = std::max(worst, (fast - ref).cwiseAbs().maxCoeff());
  }
  return worst;
}

// observations of the imitation env under the expert: a walk, then a random policy's falls
std::vector<Eigen::VectorXd> recordedObservations() {
  static const std::vector<Eigen::VectorXd> obs = [] {
    const auto expert = load("config/policies/expert_mlp.yaml");
    env::ImitationEnvConfig c = env::loadImitationEnvConfig(sim::resolvePath("config/imitation.yaml"));
    c.seed = 31;
    env::ImitationEnv e(c);
    std::mt19937 rng(5);
    std::normal_distribution<double> noise(0.0, 1.0);
    std::vector<Eigen::VectorXd> v;
    Eigen::VectorXd o(env::kObsDim), out;
    for (int episode = 0; episode < 2; ++episode) {
      e.reset(o.data());
      for (int s = 0; s < 300; ++s) {
        v.push_back(o);
        expert->evaluate(o, out);
        env::Action a{};
        // the second episode: large random actions (falls, fast joints)
        for (int k = 0; k < env::kActDim; ++k) a[k] = c.action_scale * (episode == 0 ? out(k) : 3.0 * noise(rng));
        const env::StepResult r = e.step(a, o.data());
        if (r.terminated || r.truncated) e.reset(o.data());
      }
    }
    return v;
  }();
  return obs;
}

// inputs of n entries, uniform in [-scale, scale]
std::vector<Eigen::VectorXd> uniformInputs(int n, double scale, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-scale, scale);
  std::vector<Eigen::VectorXd> v(static_cast<std::size_t>(count), Eigen::VectorXd(n));
  for (Eigen::VectorXd& x : v) {
    for (int j = 0; j < n; ++j) x[j] = u(rng);
  }
  return v;
}

const char* const kPolicies[] = {"config/policies/expert_mlp.yaml", "config/policies/irl_policy_mlp.yaml",
                                 "config/policies/example_mlp.yaml"};

}  // namespace

TEST(PolicyInference, ShippedPoliciesAreFloatAndMatchDoubleOnRecordedObservations) {
  const std::vector<Eigen::VectorXd> obs = recordedObservations();
  ASSERT_EQ(obs.size(), 600u);
  double largest = 0.0;
  for (const Eigen::VectorXd& o : obs) largest = std::max(largest, o.cwiseAbs().maxCoeff());
  for (const char* path : {kPolicies[0], kPolicies[1]}) {
    const auto net = load(path);
    EXPECT_EQ(mlp(net).precision(), MlpNetwork::Precision::kFloat) << path;
    const double worst = worstDifference(mlp(net), obs);
    std::cout << "[inference] " << path << ": max |float - double| " << worst << " over " << obs.size()
              << " recorded observations (largest |entry| " << largest << ")\n";
    EXPECT_LE(worst, kTolerance) << path;
  }
}

TEST(PolicyInference, ShippedPoliciesMatchDoubleOnRandomInputsUpToTheFloatRange) {
  // recorded observations perturbed entry by entry, and scaled up until their largest entry
  // reaches the float range; independent uniform entries in +-1 (in +-12 for the example's tanh
  // layer). Independent entries far from observations are not covered: in +-5 every entry, the
  // shipped policies differ from double by up to ~3e-5 (control/policy_network.h).
  const double edge = MlpNetwork::kFloatInputRange;
  std::mt19937 rng(23);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Eigen::VectorXd> perturbed, scaled;
  for (const Eigen::VectorXd& o : recordedObservations()) {
    Eigen::VectorXd p = o;
    for (int j = 0; j < p.size(); ++j) p[j] += 0.5 * g(rng);
    perturbed.push_back(p);
    scaled.push_back(o * (0.999 * edge / o.cwiseAbs().maxCoeff()));
  }
  for (const char* path : kPolicies) {
    const auto net = load(path);
    const int n = net->inputSize();
    auto head = [n](std::vector<Eigen::VectorXd> v) {
      for (Eigen::VectorXd& x : v) x = Eigen::VectorXd(x.head(n));
      return v;
    };
    const double worst_perturbed = worstDifference(mlp(net), head(perturbed));
    const double worst_scaled = worstDifference(mlp(net), head(scaled));
    const double uniform = path == kPolicies[2] ? edge : 1.0;
    const double worst_uniform = worstDifference(mlp(net), uniformInputs(n, uniform, 600, 7));
    std::cout << "[inference] " << path << ": max difference " << worst_perturbed << " (perturbed), " << worst_scaled
              << " (scaled to +-" << edge << "), " << worst_uniform << " (uniform +-" << uniform << ")\n";
    EXPECT_LE(worst_perturbed, kTolerance) << path;
    EXPECT_LE(worst_scaled, kTolerance) << path;
    EXPECT_LE(worst_uniform, kTolerance) << path;
  }
}

TEST(PolicyInference, InputsBeyondTheFloatRangeAreEvaluatedInDouble) {
  // saturated tanh outputs: the double evaluation exactly, finite
  for (const char* path : kPolicies) {
    const auto net = load(path);
    Eigen::VectorXd fast, ref;
    for (double scale : {MlpNetwork::kFloatInputRange * 1.01, 1e3, 1e8, 1e200}) {
      for (Eigen::VectorXd x : uniformInputs(net->inputSize(), scale, 20, 11)) {
        x[3] = -scale;  // at least one entry beyond the range
        net->evaluate(x, fast);
        mlp(net).evaluateDouble(x, ref);
        ASSERT_EQ(fast.size(), ref.size());
        for (int k = 0; k < fast.size(); ++k) EXPECT_EQ(fast[k], ref[k]) << path << ", scale " << scale;
      }
    }
  }
  const auto expert = load(kPolicies[0]);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(expert->inputSize(), 1e6), y;
  expert->evaluate(x, y);
  EXPECT_TRUE(y.allFinite());
  EXPECT_LE(y.cwiseAbs().maxCoeff(), 1.0);  // tanh output layer
}

TEST(PolicyInference, ANonFiniteInputGivesAllNanOutputs) {
  // the controllers fall back to the damping command on a non-finite action
  const double bad[] = {std::nan(""), INFINITY, -INFINITY};
  for (const char* path : kPolicies) {
    const auto net = load(path);
    for (double v : bad) {
      for (int j : {0, 17, net->inputSize() - 1}) {
        Eigen::VectorXd x = recordedObservations()[50].head(net->inputSize()), y, ref;
        x[j] = v;
        net->evaluate(x, y);
        ASSERT_EQ(y.size(), net->outputSize());
        for (int k = 0; k < y.size(); ++k) EXPECT_TRUE(std::isnan(y[k])) << path << ", input " << j << " = " << v;
        // (the double reference: NaN in, NaN out; an infinity can saturate a tanh layer to a
        // finite output, which the float evaluation flags instead)
        mlp(net).evaluateDouble(x, ref);
        if (std::isnan(v)) {
          EXPECT_FALSE(ref.allFinite()) << path << ", input " << j;
        }
      }
    }
  }
}

TEST(PolicyInference, OddShapesNormalisationAndEveryActivationMatchDouble) {
  // rows that are not multiples of the panel heights (1, 3, 5, 13, 37, 70), one-layer networks,
  // input normalisation, tanh, relu and linear in every position
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  using A = MlpNetwork::Activation;
  const std::vector<std::vector<int>> shapes = {{7, 1}, {5, 3}, {69, 13, 10}, {20, 37, 70, 5}, {3, 256, 1}};
  for (const std::vector<int>& shape : shapes) {
    for (A act : {A::kTanh, A::kRelu, A::kLinear}) {
      std::vector<MlpNetwork::Layer> layers;
      for (std::size_t i = 0; i + 1 < shape.size(); ++i) {
        MlpNetwork::Layer l;
        l.weights = Eigen::MatrixXd::NullaryExpr(shape[i + 1], shape[i], [&] { return g(rng) / std::sqrt(shape[i]); });
        l.bias = Eigen::VectorXd::NullaryExpr(shape[i + 1], [&] { return 0.1 * g(rng); });
        l.activation = i + 2 == shape.size() ? A::kTanh : act;
        layers.push_back(l);
      }
      if (layers.size() == 1) layers[0].activation = act;
      const int n = shape[0];
      Eigen::VectorXd mean = Eigen::VectorXd::NullaryExpr(n, [&] { return g(rng); });
      Eigen::VectorXd stddev = Eigen::VectorXd::NullaryExpr(n, [&] { return 0.5 + std::abs(g(rng)); });
      const MlpNetwork net(layers, mean, stddev);
      EXPECT_LE(worstDifference(net, uniformInputs(n, 10.0, 200, 13)), kTolerance)
          << "shape " << shape.size() << " layers from " << n;
      const MlpNetwork twin(layers, mean, stddev, MlpNetwork::Precision::kDouble);
      Eigen::VectorXd x = uniformInputs(n, 3.0, 1, 17)[0], a, b;
      twin.evaluate(x, a);
      twin.evaluateDouble(x, b);
      EXPECT_EQ(a, b);
    }
  }
}

TEST(PolicyInference, ARewardNetworkStaysInDouble) {
  const auto reward = load("config/rewards/reward_mlp.yaml");
  EXPECT_EQ(mlp(reward).precision(), MlpNetwork::Precision::kDouble);
  Eigen::VectorXd a, b;
  for (const Eigen::VectorXd& x : uniformInputs(reward->inputSize(), 2.0, 50, 19)) {
    reward->evaluate(x, a);
    mlp(reward).evaluateDouble(x, b);
    EXPECT_EQ(a, b);
  }
}

TEST(PolicyInference, EvaluateIsRepeatableAndKeepsTheOutputVector) {
  // no state carried between calls; out keeps its storage (no allocation after the first call)
  const auto expert = load(kPolicies[0]);
  const std::vector<Eigen::VectorXd> obs = recordedObservations();
  Eigen::VectorXd first, again;
  expert->evaluate(obs[10], first);
  const double* storage = first.data();
  expert->evaluate(obs[200], again);
  expert->evaluate(obs[10], again);
  EXPECT_EQ(first, again);
  expert->evaluate(obs[300], first);
  EXPECT_EQ(first.data(), storage);
}
