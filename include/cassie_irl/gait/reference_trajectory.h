// One cycle of a reference motion for imitation: the result of running the gait generator's
// targets through full-body IK, sampled once per control period.
//
// File format (text, one file per gait; see save()):
//   line 1      "# cassie_irl reference trajectory v2" (save() writes v2; load() also reads v1)
//   "# key: value" lines: nq, nv, samples (the row count, checked), control_dt,
//   forward_progression, and the GaitParams
//   one header line of comma-separated column names, then one row per sample:
//   phase, time, qpos[nq], qvel[nv], motor_target[10], com[3], stance_left, stance_right,
//   motor_velocity[10], motor_torque[10]   (a v1 file has neither of the last two: zeros)
// qpos/qvel follow the MuJoCo model's layout (urdf/cassie.xml); motor targets follow
// model::kMotorNames; the pelvis x of sample i is its position in the first cycle (add
// forward_progression per completed cycle).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "cassie_irl/gait/gait_generator.h"
#include "cassie_irl/model/cassie_layout.h"
#include "cassie_irl/sim/motor_model.h"

namespace cassie_irl::gait {

class CassieIk;

struct ReferenceSample {
  double phase = 0.0;
  double time = 0.0;
  Eigen::VectorXd qpos;  // nq
  Eigen::VectorXd qvel;  // nv
  std::array<double, model::kNumMotors> motor_target{};  // the reference PD targets a-hat (= q-hat)
  // the rest of the reference command: velocity targets q-hat-dot and the feed-forward torque of
  // the motion's inverse dynamics (GaitParams::pd_feedforward), joint side
  std::array<double, model::kNumMotors> motor_velocity{};
  std::array<double, model::kNumMotors> motor_torque{};
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  std::array<bool, 2> stance{};
};

struct ReferenceTrajectory {
  int nq = 0;
  int nv = 0;
  double control_dt = 0.0;
  double forward_progression = 0.0;  // pelvis x advance per cycle (m)
  GaitParams params;
  std::vector<ReferenceSample> samples;

  int size() const { return static_cast<int>(samples.size()); }
  double period() const { return size() * control_dt; }

  // writes the documented text format; throws ConfigError when the file cannot be written
  void save(const std::string& path) const;
  // reads it back; throws ConfigError naming the file, line and problem (missing, wrong version,
  // wrong column count, non-finite value, too few samples)
  static ReferenceTrajectory load(const std::string& path);
};

// quality of a built trajectory, as checked by the tests and printed by make_gait
struct ReferenceReport {
  double max_foot_error = 0.0;        // m
  double max_foot_orientation_error = 0.0;  // rad
  double max_loop_violation = 0.0;    // m
  double max_feedforward_torque = 0.0;  // largest |tau| of the inverse dynamics (N m), before limits
  double max_dynamics_residual = 0.0;   // what the stance feet, loops and motors cannot supply
  bool all_converged = true;
  bool within_limits = true;
};

// the PD command of a reference sample with a residual on its position targets:
// q* = a-hat + delta_q (clamped to [lower, upper] when given), q-dot* = q-hat-dot, tau_ff = the
// inverse-dynamics torque, the published gains. With delta_q = 0 and no clamp the PD delivers
// exactly the reference torque at the reference state.
sim::MotorCommand referenceCommand(const ReferenceSample& s, const double* delta_q = nullptr,
                               const sim::MotorArray* lower = nullptr, const sim::MotorArray* upper = nullptr);

// runs the gait through the IK, warm-starting each sample from the previous one
ReferenceTrajectory buildReference(const GaitParams& params, const CassieIk& ik,
                                   ReferenceReport* report = nullptr);

}  // namespace cassie_irl::gait
