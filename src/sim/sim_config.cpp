#include "cassie_irl/sim/sim_config.h"

#include <dlfcn.h>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <sstream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/yaml_config.h"
#include "cassie_irl/model/model_adapter.h"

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
        throw ConfigError("config '" + file_ + "': key '" + dotted + "' has a value of the wrong type (" +
                          describe(node) + ")");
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

}  // namespace

std::string packageRoot() {
  if (const char* env = std::getenv("CASSIE_IRL_ROOT"); env && *env) return env;
  std::error_code ec;
  // installed (catkin_make install, a Debian package): this library lies in PREFIX/lib and the
  // package's files in PREFIX/share/cassie_irl, beside its package.xml. The devel space's
  // share/cassie_irl holds only CMake files (no package.xml), so a build tree resolves below.
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&packageRoot), &info) != 0 && info.dli_fname) {
    const std::filesystem::path lib = std::filesystem::weakly_canonical(info.dli_fname, ec);
    if (!ec) {
      const std::filesystem::path share = lib.parent_path().parent_path() / "share" / "cassie_irl";
      if (std::filesystem::exists(share / "package.xml", ec) && std::filesystem::exists(share / "config", ec)) {
        return share.string();
      }
    }
  }
  // the checkout it was built from
  const std::filesystem::path p = std::filesystem::weakly_canonical(CASSIE_IRL_SOURCE_DIR, ec);
  return ec ? std::string(CASSIE_IRL_SOURCE_DIR) : p.string();
}

std::string simModelFile(const SimConfig& config) {
  const std::string path = resolvePackagePath(config.model_path);
  if (config.model_map.empty()) return path;
  model::ModelAdapterOptions o;
  o.scene_path = resolvePackagePath("urdf/scene.xml");
  return model::adaptCassieModel(path, resolvePackagePath(config.model_map), o);
}

std::string robotModelFile(const std::string& model_path, const std::string& model_map) {
  const std::string path = resolvePath(model_path);
  if (model_map.empty()) return path;
  return model::adaptCassieModel(path, resolvePath(model_map));
}

std::string resolvePath(const std::string& path) {
  if (path.empty() || path[0] == '/') return path;
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) {
    const std::filesystem::path abs = std::filesystem::absolute(path, ec);
    return ec ? path : abs.lexically_normal().string();
  }
  return resolvePackagePath(path);
}

std::string resolvePackagePath(const std::string& path) {
  if (path.empty() || path[0] == '/') return path;
  return packageRoot() + "/" + path;
}

std::string pathLookupRule() {
  std::error_code ec;
  const std::filesystem::path cwd = std::filesystem::current_path(ec);
  return "a relative path on the command line is looked up in the current directory (" +
         (ec ? std::string("unknown") : cwd.string()) + "), then in the package root (" + packageRoot() +
         "); one inside a config file in the package root";
}

SimConfig loadSimConfig(const std::string& path, std::ostream* log) {
  YAML::Node root;
  if (!std::filesystem::exists(path)) {
    throw ConfigError("config file '" + path +
                      "' does not exist; pass the path of a YAML file such as "
                      "config/sim.yaml (" +
                      pathLookupRule() + ")");
  }
  if (std::filesystem::is_directory(path)) {
    // found by fuzz/imitation_config.cpp: `sim_config: config` made yaml-cpp's reader throw
    // std::ios_base::failure ("Is a directory")
    throw ConfigError("config '" + path + "' is a directory; pass the path of a YAML file such as config/sim.yaml");
  }
  try {
    root = YAML::LoadFile(path);
  } catch (const std::ios_base::failure& e) {
    throw ConfigError("config file '" + path + "' cannot be read (" + e.what() + ")");
  } catch (const YAML::BadFile&) {
    throw ConfigError("config file '" + path +
                      "' cannot be read (check its permissions); pass the "
                      "path of a YAML file such as config/sim.yaml");
  } catch (const YAML::Exception& e) {
    throw ConfigError("config file '" + path + "' is not valid YAML: " + e.what());
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  // the keys of each section, checked before any is read: a misspelt key is refused, not
  // silently left at its default
  checkKeys(
      root,
      {"model_path", "model_map", "control_steps", "motor", "terrain", "noise", "standing", "gantry", "perturbation"},
      path);
  checkKeys(root["motor"], {"delay_steps", "speed_limit"}, path, "motor.");
  checkKeys(root["terrain"],
            {"name", "seed", "random_cap", "gradual_cap", "gravel_cap", "sine_cap", "spawn_radius", "blend_width"},
            path, "terrain.");
  checkKeys(root["noise"], {"enabled", "seed", "joint_position", "joint_velocity", "gyro", "accelerometer"}, path,
            "noise.");
  checkKeys(root["standing"], {"motors", "ground_clearance"}, path, "standing.");
  checkKeys(root["gantry"], {"start_held", "lift"}, path, "gantry.");
  SimConfig c;
  if (log) *log << "[sim config] " << path << "\n";
  Reader r(root, path, log);
  r.read("model_path", c.model_path);
  r.read("model_map", c.model_map);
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
  c.perturbation = readPerturbation(root["perturbation"], c.perturbation, path, "perturbation.", log);

  // ranges: NaN, inf and values the simulation cannot use are refused, naming the range
  requireRange(c.control_steps, 1, 1000, path, "control_steps", "physics steps of 0.5 ms");
  requireRange(c.motor.delay_steps, 0, 1000, path, "motor.delay_steps", "physics steps");
  requireRange(c.terrain_config.random_cap, 0, 2, path, "terrain.random_cap", "m");
  requireRange(c.terrain_config.gradual_cap, 0, 2, path, "terrain.gradual_cap", "m");
  requireRange(c.terrain_config.gravel_cap, 0, 2, path, "terrain.gravel_cap", "m");
  requireRange(c.terrain_config.sine_cap, 0, 2, path, "terrain.sine_cap", "m");
  requireRange(c.terrain_config.spawn_radius, 0, 30, path, "terrain.spawn_radius", "m");
  requireAbove(c.terrain_config.blend_width, 0, 30, path, "terrain.blend_width", "m");
  requireRange(c.noise.joint_position, 0, 1, path, "noise.joint_position", "rad (a standard deviation)");
  requireRange(c.noise.joint_velocity, 0, 10, path, "noise.joint_velocity", "rad/s (a standard deviation)");
  requireRange(c.noise.gyro, 0, 10, path, "noise.gyro", "rad/s (a standard deviation)");
  requireRange(c.noise.accelerometer, 0, 100, path, "noise.accelerometer", "m/s^2 (a standard deviation)");
  for (std::size_t i = 0; i < c.standing.motors.size(); ++i) {
    requireRange(c.standing.motors[i], -M_PI, M_PI, path, "standing.motors[" + std::to_string(i) + "]", "rad");
  }
  requireRange(c.standing.ground_clearance, 0, 0.5, path, "standing.ground_clearance", "m");
  requireRange(c.gantry_lift, 0, 1, path, "gantry.lift", "m");
  terrainFromName(c.terrain);  // throws with the valid names
  return c;
}

}  // namespace cassie_irl::sim
