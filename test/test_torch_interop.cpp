// scripts/torch_interop.py against the C++ side: the project's networks exported to TorchScript
// and run by LibTorch agree with MlpNetwork's own evaluation of the same YAML; a model built in
// PyTorch and imported agrees with its torch outputs when loaded by loadPolicyNetwork /
// loadImitationPolicyFile; an import of a state_dict whose shapes do not chain is refused, naming
// the key. Needs /usr/bin/python3 with torch (Debian's python3-torch); skipped without it. Runs
// with the package root as working directory (the scripts and config paths are relative).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <torch/script.h>
#include <unistd.h>

#include <Eigen/Core>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cassie_irl/control/policy_network.h"

namespace {

namespace fs = std::filesystem;
using cassie_irl::control::loadImitationPolicyFile;
using cassie_irl::control::loadPolicyNetwork;
using cassie_irl::control::PolicyNetwork;

const char* const kPython = "/usr/bin/python3";
const char* const kScript = "scripts/torch_interop.py";
constexpr double kTolerance = 1e-5;  // float32 TorchScript against the double Eigen evaluation

bool torchAvailable() {
  static const bool ok = std::system((std::string(kPython) + " -c 'import torch' > /dev/null 2>&1").c_str()) == 0;
  return ok;
}

// runs a shell command with stdout and stderr to `log`; the exit status (-1 when it did not run)
int run(const std::string& command, const fs::path& log) {
  const int status = std::system((command + " > '" + log.string() + "' 2>&1").c_str());
  if (status == -1 || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

std::string readText(const fs::path& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// rows of numbers; a first line that does not start like a number is a header and skipped
std::vector<std::vector<double>> readCsv(const fs::path& path) {
  std::ifstream f(path);
  std::vector<std::vector<double>> rows;
  std::string line;
  bool first = true;
  while (std::getline(f, line)) {
    if (line.empty()) continue;
    if (first &&
        !(std::isdigit(static_cast<unsigned char>(line[0])) || line[0] == '-' || line[0] == '+' || line[0] == '.')) {
      first = false;
      continue;
    }
    first = false;
    std::vector<double> row;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::strtod(cell.c_str(), nullptr));
    rows.push_back(std::move(row));
  }
  return rows;
}

class TorchInterop : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!torchAvailable()) {
      GTEST_SKIP() << kPython << " cannot import torch (Debian: apt-get install python3-torch); "
                   << "the PyTorch interop is not tested";
    }
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("cassie_irl_torch_interop_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) {
      std::error_code ec;
      fs::remove_all(dir_, ec);
    }
  }

  // `torch_interop.py ARGS`, output to dir_/LOG_NAME; the exit status
  int interop(const std::string& args, const std::string& log_name) {
    return run(std::string(kPython) + " " + kScript + " " + args, dir_ / log_name);
  }

  // exports `yaml` to TorchScript, then compares LibTorch's output with MlpNetwork::evaluate on
  // `samples` seeded random inputs in [-1, 1] (rounded to float, both sides get the same)
  void compareExport(const std::string& yaml, const std::string& name, int samples, torch::jit::Module* module_out,
                     std::string* meta_out) {
    const fs::path pt = dir_ / (name + ".pt");
    ASSERT_EQ(interop("export " + yaml + " " + pt.string(), name + "_export.log"), 0)
        << readText(dir_ / (name + "_export.log"));
    ASSERT_TRUE(fs::exists(pt));
    const std::unique_ptr<PolicyNetwork> net = loadPolicyNetwork(yaml);
    torch::jit::ExtraFilesMap extra{{"meta.yaml", ""}};
    torch::jit::Module module = torch::jit::load(pt.string(), c10::nullopt, extra);
    module.eval();
    const int n = net->inputSize();
    const int m = net->outputSize();
    std::mt19937 rng(20240611u);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    torch::Tensor x = torch::empty({samples, n}, torch::kFloat32);
    auto xa = x.accessor<float, 2>();
    for (int i = 0; i < samples; ++i) {
      for (int j = 0; j < n; ++j) xa[i][j] = u(rng);
    }
    torch::Tensor y;
    {
      at::NoGradGuard no_grad;
      y = module.forward({x}).toTensor();
    }
    ASSERT_EQ(y.scalar_type(), torch::kFloat32);
    ASSERT_EQ(y.dim(), 2);
    ASSERT_EQ(y.size(0), samples);
    ASSERT_EQ(y.size(1), m);
    y = y.to(torch::kFloat64).contiguous();
    auto ya = y.accessor<double, 2>();
    Eigen::VectorXd in(n), out;
    double worst = 0.0;
    for (int i = 0; i < samples; ++i) {
      for (int j = 0; j < n; ++j) in[j] = static_cast<double>(xa[i][j]);
      net->evaluate(in, out);
      for (int k = 0; k < m; ++k) {
        const double d = std::abs(ya[i][k] - out[k]);
        EXPECT_LE(d, kTolerance) << yaml << ": sample " << i << ", output " << k << ": torch " << ya[i][k] << ", Eigen "
                                 << out[k];
        worst = std::max(worst, d);
      }
    }
    std::cout << "[ info     ] " << yaml << " (" << net->describe() << "): worst |TorchScript "
              << "float32 - Eigen| over " << samples << " inputs " << worst << std::endl;
    *module_out = module;
    *meta_out = extra["meta.yaml"];
  }

