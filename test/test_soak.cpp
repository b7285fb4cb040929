// scripts/soak.sh for two minutes (the README's soak is the hour of the same script): the realtime
// graph - sim_bridge at 2 kHz, the expert, reward_net, feature_attribution, a bag recording - keeps
// its rates, answers its states, and its processes' memory stays flat after the warm-up.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

TEST(Soak, TheRealtimeGraphKeepsItsRatesAndItsMemoryForTwoMinutes) {
  const std::string out = testing::TempDir() + "/cassie_irl_soak";
  const std::string command = "rm -rf " + out + " && scripts/soak.sh --seconds 120 --out " + out + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  ASSERT_TRUE(pipe) << command;
  std::string log;
  std::array<char, 512> buf{};
  while (fgets(buf.data(), buf.size(), pipe.get())) {
    log += buf.data();
    std::cout << buf.data() << std::flush;
  }
  ASSERT_EQ(pclose(pipe.release()), 0) << log;
  const YAML::Node s = YAML::LoadFile(out + "/summary.yaml");
  EXPECT_GE(s["seconds"].as<double>(), 110.0);
  // every process of the graph ran to the end, and its memory after the warm-up stayed flat (a
  // leak of one allocation per step - 4000 steps - would show as megabytes)
  for (const char* node :
       {"/cassie/sim_bridge", "/cassie/policy", "/cassie/reward_net", "/cassie/feature_attribution", "/record_walk"}) {
    const YAML::Node n = s["nodes"][node];
    ASSERT_TRUE(n && n["seen"].as<bool>()) << node << " was not running";
    EXPECT_LT(n["growth_mb"].as<double>(), 4.0) << node;
  }
  // the state stream at its 33.3 Hz (the README's hour: within 1 %; here 2 % for a loaded CI
  // machine), every state rewarded and explained, nearly every one answered by the policy
  const double state_hz = s["streams"]["state"]["mean_hz"].as<double>();
  EXPECT_LT(std::abs(s["state_rate_error_pct"].as<double>()), 2.0);
  EXPECT_GT(s["streams"]["reward"]["mean_hz"].as<double>(), 0.97 * state_hz);
  EXPECT_GT(s["streams"]["attribution"]["mean_hz"].as<double>(), 0.97 * state_hz);
  const YAML::Node b = s["sim_bridge"];
  ASSERT_TRUE(b) << "no BridgeStats from sim_bridge";
  // sim_bridge's own count (the README's quiet hour: none of 120 166); 2 % here for a loaded machine
  EXPECT_GT(b["states_in_windows"].as<double>(), 3000.0);
  EXPECT_LE(b["states_unanswered"].as<double>(), 0.02 * b["states_in_windows"].as<double>());
  EXPECT_EQ(b["rejected_targets"].as<int>(), 0);
  EXPECT_EQ(b["foreign_targets"].as<int>(), 0);
  // and the bag's: every recorded state with its recorded answer, counted again
  const YAML::Node bag = s["bag_check"];
  ASSERT_TRUE(bag) << "scripts/soak_bag_check.py added no figures";
  EXPECT_GT(bag["checked"].as<double>(), 3000.0);
  EXPECT_LE(bag["unanswered"].as<double>(), 0.02 * bag["checked"].as<double>());
}
