// The robustness plan of eval_robustness (env/robustness.h, config/robustness/sweep.yaml):
// loadRobustnessPlan, its perturbation names and ranges, the `with:` sections and the aim.
#include "cassie_irl/env/robustness.h"
#include "fuzz_common.h"

using namespace cassie_irl;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::InputFile file("sweep.yaml");
  fuzz::expectDocumentedErrors("robustness_plan", [&] { (void)env::loadRobustnessPlan(file.write(data, size)); });
  return 0;
}
