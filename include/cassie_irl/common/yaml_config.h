// Reading config structs from YAML: one loader, one key reader, one key-list check and one range
// check for every *Config loader (include from .cpp files only; yaml-cpp stays out of the widely
// included headers).
//
// A loader owns one section of a file (the top level, or e.g. `sac:` of a training config): it
// lists the section's keys once with checkKeys, so a misspelt key is refused (naming the file,
// the key, the key it probably meant and the valid keys) rather than silently left at its
// default, and checks each number it read with requireRange.
#pragma once

#include <yaml-cpp/yaml.h>

#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "cassie_irl/common/errors.h"

namespace cassie_irl {

// the parsed file; throws ConfigError naming the file and what it is for when it is missing
// or not valid YAML
YAML::Node loadYamlFile(const std::string& path, const std::string& what);

namespace detail {
template <typename T>
void writeValue(std::ostream& out, const T& v) {
  out << v;
}
template <typename T>
void writeValue(std::ostream& out, const std::vector<T>& v) {
  out << "[";
  for (std::size_t i = 0; i < v.size(); ++i) out << (i ? ", " : "") << v[i];
  out << "]";
}
}  // namespace detail

// reads node[key] into value when present, else keeps the default; writes
// "  <prefix><key>: <value>" to log, marking defaults. Throws ConfigError naming the file and key
// when the value has the wrong type.
template <typename T>
void readKey(const YAML::Node& node, const std::string& key, T& value, const std::string& file,
             std::ostream* log = nullptr, const std::string& prefix = "") {
  const bool present = node && node.IsMap() && node[key];
  if (present) {
    try {
      value = node[key].as<T>();
    } catch (const YAML::Exception&) {
      std::ostringstream got;
      got << node[key];
      throw ConfigError("config '" + file + "': key '" + prefix + key + "' has a value of the wrong type ('" +
                        got.str() + "'); fix the value in the file");
    }
  }
  if (log) {
    *log << "  " << prefix << key << ": ";
    detail::writeValue(*log, value);
    *log << (present ? "" : "  (default)") << "\n";
  }
}

// refuses every key of the mapping `node` that is not in `allowed`: ConfigError naming the file,
// the key (as prefix + key, e.g. "motor.speed_limt"), the allowed key it is closest to when it
// looks like a misspelling of one, and the valid keys. An absent node passes; a node that is not
// a mapping is refused (the section must be a map of keys to values).
void checkKeys(const YAML::Node& node, const std::vector<std::string>& allowed, const std::string& file,
               const std::string& prefix = "");

// for a section whose other keys are free metadata (the top level of a network file): refuses
// only keys that look like a misspelling of one in `known` (a different case, or at most two
// letters apart), naming the file, the key and the key it probably meant
void checkMisspeltKeys(const YAML::Node& node, const std::vector<std::string>& known, const std::string& file,
                       const std::string& prefix = "");

// the key of `candidates` closest to `key` when it is at most two edits away (or equal but for
// case); empty when none is
std::string closestKey(const std::string& key, const std::vector<std::string>& candidates);

// requires lo <= value <= hi (NaN and inf fail): ConfigError "config 'FILE': KEY is VALUE; the
// valid range is [lo, hi] UNIT". `unit` is optional text after the range, e.g. "m".
void requireRange(double value, double lo, double hi, const std::string& file, const std::string& key,
                  const std::string& unit = "");
// the same for lo < value <= hi (a value that must be positive)
void requireAbove(double value, double lo, double hi, const std::string& file, const std::string& key,
                  const std::string& unit = "");

}  // namespace cassie_irl
