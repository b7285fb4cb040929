#include "cassie_irl/estimation/contact_detector.h"

#include <algorithm>
#include <cmath>

namespace cassie_irl::estimation {

double ContactDetector::forceOf(double shin, double heel) const noexcept {
  return std::max(0.0, -(config_.shin_gain * shin + config_.heel_gain * heel));
}

bool ContactDetector::update(std::size_t leg, double shin, double heel) noexcept {
  if (leg >= model::kNumLegs) return false;
  if (!std::isfinite(shin) || !std::isfinite(heel)) return contact_[leg];
  const double f = forceOf(shin, heel);
  force_[leg] = f;
  // a flip needs min_ticks consecutive ticks beyond the threshold on the other side: one noisy
  // sample near the threshold does not add or drop a foot in the filter
  const bool indicates_flip = contact_[leg] ? f < config_.force_off : f > config_.force_on;
  pending_[leg] = indicates_flip ? pending_[leg] + 1 : 0;
  if (pending_[leg] >= std::max(1, config_.min_ticks)) {
    contact_[leg] = !contact_[leg];
    pending_[leg] = 0;
  }
  return contact_[leg];
}

void ContactDetector::reset() noexcept {
  contact_.fill(false);
  force_.fill(0.0);
  pending_.fill(0);
}

}  // namespace cassie_irl::estimation
