// The deployed policy's inference: control::MlpNetwork::evaluate (float32, the policy node's
// path) against evaluateDouble (the double reference, the evaluation before issue 16), one call
// at a time on observations recorded by running the policy in the imitation env: microseconds per
// call (median and p99 over all calls), their ratio, and the largest output difference.
//
//   bench_policy [policy_mlp.yaml] [--steps N] [--repeats R] [--out FILE.yaml]
//   (default config/policies/expert_mlp.yaml, 400 recorded steps, each evaluated 200 times)
#include <algorithm>
#include <chrono>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "bench_record.h"
#include "cassie_irl/control/policy_network.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;
using Clock = std::chrono::steady_clock;

namespace {

// the imitation env's observations under the policy (a new episode after a fall or the last step)
std::vector<Eigen::VectorXd> recordObservations(const control::MlpNetwork& net, double action_scale, int steps) {
  env::ImitationEnvConfig c = env::loadImitationEnvConfig(sim::resolvePath("config/imitation.yaml"));
  c.seed = 20000;
  env::ImitationEnv e(c);
  std::vector<Eigen::VectorXd> obs;
  Eigen::VectorXd o(env::kObsDim), out;
  e.reset(o.data());
  for (int s = 0; s < steps; ++s) {
    obs.push_back(o);
    net.evaluateDouble(o, out);
    env::Action a{};
    for (int k = 0; k < env::kActDim; ++k) a[k] = action_scale * out(k);
    const env::StepResult r = e.step(a, o.data());
    if (r.terminated || r.truncated) e.reset(o.data());
  }
  return obs;
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

}  // namespace

int main(int argc, char** argv) {
  bench::Record record("bench_policy", argc, argv);
  std::string path = "config/policies/expert_mlp.yaml";
  int steps = 400, repeats = 200;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--steps") && i + 1 < argc)
      steps = std::stoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc)
      repeats = std::stoi(argv[++i]);
    else if (argv[i][0] != '-')
      path = argv[i];
    else {
      std::cerr << "usage: bench_policy [policy_mlp.yaml] [--steps N] [--repeats R] [--out FILE.yaml]\n";
      return 1;
    }
  }
  const std::string file = sim::resolvePath(path);
  const control::ImitationPolicyFile policy = control::loadImitationPolicyFile(file, env::kObsDim, env::kActDim);
  const auto* net = dynamic_cast<const control::MlpNetwork*>(policy.network.get());
  if (!net) {
    std::cerr << "bench_policy: '" << file << "' is not a cassie_irl_mlp_v1 MLP\n";
    return 1;
  }
  const std::vector<Eigen::VectorXd> obs = recordObservations(*net, policy.action_scale, steps);

  // old and new call by call, alternating, so both see the same machine
  std::vector<double> t_old, t_new;
  t_old.reserve(obs.size() * static_cast<std::size_t>(repeats));
  t_new.reserve(obs.size() * static_cast<std::size_t>(repeats));
  Eigen::VectorXd y_old, y_new;
  double max_diff = 0.0;
  for (int r = 0; r < repeats; ++r) {
    for (const Eigen::VectorXd& o : obs) {
      const auto t0 = Clock::now();
      net->evaluateDouble(o, y_old);
      const auto t1 = Clock::now();
      net->evaluate(o, y_new);
      const auto t2 = Clock::now();
      t_old.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      t_new.push_back(std::chrono::duration<double, std::micro>(t2 - t1).count());
      max_diff = std::max(max_diff, (y_new - y_old).cwiseAbs().maxCoeff());
    }
  }
  const double old_med = quantile(t_old, 0.5), new_med = quantile(t_new, 0.5);
  std::cout << "bench_policy: " << file << " (" << net->describe() << "), " << obs.size() << " recorded observations x "
            << repeats << " = " << t_new.size() << " calls each\n"
            << std::fixed << std::setprecision(2) << "  double (evaluateDouble, reference): median " << old_med
            << " us, p99 " << quantile(t_old, 0.99) << " us\n"
            << "  float32 (evaluate, deployed):       median " << new_med << " us, p99 " << quantile(t_new, 0.99)
            << " us\n"
            << "  ratio (median double / float32): " << old_med / new_med << "x\n"
            << std::scientific << std::setprecision(2) << "  max |output difference|: " << max_diff
            << (max_diff <= 1e-5 ? " (within 1e-5)" : " (OVER 1e-5)") << "\n";
  record.note("policy", file + " (" + net->describe() + ")");
  record.figure("calls", static_cast<double>(t_new.size()), "calls per variant");
  record.figure("double_median_us", old_med, "us");
  record.figure("double_p99_us", quantile(t_old, 0.99), "us");
  record.figure("float32_median_us", new_med, "us");
  record.figure("float32_p99_us", quantile(t_new, 0.99), "us");
  record.figure("ratio_double_over_float32", old_med / new_med, "x");
  record.figure("max_output_difference", max_diff, "absolute (aim <= 1e-5)");
  if (!record.write()) return 1;
  return max_diff <= 1e-5 ? 0 : 2;
}
