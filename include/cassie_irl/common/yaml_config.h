// Reading config structs from YAML: one loader and one key reader for every *Config loader
// (include from .cpp files only; yaml-cpp stays out of the widely included headers).
#pragma once

#include <yaml-cpp/yaml.h>

#include <ostream>
#include <string>

#include "cassie_irl/common/errors.h"

namespace cassie_irl {

// the parsed file; throws ConfigError naming the file and what it is for when it is missing
// or not valid YAML
YAML::Node loadYamlFile(const std::string& path, const std::string& what);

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
      throw ConfigError("config '" + file + "': key '" + prefix + key + "' has a value of the wrong type");
    }
  }
  if (log) *log << "  " << prefix << key << ": " << value << (present ? "" : "  (default)") << "\n";
}

}  // namespace cassie_irl
