// Typed exceptions of the core. Messages say what is wrong and what to do about it.
#pragma once

#include <stdexcept>
#include <string>

namespace cassie_irl {

// a file, model or configuration that cannot be used as given
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// a model file that is missing, malformed or does not match the project's joint layout
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// a call with an argument of the wrong size, out of range, or not finite
class InvalidArgument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// the physics became unusable (non-finite state, MuJoCo warning that invalidates the step)
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace cassie_irl
