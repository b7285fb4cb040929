// Foot contact from what a Cassie measures: the shin spring deflection (the encoder of the *_shin
// joint, rest 0) and the heel spring deflection (recovered from the tarsus angle through the
// achilles rod closure, LegKinematics::heelSpringDeflection). A loaded leg compresses both springs
// (negative deflection); their weighted sum is a vertical contact force estimate, and contact is
// that force with hysteresis, so a foot does not chatter in and out of the filter at touch-down.
//
// The force map is a calibrated linear one, F_z = -(shin_gain * shin + heel_gain * heel) (N),
// clamped at 0: fitted by least squares to the simulator's vertical foot force over 10 s of the
// expert walking (residual RMS 33-38 N of forces up to 575 N). It is not k / lever arm of one
// spring, because the achilles rod shares the load between the springs in a posture-dependent way,
// and in the simulator the rod's connect constraint is soft (it stretches about 1.8x the heel angle
// a rigid rod would give, a constant scale the fit absorbs). On a robot, refit the two gains from a
// standing calibration (body weight on one foot, then two).
#pragma once

#include <array>
#include <cstddef>

#include "cassie_irl/model/cassie_layout.h"

namespace cassie_irl::estimation {

struct ContactConfig {
  double shin_gain = 1300.0;  // N per rad of shin spring compression
  double heel_gain = 1650.0;  // N per rad of heel spring compression (as the rod closure gives it)
  double force_on = 60.0;     // N: a foot enters contact above this estimated force
  double force_off = 35.0;    // N: and leaves it below this (force_off < force_on: hysteresis)
  int min_ticks = 4;          // ticks the force must stay beyond a threshold before the state flips
};

class ContactDetector {
 public:
  explicit ContactDetector(const ContactConfig& config = {}) : config_(config) {}

  // one tick: the springs' deflections (rad) of leg `leg`; returns the contact state. Non-finite
  // deflections keep the previous state (and force).
  bool update(std::size_t leg, double shin_deflection, double heel_deflection) noexcept;
  void reset() noexcept;

  bool contact(std::size_t leg) const { return contact_[leg]; }
  // vertical contact force estimate (N, >= 0) as of the last update
  double force(std::size_t leg) const { return force_[leg]; }
  // the map alone, without state
  double forceOf(double shin_deflection, double heel_deflection) const noexcept;
  const ContactConfig& config() const { return config_; }

 private:
  ContactConfig config_;
  std::array<bool, model::kNumLegs> contact_{};
  std::array<double, model::kNumLegs> force_{};
  std::array<int, model::kNumLegs> pending_{};  // ticks the opposite state has been indicated
};

}  // namespace cassie_irl::estimation
