// A parametric periodic walking gait in task space: pelvis and foot trajectories with their
// velocities and the contact schedule. Standing (no stride, no step) and walking in place (no
// stride) are special cases.
#pragma once

#include <Eigen/Core>
#include <array>
#include <iosfwd>
#include <string>

namespace cassie_irl::gait {

struct GaitParams {
  int samples_per_cycle = 27;   // reference samples per cycle, one per control period
  double control_dt = 0.03;     // s (60 physics steps of 0.5 ms); cycle = samples * control_dt
  double stride = 0.64;         // forward progression per cycle (m); each foot moves this far
  double step_height = 0.10;    // swing foot apex above the ground (m)
  double pelvis_height = 0.98;  // pelvis origin above the ground (m)
  double lateral_sway = 0.03;   // pelvis sway amplitude towards the stance foot (m)
  double foot_spacing = 0.27;   // lateral distance between the two foot points (m)
  double swing_fraction = 0.4;  // share of the cycle each foot is in the air (<= 0.5)
  double foot_x_offset = 0.0;   // foot points ahead of the pelvis origin at mid-stance (m)
  // the reference command carries the motion's inverse-dynamics torque as feed-forward and
  // q-hat-dot as velocity targets, so the PD loop delivers that torque at the reference state.
  // Off: position targets alone (the stance legs then fold under the robot's weight: a stance
  // knee needs up to ~126 N m, 1.3 rad of PD error, beyond what a 0.25 rad residual can add).
  bool pd_feedforward = true;

  double period() const { return samples_per_cycle * control_dt; }
  double speed() const { return stride / period(); }
  // throws ConfigError naming the parameter when a value is out of range
  void validate() const;
};

// reads the keys of GaitParams from a YAML file (every key optional); throws ConfigError
GaitParams loadGaitParams(const std::string& path, std::ostream* log = nullptr);

// task-space targets at one instant of the cycle
struct GaitSample {
  double phase = 0.0;                                           // [0, 1)
  Eigen::Vector3d pelvis_position, pelvis_velocity;             // world, pelvis orientation is upright
  std::array<Eigen::Vector3d, 2> foot_position, foot_velocity;  // [left, right] foot points
  std::array<bool, 2> stance{};                                 // foot on the ground
};

class GaitGenerator {
 public:
  explicit GaitGenerator(const GaitParams& params);
  // the targets at time t from the cycle start (t may exceed one cycle: the gait advances)
  GaitSample sample(double t) const;
  const GaitParams& params() const { return params_; }

 private:
  GaitParams params_;
};

}  // namespace cassie_irl::gait
