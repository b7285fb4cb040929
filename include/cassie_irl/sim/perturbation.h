// Perturbations of the simulated Cassie and of what its sensors report: the named parameters of a
// robustness sweep (eval_robustness) and of domain randomisation in training (the env config's
// `randomisation:` ranges, env/imitation.h). One table names every parameter with its unit, nominal
// value and valid range, so a sweep file, a randomisation range, a sim config's `perturbation:`
// section and an error message all spell them the same way.
//
// Dynamics (CassieSim applies them at setPerturbation; they hold from the next reset on):
//   mass_scale         every link's mass and rotational inertia (x)
//   payload_mass       kg, a point mass fixed to the pelvis at (payload_x, payload_y, payload_z) m,
//                      pelvis frame (the pelvis body's mass, centre of mass and inertia change)
//   friction           sliding friction coefficient of every contact (every geom's; the model's
//                      default is 1)
//   motor_strength     the motors' torque limits (x), the speed-dependent limit included
//   motor_delay        ms from the PD law to the torque reaching the joint; < 0: the sim config's
//                      (motor.delay_steps), rounded to whole physics steps (0.5 ms)
//   pd_gain_scale      the drives' kp and kd against the commanded ones (x): a gain mismatch
//   spring_stiffness   the shin and heel-spring joints' stiffness (x)
// Sensing (what CassieSim::observed() reports; sensors() stays the truth the rewards judge by):
//   observation_delay  ms between a reading and the controller receiving it (rounded to 0.5 ms)
//   encoder_noise      rad, std of white noise on every joint position
//   encoder_velocity_noise  rad/s, the same on joint velocities
//   encoder_bias       rad, a constant offset of every joint, its sign drawn per episode
//   imu_noise          rad, std of a random rotation of the orientation estimate per reading
//   imu_bias           rad, a constant tilt of the orientation estimate, its horizontal axis drawn
//                      per episode
//   gyro_noise         rad/s, std on the pelvis angular velocity
//   velocity_noise     m/s, std on the pelvis linear velocity (the state estimator's error)
//   velocity_bias      m/s, a constant horizontal velocity error, its direction drawn per episode
// A push of the pelvis, once per episode (the env schedules it, CassieSim::push applies it):
//   push_impulse       N s (0: no push), spread over push_duration s
//   push_direction     deg from the robot's heading, counter-clockwise (90: to its left)
//   push_time          s after the episode's start, the earliest moment
//   push_phase         gait phase in [0, 1): the push lands when the reference reaches it
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace cassie_irl::sim {

struct Perturbation {
  double mass_scale = 1.0;
  double payload_mass = 0.0;
  double payload_x = 0.0, payload_y = 0.0, payload_z = 0.0;
  double friction = 1.0;
  double motor_strength = 1.0;
  double motor_delay = -1.0;
  double pd_gain_scale = 1.0;
  double spring_stiffness = 1.0;
  double observation_delay = 0.0;
  double encoder_noise = 0.0;
  double encoder_velocity_noise = 0.0;
  double encoder_bias = 0.0;
  double imu_noise = 0.0;
  double imu_bias = 0.0;
  double gyro_noise = 0.0;
  double velocity_noise = 0.0;
  double velocity_bias = 0.0;
  double push_impulse = 0.0;
  double push_direction = 90.0;
  double push_time = 2.0;
  double push_phase = 0.0;
  double push_duration = 0.1;

  // true when the dynamics differ from the model's (masses, payload)
  bool changesMass() const { return mass_scale != 1.0 || payload_mass != 0.0; }
  // true when observed() differs from sensors()
  bool changesSensing() const;
};

struct PerturbationParameter {
  const char* name;
  const char* unit;
  double Perturbation::*field;
  double lo, hi;  // the valid range
};

// every parameter, in the order of the header comment
const std::vector<PerturbationParameter>& perturbationParameters();
// their names, in the same order (the valid keys of a perturbation or randomisation section)
std::vector<std::string> perturbationParameterNames();
// the parameter of that name; throws ConfigError naming it, the one it probably meant and the
// valid names
const PerturbationParameter& perturbationParameter(const std::string& name);
// sets one parameter; throws ConfigError naming the parameter, the value and its valid range
// (`where` says where the value came from, e.g. "sweep 'payload', level 3")
void setPerturbationParameter(Perturbation& p, const std::string& name, double value, const std::string& where);
double perturbationParameterValue(const Perturbation& p, const std::string& name);
// throws ConfigError when any parameter is outside its range
void validatePerturbation(const Perturbation& p, const std::string& where);

// a mapping of parameter names to numbers (a sim config's `perturbation:` section, a sweep's
// `with:`), applied on top of `base`; throws ConfigError naming the file and the key for an unknown
// name (with the closest valid one), a value that is not a number, or one out of range
Perturbation readPerturbation(const YAML::Node& node, const Perturbation& base, const std::string& file,
                              const std::string& prefix, std::ostream* log = nullptr);

// "payload_mass 5 kg, motor_delay 10 ms": the parameters that differ from the nominal ones
std::string describePerturbation(const Perturbation& p);

}  // namespace cassie_irl::sim
