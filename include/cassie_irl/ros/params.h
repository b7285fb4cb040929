// Reading a node's private parameters with defaults, logging each value and marking the ones
// that were defaulted (as the core's YAML loaders do).
#pragma once

#include <ros/ros.h>

#include <sstream>
#include <string>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/env/stream_view_factory.h"

namespace cassie_irl::graph {

class ParamReader {
 public:
  explicit ParamReader(const ::ros::NodeHandle& pnh) : pnh_(pnh) {}

  // value keeps its default when the parameter is not set; throws ConfigError when it is set
  // with the wrong type
  template <typename T>
  void read(const std::string& name, T& value) {
    const bool present = pnh_.hasParam(name);
    if (present && !pnh_.getParam(name, value)) {
      throw ConfigError("parameter " + pnh_.resolveName(name) + " has the wrong type");
    }
    log_ << "  " << name << ": " << std::boolalpha << value << (present ? "" : "  (default)") << "\n";
  }
  void require(bool ok, const std::string& name, const std::string& what) const {
    if (!ok) throw ConfigError("parameter " + pnh_.resolveName(name) + " must be " + what);
  }
  std::string log() const { return log_.str(); }

 private:
  ::ros::NodeHandle pnh_;
  std::ostringstream log_;
};

// The parameter block of the nodes that see the imitation MDP in the stream: ~trajectory,
// ~env_config (only when with_env_config: the policy node and ipmd_trainer take their
// action_scale elsewhere) and ~start_phase (>= 0), read into files; the values files holds are the
// defaults. The model is not a parameter (urdf/cassie.xml, files.model).
void readStreamViewParams(ParamReader& p, env::StreamViewFiles& files, bool with_env_config = true);

}  // namespace cassie_irl::graph