  fs::path dir_;
};

TEST_F(TorchInterop, ExportedPolicyMatchesEigen) {
  torch::jit::Module module;
  std::string meta;
  ASSERT_NO_FATAL_FAILURE(compareExport("config/policies/expert_mlp.yaml", "expert", 50, &module, &meta));
  ASSERT_TRUE(module.hasattr("action_scale"));
  EXPECT_DOUBLE_EQ(module.attr("action_scale").toDouble(), 0.25);
  EXPECT_EQ(module.attr("input_size").toInt(), 69);
  EXPECT_EQ(module.attr("output_size").toInt(), 10);
  EXPECT_NE(module.attr("meta_yaml").toStringRef().find("action_scale: 0.25"), std::string::npos);
  EXPECT_NE(meta.find("action_scale: 0.25"), std::string::npos) << meta;
  EXPECT_NE(meta.find("trained_by:"), std::string::npos) << meta;
  // the script's own check agrees (exit status 0 within 1e-5)
  EXPECT_EQ(
      interop("check config/policies/expert_mlp.yaml " + (dir_ / "expert.pt").string() + " --samples 50", "check.log"),
      0)
      << readText(dir_ / "check.log");
}

TEST_F(TorchInterop, ExportedRewardMatchesEigen) {
  torch::jit::Module module;
  std::string meta;
  ASSERT_NO_FATAL_FAILURE(compareExport("config/rewards/reward_mlp.yaml", "reward", 50, &module, &meta));
  ASSERT_TRUE(module.hasattr("kind"));
  EXPECT_EQ(module.attr("kind").toStringRef(), "reward");
  EXPECT_EQ(module.attr("input").toStringRef(), "state_action");
  EXPECT_EQ(module.attr("obs_dim").toInt(), 69);
  EXPECT_EQ(module.attr("act_dim").toInt(), 10);
  EXPECT_EQ(module.attr("version").toInt(), 9);
  EXPECT_NE(meta.find("kind: reward"), std::string::npos) << meta;
}

