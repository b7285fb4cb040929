#include "cassie_irl/sim/sim_config.h"

#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <sstream>

#include "cassie_irl/common/errors.h"

#ifndef CASSIE_IRL_SOURCE_DIR
#define CASSIE_IRL_SOURCE_DIR "."
#endif

namespace cassie_irl::sim {
namespace {

// reads node[key] into value when present; logs "key: value" and marks defaults
class Reader {
 public:
  Reader(const YAML::Node& root, std::string file, std::ostream* log)
      : root_(root), file_(std::move(file)), log_(log) {}

  template <typename T>
  void read(const std::string& dotted, T& value) {
    YAML::Node node = find(dotted);
    const bool present = node.IsDefined() && !node.IsNull();
    if (present) {
      try {
        value = node.as<T>();
      } catch (const YAML::Exception&) {
        throw ConfigError("config '" + file_ + "': key '" + dotted +
                          "' has a value of the wrong type (" + describe(node) + ")");
      }
    }
    if (log_) *log_ << "  " << dotted << ": " << show(value) << (present ? "" : "  (default)") << "\n";
  }

 private:
  YAML::Node find(const std::string& dotted) const {
    YAML::Node node = YAML::Clone(root_);
    std::stringstream ss(dotted);
    std::string part;
    while (std::getline(ss, part, '.')) {
      if (!node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
      node = node[part];
      if (!node.IsDefined()) return node;
    }
    return node;
  }
  static std::string describe(const YAML::Node& n) {
    std::ostringstream out;
    out << n;
    return out.str();
  }
  template <typename T>
  static std::string show(const T& v) {
    std::ostringstream out;
    if constexpr (std::is_same_v<T, std::array<double, 5>>) {
      out << "[";
      for (std::size_t i = 0; i < v.size(); ++i) out << (i ? ", " : "") << v[i];
      out << "]";
    } else {
      out << std::boolalpha << v;
    }
    return out.str();
  }

  YAML::Node root_;
  std::string file_;
  std::ostream* log_;
};

void require(bool ok, const std::string& file, const std::string& what) {
  if (!ok) throw ConfigError("config '" + file + "': " + what);
}

}  // namespace

std::string packageRoot() {
  if (const char* env = std::getenv("CASSIE_IRL_ROOT"); env && *env) return env;
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::weakly_canonical(CASSIE_IRL_SOURCE_DIR, ec);
  return ec ? std::string(CASSIE_IRL_SOURCE_DIR) : p.string();
}

std::string resolvePath(const std::string& path) {
  if (path.empty() || path[0] == '/') return path;
  return packageRoot() + "/" + path;
}

SimConfig loadSimConfig(const std::string& path, std::ostream* log) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError("config file '" + path + "' does not exist or cannot be read; pass the "
                      "path of a YAML file such as config/sim.yaml");
  } catch (const YAML::Exception& e) {
    throw ConfigError("config file '" + path + "' is not valid YAML: " + e.what());
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  require(root.IsMap(), path, "the top level must be a mapping of keys to values");
  SimConfig c;
  if (log) *log << "[sim config] " << path << "\n";
  Reader r(root, path, log);
  r.read("model_path", c.model_path);
  r.read("control_steps", c.control_steps);
  r.read("motor.delay_steps", c.motor.delay_steps);
  r.read("motor.speed_limit", c.motor.speed_limit);
  r.read("terrain.name", c.terrain);
  r.read("terrain.seed", c.terrain_seed);
  r.read("terrain.random_cap", c.terrain_config.random_cap);
  r.read("terrain.gradual_cap", c.terrain_config.gradual_cap);
  r.read("terrain.gravel_cap", c.terrain_config.gravel_cap);
  r.read("terrain.sine_cap", c.terrain_config.sine_cap);
  r.read("terrain.spawn_radius", c.terrain_config.spawn_radius);
  r.read("terrain.blend_width", c.terrain_config.blend_width);
  r.read("noise.enabled", c.noise.enabled);
  r.read("noise.seed", c.noise.seed);
  r.read("noise.joint_position", c.noise.joint_position);
  r.read("noise.joint_velocity", c.noise.joint_velocity);
  r.read("noise.gyro", c.noise.gyro);
  r.read("noise.accelerometer", c.noise.accelerometer);
  r.read("standing.motors", c.standing.motors);
  r.read("standing.ground_clearance", c.standing.ground_clearance);
  r.read("gantry.start_held", c.start_on_gantry);
  r.read("gantry.lift", c.gantry_lift);

  require(c.control_steps >= 1, path, "control_steps must be >= 1");
  require(c.motor.delay_steps >= 0, path, "motor.delay_steps must be >= 0");
  require(c.terrain_config.spawn_radius >= 0 && c.terrain_config.blend_width > 0, path,
          "terrain.spawn_radius must be >= 0 and terrain.blend_width > 0");
  terrainFromName(c.terrain);  // throws with the valid names
  return c;
}

}  // namespace cassie_irl::sim
