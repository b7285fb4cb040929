// The simulator config (sim/sim_config.h, config/sim.yaml): loadSimConfig with its log.
#include <sstream>

#include "cassie_irl/sim/sim_config.h"
#include "fuzz_common.h"

using namespace cassie_irl;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::InputFile file("sim.yaml");
  fuzz::expectDocumentedErrors("sim_config", [&] {
    std::ostringstream log;
    (void)sim::loadSimConfig(file.write(data, size), &log);
  });
  return 0;
}