TEST_F(TorchInterop, ImportedTorchModelMatchesTorch) {
  // a model trained in PyTorch: a seeded random MLP, its state_dict, its outputs on fixed inputs
  const fs::path snippet = dir_ / "make_model.py";
  {
    std::ofstream f(snippet);
    f << "import sys\n"
         "import torch\n"
         "from torch import nn\n"
         "out = sys.argv[1]\n"
         "torch.manual_seed(1234)\n"
         "model = nn.Sequential(nn.Linear(69, 32), nn.Tanh(), nn.Linear(32, 32), nn.ReLU(),\n"
         "                      nn.Linear(32, 10)).eval()\n"
         "torch.save(model.state_dict(), out + '/model_sd.pt')\n"
         "x = torch.rand(40, 69, generator=torch.Generator().manual_seed(7)) * 4.0 - 2.0\n"
         "with torch.no_grad():\n"
         "    y = model(x)\n"
         "with open(out + '/model_io.csv', 'w') as f:\n"
         "    for xi, yi in zip(x.tolist(), y.tolist()):\n"
         "        f.write(','.join(repr(v) for v in xi + yi) + '\\n')\n";
  }
  ASSERT_EQ(run(std::string(kPython) + " " + snippet.string() + " " + dir_.string(), dir_ / "make_model.log"), 0)
      << readText(dir_ / "make_model.log");
  const fs::path yaml = dir_ / "model.yaml";
  ASSERT_EQ(interop("import " + (dir_ / "model_sd.pt").string() + " " + yaml.string() +
                        " --activations tanh,relu,linear --action-scale 0.25",
                    "import.log"),
            0)
      << readText(dir_ / "import.log");

  const std::unique_ptr<PolicyNetwork> net = loadPolicyNetwork(yaml.string());
  EXPECT_EQ(net->describe(), "mlp 69->32->32->10");
  const auto rows = readCsv(dir_ / "model_io.csv");
  ASSERT_EQ(rows.size(), 40u);
  Eigen::VectorXd in(69), out;
  double worst = 0.0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 79u) << "row " << i;
    for (int j = 0; j < 69; ++j) in[j] = rows[i][static_cast<std::size_t>(j)];
    net->evaluate(in, out);
    for (int k = 0; k < 10; ++k) {
      const double torch_out = rows[i][static_cast<std::size_t>(69 + k)];
      const double d = std::abs(out[k] - torch_out);
      EXPECT_LE(d, kTolerance) << "sample " << i << ", output " << k << ": torch " << torch_out << ", Eigen " << out[k];
      worst = std::max(worst, d);
    }
  }
  std::cout << "[ info     ] imported torch MLP: worst |Eigen - torch float32| over " << rows.size() << " inputs "
            << worst << std::endl;

  // a deployable policy: action_scale kept, the reference-tracking MDP's sizes
  const auto policy = loadImitationPolicyFile(yaml.string(), 69, 10);
  EXPECT_DOUBLE_EQ(policy.action_scale, 0.25);
  EXPECT_EQ(policy.network->inputSize(), 69);
  EXPECT_EQ(policy.network->outputSize(), 10);
}

TEST_F(TorchInterop, ImportRefusesShapesThatDoNotChain) {
  const fs::path snippet = dir_ / "make_bad.py";
  {
    std::ofstream f(snippet);
    f << "import sys\n"
         "import torch\n"
         "from torch import nn\n"
         "torch.manual_seed(0)\n"
         "bad = nn.Sequential(nn.Linear(69, 32), nn.Tanh(), nn.Linear(31, 10))\n"
         "torch.save(bad.state_dict(), sys.argv[1] + '/bad_sd.pt')\n";
  }
  ASSERT_EQ(run(std::string(kPython) + " " + snippet.string() + " " + dir_.string(), dir_ / "make_bad.log"), 0)
      << readText(dir_ / "make_bad.log");
  const fs::path yaml = dir_ / "bad.yaml";
  const int status = interop(
      "import " + (dir_ / "bad_sd.pt").string() + " " + yaml.string() + " --activations tanh,linear", "import_bad.log");
  const std::string log = readText(dir_ / "import_bad.log");
  EXPECT_NE(status, 0) << log;
  EXPECT_NE(log.find("2.weight"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(yaml));
}

TEST_F(TorchInterop, ProbeOfTheYamlMatchesEigen) {
  // write-probe: numpy float64 outputs of the YAML, which Eigen reproduces to rounding
  const fs::path probe = dir_ / "probe.csv";
  ASSERT_EQ(
      interop("write-probe config/rewards/reward_mlp.yaml " + probe.string() + " --samples 20 --seed 3", "probe.log"),
      0)
      << readText(dir_ / "probe.log");
  const std::unique_ptr<PolicyNetwork> net = loadPolicyNetwork("config/rewards/reward_mlp.yaml");
  const auto rows = readCsv(probe);
  ASSERT_EQ(rows.size(), 20u);
  const int n = net->inputSize();
  Eigen::VectorXd in(n), out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), static_cast<std::size_t>(n + 1));
    for (int j = 0; j < n; ++j) in[j] = rows[i][static_cast<std::size_t>(j)];
    net->evaluate(in, out);
    EXPECT_NEAR(out[0], rows[i][static_cast<std::size_t>(n)], 1e-9) << "sample " << i;
  }
}

}  // namespace
