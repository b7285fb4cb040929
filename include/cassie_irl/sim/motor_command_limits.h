// The bounds a PD target must lie within before a driver applies it (sim_bridge's target intake,
// the hardware contract's "refuse a target ... use the last valid one"):
//
//   field     accepted                                                   default
//   position  the motor joint's range (the model's) +- position_margin   0.1 rad
//             (kp = 0: the position commands nothing; the range is then
//             widened to include 0, the damping command's placeholder)
//   velocity  |v| <= max_velocity                                        20 rad/s (no-load joint
//                                                                        speeds: 8.5-12.1 rad/s)
//   kp        0 <= kp <= max_kp                                          1000 N m/rad (published <= 100)
//   kd        0 <= kd <= max_kd                                          100 N m s/rad (published <= 10)
//   torque    |tau| <= max_torque[m]: max_torque_scale x the motor's     3 x 112.5/112.5/195.2/
//             joint-side output limit (cassie_layout.h); the drive       195.2/45 N m
//             clamps to 1x anyway, a saturating controller (the standing
//             controller asked 1.7x) is not refused, a broken sender is
//
// and every value finite. All joint side, motors in the order of model::kMotorNames.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include "cassie_irl/model/cassie_index.h"
#include "cassie_irl/sim/motor_model.h"

namespace cassie_irl::sim {

struct MotorCommandLimits {
  MotorArray position_lower{};  // rad, the joint range of each motor's joint
  MotorArray position_upper{};
  double position_margin = 0.1;  // rad accepted beyond the range
  double max_velocity = 20.0;    // rad/s
  double max_kp = 1000.0;        // N m/rad
  double max_kd = 100.0;         // N m s/rad
  MotorArray max_torque{};       // N m, |feed-forward| per motor

  // the model's motor joint ranges (model::motorJointLimits) and max_torque_scale x each motor's
  // output torque limit; the scalar bounds keep their defaults. Throws InvalidArgument when
  // max_torque_scale is not finite and > 0.
  static MotorCommandLimits fromModel(const mjModel* m, const model::CassieIndex& ix, double max_torque_scale = 3.0);
  // throws InvalidArgument naming the first bound that is not finite, negative, or a range whose
  // lower end lies above its upper end
  void validate() const;
};

// true when every field of t is finite and within limits; otherwise false and *error (when not
// null) names the field, the motor, the value and the accepted range, e.g.
// "position[3] (left_knee) = 1e+30 rad is outside [-2.962, -0.5458] (the joint range +- position_margin)".
// Never throws but for an allocation failure while writing *error.
bool checkMotorCommand(const MotorCommand& t, const MotorCommandLimits& limits, std::string* error);

}  // namespace cassie_irl::sim
