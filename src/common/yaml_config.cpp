#include "cassie_irl/common/yaml_config.h"

namespace cassie_irl {

YAML::Node loadYamlFile(const std::string& path, const std::string& what) {
  try {
    YAML::Node n = YAML::LoadFile(path);
    return n.IsNull() ? YAML::Node(YAML::NodeType::Map) : n;
  } catch (const YAML::BadFile&) {
    throw ConfigError(what + " file '" + path + "' does not exist or cannot be read");
  } catch (const YAML::Exception& e) {
    throw ConfigError(what + " file '" + path + "' is not valid YAML: " + e.what());
  }
}

}  // namespace cassie_irl
