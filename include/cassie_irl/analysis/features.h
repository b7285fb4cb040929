// Locomotion features of the reward analysis (the paper's "Considered Features" table), computed
// from one robot reading and the policy's action, each group with a name, a unit and a
// dimension. The value-decomposition model (analysis/value_decomposition.h) gets one utility
// network per group; Integrated Gradients (analysis/integrated_gradients.h) attributes the
// reward to every dimension and to every group.
//
// Frames and sign conventions (the same for every angle below):
//   world     z up, as in the simulation.
//   heading   the world frame turned by the pelvis yaw: x forward along the robot's heading
//             ("sagittal"), y to its left ("lateral"), z up. Velocities and offsets are given
//             in it so that a robot walking in any direction has the same features.
//   pitch     a right-hand rotation about the lateral axis: positive turns the forward axis
//             down (nose / toe down) and swings a downward-pointing leg backward.
//   roll      a right-hand rotation about the forward axis: positive lifts the left side, i.e.
//             swings a downward-pointing leg to the robot's left (+y).
//
// Groups (in this order; FeatureSet can select a subset), dimension, unit — definition:
//   state                14  rad     the 14 state joint positions q (model::kJointNames order).
//                                     Not the 69-d imitation observation: its clock and reference
//                                     halves are not the robot's state, and pelvis orientation
//                                     and velocities appear below as named features.
//   action               10  rad     the policy's residual delta-a on the reference motor
//                                     targets (env/imitation.h), model::kMotorNames order.
//   action_norm           1  rad     |delta-a|_2.
//   leg_roll              2  rad     [left, right] angle of the vector from the hip (origin of the
//                                     hip roll joint, fixed in the pelvis) to the foot point, in
//                                     the pelvis frame, projected on the pelvis y-z plane:
//                                     atan2(v_y, -v_z). 0 = foot straight below the hip.
//   leg_pitch             2  rad     [left, right] the same vector projected on the pelvis x-z
//                                     plane: atan2(-v_x, -v_z). A leg reaching forward (foot
//                                     ahead of the hip) has a NEGATIVE pitch.
//   pelvis_pitch          1  rad     pitch of the pelvis orientation (z-y-x Euler angles:
//                                     asin(2(w q_y - q_z q_x))), positive nose down.
//   hip_yaw               2  rad     [left, right] the hip yaw joints (q[1], q[8]).
//   foot_pitch            2  rad     [left, right] angle of the foot's toe axis below the world
//                                     horizontal plane: asin(-t_z), positive toe down, 0 = sole
//                                     level; independent of the foot's yaw.
//   foot_force            2  N       [left, right] vertical ground reaction force on each foot
//                                     (the z force of SensorSnapshot::foot_wrench); 0 in flight.
//   com_velocity          3  m/s     [sagittal, lateral, vertical] CoM velocity, heading frame.
//   com_angular_momentum  3  kg m^2/s [sagittal, lateral, vertical] axes of the angular momentum
//                                     about the CoM, heading frame (a 3-vector rather than its
//                                     norm: the sign of a roll or pitch rate matters to balance).
//   com_to_feet_center    3  m       [sagittal, lateral, vertical] CoM minus the midpoint of the
//                                     two foot points, heading frame (the vertical part is the
//                                     CoM height over the feet).
// 45 dimensions in all.
//
// Foot points and orientations come from forward kinematics of the bare robot model
// (urdf/cassie.xml) at the reading's 14 joint positions and pelvis pose — what a robot's
// encoders and state estimator determine — so SensorSnapshot::foot_position is not read (in the
// simulation it is the same point). CoM position, velocity and angular momentum and the foot
// wrenches are taken from the reading.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "cassie_irl/model/cassie_index.h"
#include "cassie_irl/model/cassie_layout.h"
#include "cassie_irl/model/mujoco_model.h"
#include "cassie_irl/sim/cassie_sim.h"

namespace cassie_irl::analysis {

using MotorAction = std::array<double, model::kNumMotors>;  // delta-a, kMotorNames order

// every feature of the table, by name (units and frames as in the header comment)
struct LocomotionFeatures {
  std::array<double, model::kNumJoints> state{};
  MotorAction action{};
  double action_norm = 0.0;
  std::array<double, model::kNumLegs> leg_roll{}, leg_pitch{};
  double pelvis_pitch = 0.0;
  std::array<double, model::kNumLegs> hip_yaw{}, foot_pitch{}, foot_force{};
  std::array<double, 3> com_velocity{};          // sagittal, lateral, vertical
  std::array<double, 3> com_angular_momentum{};  // heading frame
  std::array<double, 3> com_to_feet_center{};    // heading frame
  // kinematics the features were computed from (world frame), for checks and plots
  std::array<std::array<double, 3>, model::kNumLegs> foot_point{};  // FK foot points
  double pelvis_yaw = 0.0;                                          // heading (rad)
};

struct FeatureGroup {
  std::string name;  // e.g. "foot_force"
  std::string unit;  // e.g. "N"
  int dim = 0;
  int offset = 0;                       // first index in the flat feature vector
  std::vector<std::string> components;  // dim names, e.g. {"left", "right"}
  std::string description;
};

// the names of all groups in the canonical order
const std::vector<std::string>& allFeatureGroupNames();

// Computes the features of readings and writes them as flat vectors of the selected groups.
// Holds scratch MuJoCo data for the kinematics: one instance per thread.
class FeatureSet {
 public:
  // robot_model: the bare robot MJCF (relative paths from the package root); groups: names from
  // allFeatureGroupNames(), in any order, each at most once (empty = all, canonical order).
  // Throws ModelError when the model cannot be loaded, ConfigError for an unknown or repeated
  // group name.
  explicit FeatureSet(const std::vector<std::string>& groups = {}, const std::string& robot_model = "urdf/cassie.xml");

  int dim() const { return dim_; }
  const std::vector<FeatureGroup>& groups() const { return groups_; }
  // index of a group in groups(); throws ConfigError naming the available groups
  int groupIndex(const std::string& name) const;
  // one name per dimension, "group" for 1-d groups and "group.component" otherwise
  std::vector<std::string> dimensionNames() const;
  // one unit per dimension
  std::vector<std::string> dimensionUnits() const;

  // every feature of one reading; throws InvalidArgument when the reading or action holds a
  // non-finite value or the pelvis quaternion is zero
  LocomotionFeatures computeAll(const sim::SensorSnapshot& s, const MotorAction& action);
  // the selected groups of one reading as dim() values
  void compute(const sim::SensorSnapshot& s, const MotorAction& action, double* out);
  std::vector<double> compute(const sim::SensorSnapshot& s, const MotorAction& action);
  // the selected groups of a computed feature record (dim() values)
  void flatten(const LocomotionFeatures& f, double* out) const;

  const mjModel* model() const { return model_.get(); }

 private:
  model::MjModelPtr model_;
  model::MjDataPtr data_;
  model::CassieIndex index_;
  std::array<int, model::kNumLegs> hip_body_{};
  std::array<int, model::kNumLegs> foot_touch_site_{};  // the touch box: its x axis is the sole's
  std::vector<FeatureGroup> groups_;
  std::vector<int> group_ids_;  // canonical index of each selected group
  int dim_ = 0;
};

}  // namespace cassie_irl::analysis
