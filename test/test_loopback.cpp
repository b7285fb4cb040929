// scripts/check_loopback.sh on the built graph: after setup.bash every listening socket of the
// master, rosout, roslaunch, sim_bridge and policy is on loopback; CASSIE_IRL_NETWORK=open and an
// explicit non-loopback ROS_IP open it again (the check sees all-interfaces sockets, so it can fail).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <utility>

namespace {

// exit status and output of scripts/check_loopback.sh with these options
std::pair<int, std::string> checkLoopback(const std::string& options) {
  const std::string command = "scripts/check_loopback.sh " + options + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 512> buf{};
  while (pipe && fgets(buf.data(), buf.size(), pipe.get())) {
    out += buf.data();
    std::cout << buf.data() << std::flush;
  }
  const int status = pclose(pipe.release());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace

TEST(Loopback, AfterSetupBashEveryListeningSocketOfTheGraphIsOnLoopback) {
  const auto [rc, out] = checkLoopback("--expect closed");
  EXPECT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("ROS_IP=127.0.0.1"), std::string::npos) << "the env hook did not set ROS_IP: " << out;
  EXPECT_NE(out.find("PASS, all"), std::string::npos) << out;
  EXPECT_EQ(out.find("OPEN "), std::string::npos) << out;
}

TEST(Loopback, TheOptOutOpensTheGraph) {
  const auto [rc, out] = checkLoopback("--network open --expect open");
  EXPECT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("ROS_IP=<unset>"), std::string::npos) << out;
  EXPECT_NE(out.find("OPEN "), std::string::npos) << out;
}

TEST(Loopback, AnExplicitRosIpStillServesOtherHosts) {
  const auto [rc, out] = checkLoopback("--ros-ip auto --expect open");
  if (rc == 77) GTEST_SKIP() << "no non-loopback IPv4 address on this host";
  EXPECT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("OPEN "), std::string::npos) << out;
}
