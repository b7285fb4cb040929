#include "cassie_irl/sim/perturbation.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/common/yaml_config.h"

namespace cassie_irl::sim {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + names[i];
  return s;
}

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

bool Perturbation::changesSensing() const {
  return observation_delay > 0 || encoder_noise > 0 || encoder_velocity_noise > 0 || encoder_bias > 0 ||
         imu_noise > 0 || imu_bias > 0 || gyro_noise > 0 || velocity_noise > 0 || velocity_bias > 0;
}

const std::vector<PerturbationParameter>& perturbationParameters() {
  static const std::vector<PerturbationParameter> table = {
      {"mass_scale", "x", &Perturbation::mass_scale, 0.2, 5.0},
      {"payload_mass", "kg", &Perturbation::payload_mass, 0.0, 100.0},
      {"payload_x", "m", &Perturbation::payload_x, -1.0, 1.0},
      {"payload_y", "m", &Perturbation::payload_y, -1.0, 1.0},
      {"payload_z", "m", &Perturbation::payload_z, -1.0, 1.0},
      {"friction", "", &Perturbation::friction, 0.01, 5.0},
      {"motor_strength", "x", &Perturbation::motor_strength, 0.0, 3.0},
      {"motor_delay", "ms", &Perturbation::motor_delay, -1.0, 100.0},
      {"pd_gain_scale", "x", &Perturbation::pd_gain_scale, 0.0, 5.0},
      {"spring_stiffness", "x", &Perturbation::spring_stiffness, 0.05, 10.0},
      {"observation_delay", "ms", &Perturbation::observation_delay, 0.0, 200.0},
      {"encoder_noise", "rad", &Perturbation::encoder_noise, 0.0, 0.5},
      {"encoder_velocity_noise", "rad/s", &Perturbation::encoder_velocity_noise, 0.0, 20.0},
      {"encoder_bias", "rad", &Perturbation::encoder_bias, 0.0, 0.5},
      {"imu_noise", "rad", &Perturbation::imu_noise, 0.0, 0.5},
      {"imu_bias", "rad", &Perturbation::imu_bias, 0.0, 0.5},
      {"gyro_noise", "rad/s", &Perturbation::gyro_noise, 0.0, 10.0},
      {"velocity_noise", "m/s", &Perturbation::velocity_noise, 0.0, 5.0},
      {"velocity_bias", "m/s", &Perturbation::velocity_bias, 0.0, 5.0},
      {"push_impulse", "N s", &Perturbation::push_impulse, 0.0, 200.0},
      {"push_direction", "deg", &Perturbation::push_direction, -360.0, 360.0},
      {"push_time", "s", &Perturbation::push_time, 0.0, 1e4},
      {"push_phase", "of the gait cycle", &Perturbation::push_phase, 0.0, 1.0},
      {"push_duration", "s", &Perturbation::push_duration, 0.005, 2.0},
  };
  return table;
}

std::vector<std::string> perturbationParameterNames() {
  std::vector<std::string> names;
  for (const PerturbationParameter& p : perturbationParameters()) names.emplace_back(p.name);
  return names;
}

const PerturbationParameter& perturbationParameter(const std::string& name) {
  for (const PerturbationParameter& p : perturbationParameters()) {
    if (name == p.name) return p;
  }
  const std::vector<std::string> names = perturbationParameterNames();
  const std::string close = closestKey(name, names);
  throw ConfigError("unknown perturbation parameter '" + name + "'" +
                    (close.empty() ? "" : " (did you mean '" + close + "'?)") + "; the parameters are " +
                    joined(names) + " (sim/perturbation.h)");
}

void setPerturbationParameter(Perturbation& p, const std::string& name, double value, const std::string& where) {
  const PerturbationParameter& param = perturbationParameter(name);
  if (!(value >= param.lo && value <= param.hi)) {
    throw ConfigError(where + ": perturbation " + name + " is " + number(value) + "; the valid range is [" +
                      number(param.lo) + ", " + number(param.hi) + "] " + param.unit);
  }
  p.*param.field = value;
}

double perturbationParameterValue(const Perturbation& p, const std::string& name) {
  return p.*perturbationParameter(name).field;
}

void validatePerturbation(const Perturbation& p, const std::string& where) {
  for (const PerturbationParameter& param : perturbationParameters()) {
    Perturbation copy;
    setPerturbationParameter(copy, param.name, p.*param.field, where);
  }
}

Perturbation readPerturbation(const YAML::Node& node, const Perturbation& base, const std::string& file,
                              const std::string& prefix, std::ostream* log) {
  Perturbation p = base;
  if (!node || node.IsNull()) return p;
  checkKeys(node, perturbationParameterNames(), file, prefix);
  for (const auto& kv : node) {
    const std::string name = kv.first.as<std::string>();
    double value = 0.0;
    readKey(node, name, value, file, log, prefix);
    setPerturbationParameter(p, name, value, "config '" + file + "' key '" + prefix + name + "'");
  }
  return p;
}

std::string describePerturbation(const Perturbation& p) {
  const Perturbation nominal;
  std::string s;
  for (const PerturbationParameter& param : perturbationParameters()) {
    const double v = p.*param.field;
    if (v == nominal.*param.field) continue;
    s += (s.empty() ? "" : ", ") + std::string(param.name) + " " + number(v) + (param.unit[0] ? " " : "") + param.unit;
  }
  return s.empty() ? "nominal" : s;
}

}  // namespace cassie_irl::sim
