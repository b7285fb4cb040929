#include "cassie_irl/gait/gait_generator.h"

#include "cassie_irl/common/yaml_config.h"

#include <cmath>
#include <ostream>

#include "cassie_irl/common/errors.h"

namespace cassie_irl::gait {
namespace {

// lift-off phase of each foot within the cycle: left first, right half a cycle later
constexpr std::array<double, 2> kLiftOff = {0.0, 0.5};

}  // namespace

void GaitParams::validate() const {
  auto need = [](bool ok, const std::string& what) {
    if (!ok) throw ConfigError("gait parameter " + what);
  };
  need(samples_per_cycle >= 4 && samples_per_cycle <= 10000, "samples_per_cycle must be within [4, 10000]");
  need(control_dt > 0 && control_dt <= 1, "control_dt must be within (0, 1] s");
  need(stride >= 0 && stride <= 1.2, "stride must be within [0, 1.2] m");
  need(step_height >= 0 && step_height <= 0.3, "step_height must be within [0, 0.3] m");
  need(pelvis_height > 0.6 && pelvis_height < 1.1, "pelvis_height must be within (0.6, 1.1) m");
  need(std::abs(lateral_sway) < 0.15, "lateral_sway must be within (-0.15, 0.15) m");
  need(std::abs(foot_x_offset) <= 0.3, "foot_x_offset must be within [-0.3, 0.3] m");
  need(foot_spacing > 0.1 && foot_spacing < 0.5, "foot_spacing must be within (0.1, 0.5) m");
  need(swing_fraction > 0 && swing_fraction <= 0.5, "swing_fraction must be within (0, 0.5]");
}

GaitParams loadGaitParams(const std::string& path, std::ostream* log) {
  const YAML::Node n = loadYamlFile(path, "gait parameters");
  checkKeys(n,
            {"samples_per_cycle", "control_dt", "stride", "step_height", "pelvis_height", "lateral_sway",
             "foot_spacing", "swing_fraction", "foot_x_offset", "pd_feedforward"},
            path);
  GaitParams p;
  auto read = [&](const char* key, auto& value) { readKey(n, key, value, path, log); };
  read("samples_per_cycle", p.samples_per_cycle);
  read("control_dt", p.control_dt);
  read("stride", p.stride);
  read("step_height", p.step_height);
  read("pelvis_height", p.pelvis_height);
  read("lateral_sway", p.lateral_sway);
  read("foot_spacing", p.foot_spacing);
  read("swing_fraction", p.swing_fraction);
  read("foot_x_offset", p.foot_x_offset);
  read("pd_feedforward", p.pd_feedforward);
  try {
    p.validate();
  } catch (const ConfigError& e) {
    throw ConfigError("config '" + path + "': " + e.what() + " (fix the value in the file)");
  }
  return p;
}

GaitGenerator::GaitGenerator(const GaitParams& params) : params_(params) { params_.validate(); }

GaitSample GaitGenerator::sample(double t) const {
  const GaitParams& p = params_;
  const double T = p.period();
  const double v = p.speed();
  const double cycles = std::floor(t / T);
  GaitSample s;
  s.phase = t / T - cycles;
  // pelvis: constant forward speed, sway towards the stance foot, constant height
  const double w = 2.0 * M_PI / T;
  const double sway_arg = w * (t - 0.5 * p.swing_fraction * T);
  s.pelvis_position = {v * t, -p.lateral_sway * std::cos(sway_arg), p.pelvis_height};
  s.pelvis_velocity = {v, p.lateral_sway * w * std::sin(sway_arg), 0.0};
  // feet: a stance foot stays where it landed; a swing foot travels one stride on a cycloid in
  // x and a raised-cosine arc in z (zero velocity at lift-off and touchdown)
  const double stance_half = 0.5 * p.stride * (1.0 - p.swing_fraction);
  for (int leg = 0; leg < 2; ++leg) {
    const double y = (leg == 0 ? 0.5 : -0.5) * p.foot_spacing;
    // time since this foot's last lift-off, and the lift-off's world x
    double since = std::fmod(t - kLiftOff[leg] * T, T);
    if (since < 0) since += T;
    const double lift_t = t - since;
    const double x_lift = v * lift_t - stance_half + p.foot_x_offset;
    const double swing_T = p.swing_fraction * T;
    Eigen::Vector3d pos(x_lift, y, 0.0), vel(0.0, 0.0, 0.0);
    if (since < swing_T) {
      const double u = since / swing_T;
      const double du = 1.0 / swing_T;
      pos.x() = x_lift + p.stride * (u - std::sin(2 * M_PI * u) / (2 * M_PI));
      vel.x() = p.stride * (1 - std::cos(2 * M_PI * u)) * du;
      pos.z() = p.step_height * 0.5 * (1 - std::cos(2 * M_PI * u));
      vel.z() = p.step_height * M_PI * std::sin(2 * M_PI * u) * du;
      s.stance[leg] = false;
    } else {
      pos.x() = x_lift + p.stride;
      s.stance[leg] = true;
    }
    s.foot_position[leg] = pos;
    s.foot_velocity[leg] = vel;
  }
  return s;
}

}  // namespace cassie_irl::gait
