// The imitation env config (env/imitation.h, config/imitation.yaml): loadImitationEnvConfig, which
// also reads the sim config it names (package-relative: the repository's config/sim.yaml) and
// the reward_terms map.
#include <sstream>

#include "cassie_irl/env/imitation.h"
#include "fuzz_common.h"

using namespace cassie_irl;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::InputFile file("imitation.yaml");
  fuzz::expectDocumentedErrors("imitation_config", [&] {
    std::ostringstream log;
    (void)env::loadImitationEnvConfig(file.write(data, size), &log);
  });
  return 0;
}
