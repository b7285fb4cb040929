// Settings of CassieSim, with defaults; loadSimConfig reads them from YAML (config/sim.yaml).
#pragma once

#include <array>
#include <cstdint>
#include <iosfwd>
#include <string>

#include "cassie_irl/sim/motor_model.h"
#include "cassie_irl/sim/perturbation.h"
#include "cassie_irl/sim/terrain.h"

namespace cassie_irl::sim {

struct NoiseConfig {
  bool enabled = false;
  std::uint64_t seed = 1;
  double joint_position = 2e-4;  // rad (published encoder noise of the passive joints)
  double joint_velocity = 1e-2;  // rad/s
  double gyro = 5e-4;            // rad/s
  double accelerometer = 1e-2;   // m/s^2
};

// a standing posture of the motor joints, per leg [hip roll, hip yaw, hip pitch, knee, foot],
// left leg; the right leg mirrors roll and yaw. Springs start at rest; the tarsus and the rods
// follow from closing the loops.
struct StandingPose {
  std::array<double, 5> motors = {0.0, 0.0, 0.4973, -1.1997, -1.5968};
  double ground_clearance = 0.001;  // gap between the lowest foot point and the ground (m)
};

struct SimConfig {
  std::string model_path = "urdf/scene.xml";  // relative paths: from the package root
  // a name map (model/model_adapter.h) for a Cassie MJCF the project did not write: model_path
  // then names that robot's file (not a scene) and the model adapter places it in the project's
  // scene (urdf/scene.xml). Empty: model_path is loaded as it is (the project's own scene).
  std::string model_map;
  int control_steps = 60;  // physics steps per control period (60 x 0.5 ms)
  MotorModelConfig motor;
  std::string terrain = "flat";
  std::uint64_t terrain_seed = 0;
  TerrainConfig terrain_config;
  NoiseConfig noise;
  StandingPose standing;
  bool start_on_gantry = true;  // reset() hangs the pelvis on the gantry
  double gantry_lift = 0.0;     // pelvis height above the standing height while held (m)
  // the robot and its sensing perturbed (sim/perturbation.h); default: the model as it is
  Perturbation perturbation;
};

// reads a YAML file; every key is optional (defaults above). Writes each value to log, marking
// the defaulted ones, when log is given. Throws ConfigError naming the file and key on a
// missing file, bad YAML, an unknown key (listing the valid ones), or a value of the wrong type
// or out of its range (naming the range).
SimConfig loadSimConfig(const std::string& path, std::ostream* log = nullptr);

// the MJCF file a SimConfig's model loads from: model_path (package-relative) as it is, or, with a
// model_map, the scene the model adapter generated for that robot (a file in the model cache).
// Everything that loads the simulated model (CassieSim, the pelvis height, the policy
// controller) goes through this, so all of them see the same model. Throws ModelError /
// ConfigError naming the file and the problem.
std::string simModelFile(const SimConfig& config);
// the same for a bare robot (no scene): model_path as given on a command line or in a node's
// config (resolvePath), adapted when model_map is not empty
std::string robotModelFile(const std::string& model_path, const std::string& model_map);

// the package root the core resolves relative paths against: the environment variable
// CASSIE_IRL_ROOT when set; else, for an installed core library (PREFIX/lib), PREFIX/share/
// cassie_irl when it holds the package (package.xml and config/); else the checkout it was built
// from
std::string packageRoot();
// a path given by the user (a command-line argument): absolute paths as they are; a relative
// path from the current directory when it exists there, else from the package root (also when it
// exists in neither: the caller's "does not exist" error then names the package-root path, and
// pathLookupRule() says where it was looked for)
std::string resolvePath(const std::string& path);
// a path written inside a config file (model_path, sim_config, trajectory, ...): relative paths
// are package-relative, wherever the program runs
std::string resolvePackagePath(const std::string& path);
// "relative paths are looked up in the current directory (CWD), then in the package root (ROOT)",
// for the errors of a file that does not exist
std::string pathLookupRule();

}  // namespace cassie_irl::sim
