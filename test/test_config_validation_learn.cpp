// The learners' config loaders (SAC, IPMD, learner, stage two) refuse misspelt keys and values out
// of range, naming the file, the key and the valid range or keys; every shipped training config
// still loads.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <functional>
#include <sstream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/rl/imitation_irl.h"
#include "cassie_irl/rl/ipmd.h"
#include "cassie_irl/rl/learner.h"
#include "cassie_irl/rl/sac.h"
#include "config_error_message.h"

using namespace cassie_irl;
using testing_util::contains;
using testing_util::messageOf;

namespace {

// config/ipmd_cassie.yaml (which holds sac:, ipmd: and learner:) with one line replaced
std::string ipmdWith(const std::string& old_line, const std::string& new_line) {
  std::ifstream in("config/ipmd_cassie.yaml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const auto at = text.find(old_line);
  EXPECT_NE(at, std::string::npos) << old_line;
  if (at != std::string::npos) text.replace(at, old_line.size(), new_line);
  const std::string path = "/tmp/cassie_irl_test_cfgval_learn_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(LearnConfigValidation, OutOfRangeValuesAreRefusedWithFileKeyAndRange) {
  struct Case {
    std::string old_line, new_line, key;
    std::function<void(const std::string&)> load;
  };
  auto sac = [](const std::string& p) { rl::loadSacConfig(p); };
  auto ipmd = [](const std::string& p) { rl::loadIpmdConfig(p); };
  auto learner = [](const std::string& p) { rl::loadLearnerConfig(p); };
  const std::vector<Case> cases = {
      {"lr_policy: 3.0e-4", "lr_policy: .nan", "sac.lr_policy", sac},
      {"lr_critic: 3.0e-4", "lr_critic: -1", "sac.lr_critic", sac},
      {"init_alpha: 0.2", "init_alpha: .inf", "sac.init_alpha", sac},
      {"lr_reward: 3.0e-5", "lr_reward: .inf", "ipmd.lr_reward", ipmd},
      {"reward_l2: 0.05", "reward_l2: -0.05", "ipmd.reward_l2", ipmd},
      {"log_every: 4000", "log_every: 0", "learner.log_every", learner},
      {"updates_per_step: 0.25", "updates_per_step: .nan", "learner.updates_per_step", learner},
  };
  for (const Case& c : cases) {
    const std::string path = ipmdWith(c.old_line, c.new_line);
    const std::string m = messageOf([&] { c.load(path); });
    EXPECT_TRUE(contains(m, path)) << c.new_line << ": " << m;
    EXPECT_TRUE(contains(m, c.key)) << c.new_line << ": " << m;
    EXPECT_TRUE(contains(m, "valid range")) << c.new_line << ": " << m;
  }
}

TEST(LearnConfigValidation, AMisspeltKeyIsRefusedInTheSectionItsLoaderOwns) {
  const std::string sac = ipmdWith("lr_alpha: 3.0e-4", "lr_alhpa: 3.0e-4");
  const std::string m = messageOf([&] { rl::loadSacConfig(sac); });
  EXPECT_TRUE(contains(m, sac) && contains(m, "unknown key 'sac.lr_alhpa'") &&
              contains(m, "did you mean 'sac.lr_alpha'"))
      << m;
  // the other sections' loaders do not own sac:
  EXPECT_EQ(messageOf([&] { rl::loadIpmdConfig(sac); }), "accepted");
  EXPECT_EQ(messageOf([&] { rl::loadLearnerConfig(sac); }), "accepted");
  const std::string ipmd = ipmdWith("mirror_period: 1000", "mirror_periode: 1000");
  EXPECT_TRUE(contains(messageOf([&] { rl::loadIpmdConfig(ipmd); }), "unknown key 'ipmd.mirror_periode'"));
  const std::string learner = ipmdWith("checkpoint_every: 50000", "checkpiont_every: 50000");
  EXPECT_TRUE(contains(messageOf([&] { rl::loadLearnerConfig(learner); }), "unknown key 'learner.checkpiont_every'"));
  // the stage-two loader owns the top level
  const std::string top = ipmdWith("num_envs: 4", "num_env: 4");
  const std::string t = messageOf([&] { rl::loadImitationIrlConfig(top); });
  EXPECT_TRUE(contains(t, top) && contains(t, "unknown key 'num_env'") && contains(t, "env_config, num_envs")) << t;
}

TEST(LearnConfigValidation, EveryShippedTrainingConfigLoads) {
  for (const char* f : {"config/sac_imitation.yaml", "config/sac_pendulum.yaml", "config/ipmd_cassie.yaml",
                        "config/adaptation/sac_adaptation.yaml"}) {
    EXPECT_EQ(messageOf([&] { rl::loadSacConfig(f); }), "accepted") << f;
    EXPECT_EQ(messageOf([&] { rl::loadLearnerConfig(f); }), "accepted") << f;
  }
  EXPECT_EQ(messageOf([] { rl::loadIpmdConfig("config/ipmd_cassie.yaml"); }), "accepted");
  EXPECT_EQ(messageOf([] { rl::loadImitationIrlConfig("config/ipmd_cassie.yaml"); }), "accepted");
}
