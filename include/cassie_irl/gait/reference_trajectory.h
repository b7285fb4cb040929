// One cycle of a reference motion for imitation: the result of running the gait generator's
// targets through full-body IK, sampled once per control period.
//
// File format (text, one file per gait; see save()):
//   line 1      "# cassie_irl reference trajectory v3" (save() writes v3; load() also reads v1, v2)
//   "# key: value" lines: nq, nv, samples (the row count, checked), control_dt,
//   forward_progression, and the GaitParams; v3 adds one "# joint: NAME TYPE QPOS DOF" line per
//   joint of the model the trajectory was made for (TYPE free | ball | slide | hinge; QPOS, DOF
//   its first qpos / qvel address), so that a model with another joint order is remapped by name
//   or refused (matchModel), never indexed silently wrong
//   one header line of comma-separated column names, then one row per sample:
//   phase, time, qpos[nq], qvel[nv], motor_target[10], com[3], stance_left, stance_right,
//   motor_velocity[10], motor_torque[10]   (a v1 file has neither of the last two: zeros)
// qpos/qvel follow the MuJoCo model's layout (urdf/cassie.xml); motor targets follow
// model::kMotorNames; the pelvis x of sample i is its position in the first cycle (add
// forward_progression per completed cycle).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <memory>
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
  Eigen::VectorXd qpos;                                  // nq
  Eigen::VectorXd qvel;                                  // nv
  std::array<double, model::kNumMotors> motor_target{};  // the reference PD targets a-hat (= q-hat)
  // the rest of the reference command: velocity targets q-hat-dot and the feed-forward torque of
  // the motion's inverse dynamics (GaitParams::pd_feedforward), joint side
  std::array<double, model::kNumMotors> motor_velocity{};
  std::array<double, model::kNumMotors> motor_torque{};
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  std::array<bool, 2> stance{};
};

// one joint of the model a trajectory was made for: its name, type (mjtJoint) and where its
// coordinates start in qpos and qvel
struct JointAddress {
  std::string name;
  int type = 0;
  int qpos = 0;
  int dof = 0;
  bool operator==(const JointAddress& o) const {
    return name == o.name && type == o.type && qpos == o.qpos && dof == o.dof;
  }
};
// the joints of a model in its order (an unnamed joint is called "_joint<id>")
std::vector<JointAddress> jointLayout(const mjModel* m);

struct ReferenceTrajectory {
  std::string source;  // the file it was read from ("" when built in memory)
  // the layout of the model it was made for; empty for a v1/v2 file, which make_gait wrote for
  // the project's own model (urdf/cassie.xml): matchModel then takes that model's layout
  std::vector<JointAddress> joints;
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

  // puts qpos/qvel into the layout of model m (model_file names it in errors): nothing to do when
  // the layouts agree; a remap by joint name when every joint of either side has its namesake of
  // the same type on the other (another body order); otherwise a ConfigError naming the first
  // joint that does not map. A file without joint names is taken as made for urdf/cassie.xml
  // (and only nq/nv are checked when that file cannot be loaded).
  void matchModel(const mjModel* m, const std::string& model_file);
};

// t in the layout of model m: t itself when it already is, else a remapped copy (matchModel);
// for a trajectory shared between environments
std::shared_ptr<const ReferenceTrajectory> referenceForModel(std::shared_ptr<const ReferenceTrajectory> t,
                                                             const mjModel* m, const std::string& model_file);

// quality of a built trajectory, as checked by the tests and printed by make_gait
struct ReferenceReport {
  double max_foot_error = 0.0;              // m
  double max_foot_orientation_error = 0.0;  // rad
  double max_loop_violation = 0.0;          // m
  double max_feedforward_torque = 0.0;      // largest |tau| of the inverse dynamics (N m), before limits
  double max_dynamics_residual = 0.0;       // what the stance feet, loops and motors cannot supply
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
ReferenceTrajectory buildReference(const GaitParams& params, const CassieIk& ik, ReferenceReport* report = nullptr);

}  // namespace cassie_irl::gait
