#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;
using namespace cassie_irl::sim;

TEST(SimConfig, ShippedFileLoadsAndReportsEveryValue) {
  std::ostringstream log;
  const SimConfig c = loadSimConfig("config/sim.yaml", &log);
  EXPECT_EQ(c.control_steps, 60);
  EXPECT_EQ(c.terrain, "flat");
  EXPECT_NE(log.str().find("motor.delay_steps: 6"), std::string::npos) << log.str();
}

TEST(SimConfig, DefaultsAreMarked) {
  const std::string path = "/tmp/cassie_irl_test_sim.yaml";
  std::ofstream(path) << "control_steps: 50\n";
  std::ostringstream log;
  const SimConfig c = loadSimConfig(path, &log);
  EXPECT_EQ(c.control_steps, 50);
  EXPECT_NE(log.str().find("terrain.name: flat  (default)"), std::string::npos) << log.str();
  EXPECT_EQ(log.str().find("control_steps: 50  (default)"), std::string::npos);
}

TEST(SimConfig, BadFilesNameTheProblem) {
  const std::string path = "/tmp/cassie_irl_test_bad.yaml";
  EXPECT_THROW(loadSimConfig("/nonexistent.yaml"), ConfigError);
  std::ofstream(path) << "control_steps: [1, 2\n";
  EXPECT_THROW(loadSimConfig(path), ConfigError);
  std::ofstream(path) << "control_steps: lots\n";
  try {
    loadSimConfig(path);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("control_steps"), std::string::npos);
  }
  std::ofstream(path) << "terrain:\n  name: lava\n";
  EXPECT_THROW(loadSimConfig(path), ConfigError);
  std::ofstream(path) << "control_steps: 0\n";
  EXPECT_THROW(loadSimConfig(path), ConfigError);
}
