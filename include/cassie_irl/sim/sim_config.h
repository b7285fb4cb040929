// Settings of CassieSim, with defaults; loadSimConfig reads them from YAML (config/sim.yaml).
#pragma once

#include <array>
#include <cstdint>
#include <iosfwd>
#include <string>

#include "cassie_irl/sim/motor_model.h"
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
  int control_steps = 60;                     // physics steps per control period (60 x 0.5 ms)
  MotorModelConfig motor;
  std::string terrain = "flat";
  std::uint64_t terrain_seed = 0;
  TerrainConfig terrain_config;
  NoiseConfig noise;
  StandingPose standing;
  bool start_on_gantry = true;  // reset() hangs the pelvis on the gantry
  double gantry_lift = 0.0;     // pelvis height above the standing height while held (m)
};

// reads a YAML file; every key is optional (defaults above). Writes each value to log, marking
// the defaulted ones, when log is given. Throws ConfigError naming the file and key on a
// missing file, bad YAML, or a value of the wrong type or range.
SimConfig loadSimConfig(const std::string& path, std::ostream* log = nullptr);

// the package root the core resolves relative paths against (the source tree at build time,
// overridable with the environment variable CASSIE_IRL_ROOT)
std::string packageRoot();
std::string resolvePath(const std::string& path);

}  // namespace cassie_irl::sim
