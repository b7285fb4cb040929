// The PD law the UDP driver runs at 2 kHz on the user's side (a Cassie in low-level mode takes
// torques only), the same law the simulated drives run (sim/motor_model.h):
//   tau = kp (q* - q) + kd (qd* - qd) + tau_ff      (joint side, per motor)
// clamped to each motor's output torque limit (model::motorSpec: 112.5, 112.5, 195.2, 195.2,
// 45 N m). A motor whose measured position is not finite gets the damping torque -kd qd (kd of
// the command, or the published gain when the command's is 0); one whose velocity is not finite
// gets zero. Never throws; a non-finite torque never leaves this function.
#pragma once

#include <algorithm>
#include <cmath>

#include "cassie_irl/sim/motor_model.h"

namespace cassie_irl::hw {

// the motors' output torque limits (N m), model::kMotorNames order
inline sim::MotorArray motorTorqueLimits() {
  sim::MotorArray l{};
  for (std::size_t m = 0; m < model::kNumMotors; ++m) l[m] = model::motorSpec(m).outputTorqueLimit();
  return l;
}

// the damping torque of one motor: -kd qd (kd: the published gain unless given), zero when qd is
// not finite
inline double dampingTorque(std::size_t motor, double qd, double kd = 0.0) noexcept {
  if (!std::isfinite(qd)) return 0.0;
  const double gain = (std::isfinite(kd) && kd > 0.0) ? kd : model::motorSpec(motor).kd;
  return -gain * qd;
}

// true when motor m's set points are finite and its gains >= 0 (a command the law may run)
inline bool motorCommandUsable(const sim::MotorCommand& c, std::size_t m) noexcept {
  return std::isfinite(c.q[m]) && std::isfinite(c.qd[m]) && std::isfinite(c.kp[m]) && std::isfinite(c.kd[m]) &&
         std::isfinite(c.tau_ff[m]) && c.kp[m] >= 0.0 && c.kd[m] >= 0.0;
}

// q, qd: the measured joint-side position and velocity of the 10 motor joints
inline sim::MotorArray pdTorque(const sim::MotorCommand& c, const sim::MotorArray& q, const sim::MotorArray& qd,
                                const sim::MotorArray& limit) noexcept {
  sim::MotorArray tau{};
  for (std::size_t m = 0; m < model::kNumMotors; ++m) {
    double t;
    const bool command_ok = motorCommandUsable(c, m);
    if (!command_ok || !std::isfinite(q[m])) {
      t = dampingTorque(m, qd[m], command_ok ? c.kd[m] : 0.0);
    } else if (!std::isfinite(qd[m])) {
      t = 0.0;
    } else {
      t = c.kp[m] * (c.q[m] - q[m]) + c.kd[m] * (c.qd[m] - qd[m]) + c.tau_ff[m];
    }
    if (!std::isfinite(t)) t = 0.0;
    tau[m] = std::clamp(t, -limit[m], limit[m]);
  }
  return tau;
}

}  // namespace cassie_irl::hw
