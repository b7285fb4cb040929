#include "cassie_irl/sim/motor_model.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "cassie_irl/common/errors.h"

namespace cassie_irl::sim {
namespace {

constexpr double kRpmToRadPerSec = 2.0 * M_PI / 60.0;

void copyChecked(const std::vector<double>& v, MotorArray& out, const char* field) {
  if (v.size() != model::kNumMotors) {
    throw InvalidArgument(std::string("PD target field '") + field + "' has " + std::to_string(v.size()) +
                          " entries; Cassie has " + std::to_string(model::kNumMotors) +
                          " motors (order: cassie_irl::model::kMotorNames)");
  }
  std::copy(v.begin(), v.end(), out.begin());
}

}  // namespace

MotorCommand MotorCommand::damping(double kd_scale) {
  MotorCommand t;
  for (std::size_t k = 0; k < model::kNumMotors; ++k) t.kd[k] = kd_scale * model::motorSpec(k).kd;
  return t;
}

MotorCommand MotorCommand::withDefaultGains(const MotorArray& q) {
  MotorCommand t;
  t.q = q;
  for (std::size_t k = 0; k < model::kNumMotors; ++k) {
    t.kp[k] = model::motorSpec(k).kp;
    t.kd[k] = model::motorSpec(k).kd;
  }
  return t;
}

MotorCommand MotorCommand::fromVectors(const std::vector<double>& q, const std::vector<double>& qd,
                                       const std::vector<double>& kp, const std::vector<double>& kd,
                                       const std::vector<double>& tau_ff) {
  MotorCommand t;
  copyChecked(q, t.q, "position");
  copyChecked(qd, t.qd, "velocity");
  copyChecked(kp, t.kp, "kp");
  copyChecked(kd, t.kd, "kd");
  copyChecked(tau_ff, t.tau_ff, "torque");
  t.validate();
  return t;
}

void MotorCommand::validate() const {
  const std::pair<const MotorArray*, const char*> fields[] = {
      {&q, "position"}, {&qd, "velocity"}, {&kp, "kp"}, {&kd, "kd"}, {&tau_ff, "torque"}};
  for (const auto& [arr, name] : fields) {
    for (std::size_t k = 0; k < model::kNumMotors; ++k) {
      const double v = (*arr)[k];
      if (!std::isfinite(v)) {
        throw InvalidArgument(std::string("PD target field '") + name + "' of motor " +
                              std::string(model::kMotorNames[k]) + " is not finite (" + std::to_string(v) +
                              "); send finite numbers or the damping command");
      }
      if ((arr == &kp || arr == &kd) && v < 0.0) {
        throw InvalidArgument(std::string("PD gain '") + name + "' of motor " + std::string(model::kMotorNames[k]) +
                              " is negative (" + std::to_string(v) + "); gains must be >= 0");
      }
    }
  }
}

MotorModel::MotorModel(const MotorModelConfig& config) : config_(config) {
  if (config_.delay_steps < 0) {
    throw InvalidArgument("motor delay_steps must be >= 0, got " + std::to_string(config_.delay_steps));
  }
  delay_line_.resize(static_cast<std::size_t>(config_.delay_steps) + 1);
  reset();
}

void MotorModel::setPerturbation(double strength, double gain_scale, int delay_steps) {
  if (!(strength >= 0) || !(gain_scale >= 0) || delay_steps < 0) {
    throw InvalidArgument("motor perturbation needs strength >= 0, gain scale >= 0 and delay >= 0 steps, got " +
                          std::to_string(strength) + ", " + std::to_string(gain_scale) + ", " +
                          std::to_string(delay_steps));
  }
  strength_ = strength;
  gain_scale_ = gain_scale;
  delay_line_.assign(static_cast<std::size_t>(delay_steps) + 1, MotorArray{});
  reset();
}

void MotorModel::reset() {
  for (auto& slot : delay_line_) slot.fill(0.0);
  head_ = 0;
  delivered_.fill(0.0);
}

void MotorModel::update(const MotorCommand& target, const double* joint_q, const double* joint_qd, double* ctrl_out) {
  MotorArray& slot = delay_line_[head_];
  for (std::size_t k = 0; k < model::kNumMotors; ++k) {
    const model::MotorSpec& spec = model::motorSpec(k);
    const double tau =
        gain_scale_ * (target.kp[k] * (target.q[k] - joint_q[k]) + target.kd[k] * (target.qd[k] - joint_qd[k])) +
        target.tau_ff[k];
    const double tmax = strength_ * spec.motor_torque_limit;
    double limit = tmax;
    if (config_.speed_limit) {
      const double w = std::abs(joint_qd[k] * spec.gear);
      const double wmax = spec.no_load_rpm * kRpmToRadPerSec;
      limit = std::clamp(2.0 * tmax * (1.0 - w / wmax), 0.0, limit);
    }
    slot[k] = std::clamp(tau / spec.gear, -limit, limit);
  }
  // the slot written delay_steps updates ago is the one after head_ in the ring
  head_ = (head_ + 1) % delay_line_.size();
  const MotorArray& out = delay_line_[head_];
  for (std::size_t k = 0; k < model::kNumMotors; ++k) {
    ctrl_out[k] = out[k];
    delivered_[k] = out[k] * model::motorSpec(k).gear;
  }
}

}  // namespace cassie_irl::sim
