#include "cassie_irl/sim/motor_command_limits.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cassie_irl/common/errors.h"

namespace cassie_irl::sim {
namespace {

// "field[m] (motor) = value unit is outside [lo, hi] (why)"
bool outside(std::string* error, const char* field, std::size_t m, double value, const char* unit, double lo, double hi,
             const char* why) {
  if (error) {
    std::ostringstream s;
    s.precision(4);
    s << field << "[" << m << "] (" << model::kMotorNames[m] << ") = " << value << " " << unit;
    if (!std::isfinite(value)) {
      s << " is not finite";
    } else {
      s << " is outside [" << lo << ", " << hi << "] (" << why << ")";
    }
    *error = s.str();
  }
  return false;
}

bool within(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

void requireBound(bool ok, const std::string& what) {
  if (!ok) throw InvalidArgument("PD target limits: " + what);
}

}  // namespace

MotorCommandLimits MotorCommandLimits::fromModel(const mjModel* m, const model::CassieIndex& ix,
                                                 double max_torque_scale) {
  requireBound(std::isfinite(max_torque_scale) && max_torque_scale > 0.0,
               "max_torque_scale is " + std::to_string(max_torque_scale) + "; it must be finite and > 0");
  MotorCommandLimits l;
  model::motorJointLimits(m, ix, l.position_lower, l.position_upper);
  for (std::size_t k = 0; k < model::kNumMotors; ++k) {
    l.max_torque[k] = max_torque_scale * model::motorSpec(k).outputTorqueLimit();
  }
  l.validate();
  return l;
}

void MotorCommandLimits::validate() const {
  const auto finiteNonNegative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  requireBound(finiteNonNegative(position_margin), "position_margin must be finite and >= 0");
  requireBound(finiteNonNegative(max_velocity), "max_velocity must be finite and >= 0");
  requireBound(finiteNonNegative(max_kp), "max_kp must be finite and >= 0");
  requireBound(finiteNonNegative(max_kd), "max_kd must be finite and >= 0");
  for (std::size_t k = 0; k < model::kNumMotors; ++k) {
    const std::string motor(model::kMotorNames[k]);
    requireBound(
        std::isfinite(position_lower[k]) && std::isfinite(position_upper[k]) && position_lower[k] <= position_upper[k],
        "the position range of " + motor + " must be finite with lower <= upper");
    requireBound(finiteNonNegative(max_torque[k]), "max_torque of " + motor + " must be finite and >= 0");
  }
}

bool checkMotorCommand(const MotorCommand& t, const MotorCommandLimits& l, std::string* error) {
  for (std::size_t m = 0; m < model::kNumMotors; ++m) {
    if (!within(t.kp[m], 0.0, l.max_kp)) return outside(error, "kp", m, t.kp[m], "N m/rad", 0.0, l.max_kp, "max_kp");
    if (!within(t.kd[m], 0.0, l.max_kd)) {
      return outside(error, "kd", m, t.kd[m], "N m s/rad", 0.0, l.max_kd, "max_kd");
    }
    // a position without stiffness commands nothing: the damping command's zeros are fine
    double lo = l.position_lower[m] - l.position_margin, hi = l.position_upper[m] + l.position_margin;
    if (t.kp[m] == 0.0) {
      lo = std::min(lo, 0.0);
      hi = std::max(hi, 0.0);
    }
    if (!within(t.q[m], lo, hi)) {
      return outside(error, "position", m, t.q[m], "rad", lo, hi,
                     t.kp[m] == 0.0 ? "the joint range +- position_margin, widened to 0 as kp = 0"
                                    : "the joint range +- position_margin");
    }
    if (!within(t.qd[m], -l.max_velocity, l.max_velocity)) {
      return outside(error, "velocity", m, t.qd[m], "rad/s", -l.max_velocity, l.max_velocity, "max_velocity");
    }
    if (!within(t.tau_ff[m], -l.max_torque[m], l.max_torque[m])) {
      return outside(error, "torque", m, t.tau_ff[m], "N m", -l.max_torque[m], l.max_torque[m],
                     "max_torque_scale x the motor's output torque limit");
    }
  }
  return true;
}

}  // namespace cassie_irl::sim
