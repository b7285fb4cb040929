// The learners' configs (rl/learn_configs.cpp): a training file read as stage two's config
// (loadImitationIrlConfig: its sac:, ipmd: and learner: sections) and by each section's loader on
// its own (train_sac reads sac: and learner:).
#include <sstream>

#include "cassie_irl/rl/imitation_irl.h"
#include "fuzz_common.h"

using namespace cassie_irl;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::InputFile file("training.yaml");
  const std::string path = file.write(data, size);
  std::ostringstream log;
  fuzz::expectDocumentedErrors("learn_config", [&] { (void)rl::loadImitationIrlConfig(path, &log); });
  fuzz::expectDocumentedErrors("learn_config", [&] { (void)rl::loadSacConfig(path, &log); });
  fuzz::expectDocumentedErrors("learn_config", [&] { (void)rl::loadIpmdConfig(path, &log); });
  fuzz::expectDocumentedErrors("learn_config", [&] { (void)rl::loadLearnerConfig(path, &log); });
  return 0;
}
