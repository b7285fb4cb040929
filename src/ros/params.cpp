#include "cassie_irl/ros/params.h"

namespace cassie_irl::graph {

void readStreamViewParams(ParamReader& p, env::StreamViewFiles& files, bool with_env_config) {
  p.read("trajectory", files.trajectory);
  if (with_env_config) p.read("env_config", files.env_config);
  p.read("start_phase", files.start_phase);
  p.require(files.start_phase >= 0, "start_phase", ">= 0");
}

}  // namespace cassie_irl::graph
