// For the config-validation tests: what a loader says when it refuses its input.
#pragma once

#include <exception>
#include <functional>
#include <string>

#include "cassie_irl/common/errors.h"

namespace cassie_irl::testing_util {

// the ConfigError's message of load(), "not a ConfigError: ..." for any other exception, or
// "accepted"
inline std::string messageOf(const std::function<void()>& load) {
  try {
    load();
  } catch (const ConfigError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not a ConfigError: ") + e.what();
  }
  return "accepted";
}

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace cassie_irl::testing_util
