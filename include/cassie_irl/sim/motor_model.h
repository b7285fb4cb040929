// Cassie's joint-level PD loop and motor model, run at every physics step:
//   tau = kp (q* - q) + kd (qd* - qd) + tau_ff            (joint side)
//   motor torque = tau / gear, clamped to the speed-dependent limit
//     tlim = clamp(2 tmax (1 - |w| / wmax), 0, tmax),  w = gear * qd (motor speed)
//   and delivered after a fixed delay (published figure: about 3 ms).
#pragma once

#include <array>
#include <vector>

#include "cassie_irl/model/cassie_layout.h"

namespace cassie_irl::sim {

using MotorArray = std::array<double, model::kNumMotors>;

// the command the motor drives take, per motor (joint-side units: rad, rad/s, N m/rad,
// N m s/rad, N m)
struct MotorCommand {
  MotorArray q{};
  MotorArray qd{};
  MotorArray kp{};
  MotorArray kd{};
  MotorArray tau_ff{};

  // all-zero gains except kd: the safe command when a controller has nothing valid to send
  static MotorCommand damping(double kd_scale = 1.0);
  // position targets q with the published gains and zero velocity target / feed-forward
  static MotorCommand withDefaultGains(const MotorArray& q);
  // from vectors of any size; throws InvalidArgument naming the field when a vector is not
  // of size 10 or holds a non-finite value
  static MotorCommand fromVectors(const std::vector<double>& q, const std::vector<double>& qd,
                                  const std::vector<double>& kp, const std::vector<double>& kd,
                                  const std::vector<double>& tau_ff);
  // throws InvalidArgument naming the field and motor of the first non-finite or negative-gain entry
  void validate() const;
};

struct MotorModelConfig {
  int delay_steps = 6;  // physics steps of torque delay (6 x 0.5 ms = 3 ms)
  bool speed_limit = true;
};

class MotorModel {
 public:
  explicit MotorModel(const MotorModelConfig& config = {});

  void reset();
  // a drive that differs from the commanded one (sim/perturbation.h): torque limits x strength,
  // kp and kd x gain_scale, and a torque delay of delay_steps physics steps (the delay line is
  // emptied: call between episodes). Throws InvalidArgument on a negative value.
  void setPerturbation(double strength, double gain_scale, int delay_steps);
  int delaySteps() const { return static_cast<int>(delay_line_.size()) - 1; }
  // one PD/motor update: joint-side position/velocity of the 10 motor joints in, motor-side
  // torque commands (MuJoCo ctrl) out
  void update(const MotorCommand& target, const double* joint_q, const double* joint_qd, double* ctrl_out);
  // joint-side torque delivered by the last update (after delay and limits)
  const MotorArray& deliveredTorque() const { return delivered_; }

 private:
  MotorModelConfig config_;
  double strength_ = 1.0, gain_scale_ = 1.0;
  std::vector<MotorArray> delay_line_;  // ring buffer of motor-side torques
  std::size_t head_ = 0;
  MotorArray delivered_{};
};

}  // namespace cassie_irl::sim
