// The gait parameters (gait/gait_generator.h, config/gait/walk.yaml): loadGaitParams.
#include <sstream>

#include "cassie_irl/gait/gait_generator.h"
#include "fuzz_common.h"

using namespace cassie_irl;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::InputFile file("gait.yaml");
  fuzz::expectDocumentedErrors("gait_params", [&] {
    std::ostringstream log;
    (void)gait::loadGaitParams(file.write(data, size), &log);
  });
  return 0;
}
