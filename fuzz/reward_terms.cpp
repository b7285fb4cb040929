// The reward terms map (env/rewards.h: loadRewardTermsConfig), as an env config carries it under
// reward_terms: (or the whole document when it has no such key). The YAML parse of the input is
// the harness's, so a YAML syntax error is not a finding here; what the loader does with any
// parsed document is.
#include <yaml-cpp/yaml.h>

#include <sstream>

#include "cassie_irl/env/rewards.h"
#include "fuzz_common.h"

using namespace cassie_irl;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  YAML::Node doc;
  try {
    doc = YAML::Load(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const YAML::Exception&) {
    return 0;
  }
  fuzz::expectDocumentedErrors("reward_terms", [&] {
    std::ostringstream log;
    const YAML::Node node = doc.IsMap() && doc["reward_terms"] ? doc["reward_terms"] : doc;
    (void)env::loadRewardTermsConfig(node, "fuzz.yaml", &log);
  });
  return 0;
}
