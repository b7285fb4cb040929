// scripts/fault_injection.sh end to end on the built train_sac: random SIGKILLs, SIGKILL at each
// rename of the first checkpoints, SIGTERM, a file-size limit, a full disk and a read-only folder
// (the last two skipped by the script where mount is not allowed). Every case must hold.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <tuple>
#include <utility>

TEST(FaultInjection, TrainingSurvivesKillsFullDisksAndFileSizeLimits) {
  const std::string command =
      std::string("scripts/fault_injection.sh --bin ") + CASSIE_IRL_BIN_DIR + " --kills 3 --seed 1 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  ASSERT_TRUE(pipe) << command;
  std::string out;
  std::array<char, 512> buf{};
  while (fgets(buf.data(), buf.size(), pipe.get())) {
    out += buf.data();
    std::cout << buf.data() << std::flush;  // one line per case as it ends
  }
  const int status = pclose(pipe.release());
  EXPECT_EQ(status, 0) << out;
  EXPECT_EQ(out.find("FAIL"), std::string::npos) << out;
  EXPECT_NE(out.find("0 failure(s)"), std::string::npos) << out;
}

namespace {
// exit status and output of a shell command
std::pair<int, std::string> runCommand(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen((command + " 2>&1").c_str(), "r"), pclose);
  std::string out;
  std::array<char, 512> buf{};
  while (pipe && fgets(buf.data(), buf.size(), pipe.get())) out += buf.data();
  const int status = pclose(pipe.release());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}
}  // namespace

TEST(FaultInjection, AppsRefuseMisspeltTopLevelKeysWithTheFile) {
  const std::string bin = CASSIE_IRL_BIN_DIR;
  const std::string sac = testing::TempDir() + "/cassie_irl_misspelt_sac.yaml";
  std::ofstream(sac) << "env: pendulum\nnum_env: 2\n";
  auto [rc, out] = runCommand(bin + "/train_sac " + sac + " --out " + testing::TempDir() + "/cassie_irl_misspelt_out");
  EXPECT_EQ(rc, 1) << out;
  EXPECT_NE(out.find("num_env"), std::string::npos) << out;
  EXPECT_NE(out.find("num_envs"), std::string::npos) << "the key it probably meant: " << out;
  EXPECT_NE(out.find(sac), std::string::npos) << out;
  const std::string run = testing::TempDir() + "/cassie_irl_misspelt_run.yaml";
  std::ofstream(run) << "controller: stand\npushes: [{time: 1.0, forse: [0, 30, 0]}]\n";
  std::tie(rc, out) = runCommand(bin + "/cassie_run " + run);
  EXPECT_EQ(rc, 1) << out;
  EXPECT_NE(out.find("pushes[0].forse"), std::string::npos) << out;
}
