// Reward-analysis cost per control step on one core: the locomotion features of a reading, the
// value-decomposition output, and Integrated Gradients with 50 Gauss-Legendre steps — what the
// feature_attribution node does for every state it receives — as attributions per second and
// the ratio to Cassie's 33.3 Hz control rate (the aim is >= 10x real time). Also the offline
// throughput when a whole sequence is attributed in batches.
//
//   bench_attribution [--seconds S] [--mixer qmix|vdn] [--steps N] [--threads T] [--rows R] [--weights softplus|abs]
//                     [--out FILE.yaml]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <random>

#include <torch/torch.h>

#include "bench_record.h"
#include "cassie_irl/analysis/features.h"
#include "cassie_irl/analysis/integrated_gradients.h"
#include "cassie_irl/analysis/value_decomposition.h"
#include "cassie_irl/control/standing_controller.h"
#include "cassie_irl/sim/cassie_sim.h"

using namespace cassie_irl;
using namespace cassie_irl::analysis;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

constexpr double kControlHz = 1.0 / 0.03;  // 60 physics steps of 0.5 ms

}  // namespace

int main(int argc, char** argv) {
  bench::Record record("bench_attribution", argc, argv);
  double budget = 3.0;
  int threads = 1, steps = 50, rows = IgConfig{}.max_batch_rows;
  std::string mixer = "qmix", weights = ValueDecompositionConfig{}.mixing_weights;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--seconds") && i + 1 < argc)
      budget = std::stod(argv[++i]);
    else if (!std::strcmp(argv[i], "--mixer") && i + 1 < argc)
      mixer = argv[++i];
    else if (!std::strcmp(argv[i], "--steps") && i + 1 < argc)
      steps = std::stoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
      threads = std::stoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--rows") && i + 1 < argc)
      rows = std::stoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--weights") && i + 1 < argc)
      weights = argv[++i];
    else {
      std::cerr << "usage: bench_attribution [--seconds S] [--mixer qmix|vdn] [--steps N] [--threads T] [--rows R] "
                   "[--weights softplus|abs] [--out FILE.yaml]\n";
      return 1;
    }
  }
  torch::set_num_threads(threads);

  // readings of Cassie balancing under the standing controller and pushed at the pelvis every
  // 0.6 s (real contact wrenches, CoM and momentum that vary), with a random action
  sim::SimConfig sc = sim::loadSimConfig("config/sim.yaml");
  sc.start_on_gantry = false;
  sim::CassieSim sim(sc);
  sim.reset();
  control::StandingController stand;
  std::vector<sim::SensorSnapshot> readings;
  std::vector<MotorAction> actions;
  std::mt19937_64 rng(0);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::uniform_real_distribution<double> push(-40.0, 40.0);
  const int pelvis = sim.index().pelvis_body;
  for (int i = 0; i < 400; ++i) {
    mjtNum* f = sim.data()->xfrc_applied + 6 * pelvis;
    const bool pushing = i % 20 < 3;  // 90 ms pushes of up to 40 N
    f[0] = pushing ? push(rng) : 0.0;
    f[1] = pushing ? push(rng) : 0.0;
    sim.setTarget(stand.act(sim.sensors()));
    if (sim.stepControl() != sim::StepStatus::kOk) break;
    readings.push_back(sim.sensors());
    MotorAction a{};
    for (double& v : a) v = noise(rng);
    actions.push_back(a);
  }

  FeatureSet features;
  ValueDecompositionConfig vc;
  vc.mixer = parseMixerType(mixer);
  vc.mixing_weights = weights;
  ValueDecomposition model(features.groups(), vc);
  // standardisation and weights from a fit to a synthetic reward, sum_j c_j tanh(z_j) of the
  // standardised features z (the timing does not depend on the weights; the fit gives the model
  // a realistic output range for the completeness figures)
  const int dim = features.dim();
  std::vector<double> x_all;
  for (std::size_t i = 0; i < readings.size(); ++i) {
    const std::vector<double> x = features.compute(readings[i], actions[i]);
    x_all.insert(x_all.end(), x.begin(), x.end());
  }
  const int samples = static_cast<int>(readings.size());
  std::vector<double> mean(dim, 0.0), sd(dim, 0.0), c(dim);
  for (int i = 0; i < samples; ++i)
    for (int j = 0; j < dim; ++j) mean[j] += x_all[i * dim + j] / samples;
  for (int i = 0; i < samples; ++i)
    for (int j = 0; j < dim; ++j) sd[j] += std::pow(x_all[i * dim + j] - mean[j], 2) / samples;
  for (int j = 0; j < dim; ++j) sd[j] = sd[j] > 1e-12 ? std::sqrt(sd[j]) : 1.0, c[j] = noise(rng) * 20.0;
  std::vector<double> y_all(samples, 0.0);
  for (int i = 0; i < samples; ++i)
    for (int j = 0; j < dim; ++j) y_all[i] += c[j] * std::tanh((x_all[i * dim + j] - mean[j]) / sd[j]);
  FitConfig fc;
  fc.epochs = 30;
  fc.batch = 64;
  fc.torch_threads = threads;
  const FitReport fit = model.fit(x_all, y_all, fc);
  IgConfig ig;
  ig.steps = steps;
  ig.max_batch_rows = rows;

  std::cout << "bench_attribution: " << features.dim() << " features in " << features.groups().size() << " groups, "
            << toString(vc.mixer) << " mixer ("
            << (vc.mixer == MixerType::kQmix ? vc.mixing_weights + " weights, " : "") << "utilities "
            << vc.utility_hidden[0] << "x" << vc.utility_hidden[1] << ", embed " << vc.embed << ", hypernet "
            << vc.hypernet_hidden << "), IG " << steps << " Gauss-Legendre steps, " << threads << " torch thread(s)\n"
            << std::fixed << std::setprecision(3) << "  model fitted on " << samples
            << " readings of a pushed standing "
            << "robot: held-out R^2 " << fit.holdout.r2 << "\n";

  // per-step cost of each stage, then the whole chain as the node runs it
  auto time = [&](auto&& body) {
    for (int i = 0; i < 20; ++i) body(i);  // warm-up
    int n = 0;
    const auto t0 = Clock::now();
    while (seconds(t0) < budget / 4) body(n++);
    return seconds(t0) / n;
  };
  std::vector<double> x(features.dim());
  const double t_features =
      time([&](int i) { features.compute(readings[i % readings.size()], actions[i % actions.size()], x.data()); });
  const double t_forward = time([&](int) { model.evaluate(x); });
  const double t_ig = time([&](int) { integratedGradients(model, x, ig); });
  const double t_chain = time([&](int i) {
    features.compute(readings[i % readings.size()], actions[i % actions.size()], x.data());
    integratedGradients(model, x, ig);
  });
  std::cout << std::setprecision(1) << "  features            " << 1e6 * t_features << " us\n"
            << "  model forward       " << 1e6 * t_forward << " us\n"
            << "  IG (incl. F(x), F(x'))  " << 1e6 * t_ig << " us\n"
            << "  per step (features + IG)  " << 1e6 * t_chain << " us\n";
  const double rate = 1.0 / t_chain;
  std::cout << std::setprecision(0) << "live: " << rate << " attributions/s = " << std::setprecision(1)
            << rate / kControlHz << "x real time at 33.3 Hz (aim >= 10x)\n";
  record.note("model", mixer + " mixer, " + weights + " weights, " + std::to_string(steps) + " IG steps, " +
                           std::to_string(threads) + " thread(s)");
  record.figure("features_us", 1e6 * t_features, "us");
  record.figure("model_forward_us", 1e6 * t_forward, "us");
  record.figure("ig_us", 1e6 * t_ig, "us (F(x) and F(x') included)");
  record.figure("per_step_us", 1e6 * t_chain, "us (features + IG)");
  record.figure("live_attributions_per_s", rate, "attributions/s");
  record.figure("live_times_real_time", rate / kControlHz, "x real time at 33.3 Hz (aim >= 10)");

  // offline: a recorded sequence attributed in one call (in passes of max_batch_rows rows)
  const double t_batch = time([&](int) { integratedGradients(model, x_all, ig); }) / readings.size();
  std::cout << std::setprecision(0) << "offline (" << readings.size() << " readings per call): " << 1.0 / t_batch
            << " attributions/s = " << std::setprecision(1) << 1.0 / t_batch / kControlHz << "x real time\n";
  record.figure("offline_attributions_per_s", 1.0 / t_batch, "attributions/s");

  // completeness over the recorded readings: |delta| / |F(x) - F(x')| for both baselines
  for (const bool mean_baseline : {false, true}) {
    IgConfig c = ig;
    if (mean_baseline) c.baseline = model.featureMean();
    const Attributions a = integratedGradients(model, x_all, c);
    std::vector<double> rel;
    for (int i = 0; i < a.samples; ++i) {
      rel.push_back(std::abs(a.delta[i]) / std::max(1e-12, std::abs(a.output[i] - a.baseline_output[i])));
    }
    std::sort(rel.begin(), rel.end());
    std::cout << std::scientific << std::setprecision(1) << "completeness, " << (mean_baseline ? "mean" : "zero")
              << " baseline: |delta| / |F(x) - F(x')| median " << rel[rel.size() / 2] << ", 90th percentile "
              << rel[rel.size() * 9 / 10] << ", max " << rel.back() << std::fixed << "\n";
    const std::string key = std::string("completeness_") + (mean_baseline ? "mean" : "zero") + "_baseline_";
    record.figure(key + "median", rel[rel.size() / 2], "|delta| / |F(x) - F(x')|");
    record.figure(key + "max", rel.back(), "|delta| / |F(x) - F(x')|");
  }
  return record.write() ? 0 : 1;
}
