#include "cassie_irl/analysis/gait_events.h"

#include <algorithm>
#include <cmath>

#include "cassie_irl/common/errors.h"

namespace cassie_irl::analysis {

void GaitEventConfig::validate() const {
  if (!std::isfinite(touchdown_force) || !std::isfinite(liftoff_force) || liftoff_force < 0.0 ||
      liftoff_force >= touchdown_force) {
    throw ConfigError(
        "gait events: the thresholds must satisfy 0 <= liftoff_force < touchdown_force "
        "(got liftoff " +
        std::to_string(liftoff_force) + " N, touchdown " + std::to_string(touchdown_force) +
        " N); e.g. 20 and 50 N for Cassie");
  }
  if (min_samples < 1) {
    throw ConfigError("gait events: min_samples must be at least 1 (got " + std::to_string(min_samples) + ")");
  }
}

std::string toString(GaitEventType type) { return type == GaitEventType::kTouchdown ? "touchdown" : "liftoff"; }

GaitEventDetector::GaitEventDetector(const GaitEventConfig& config) : config_(config) { config_.validate(); }

void GaitEventDetector::reset() {
  contact_ = {};
  pending_ = {};
  next_sample_ = 0;
}

std::vector<GaitEvent> GaitEventDetector::update(const std::array<double, model::kNumLegs>& force) {
  for (double f : force) {
    if (!std::isfinite(f)) {
      throw InvalidArgument("gait events: non-finite foot force at sample " + std::to_string(next_sample_) +
                            "; drop or interpolate that sample");
    }
  }
  std::vector<GaitEvent> events;
  const std::int64_t sample = next_sample_++;
  for (std::size_t l = 0; l < model::kNumLegs; ++l) {
    if (sample == 0) {
      contact_[l] = force[l] >= 0.5 * (config_.touchdown_force + config_.liftoff_force);
      continue;
    }
    // a foot changes state only across the threshold of the other state (hysteresis)
    const bool beyond = contact_[l] ? force[l] <= config_.liftoff_force : force[l] >= config_.touchdown_force;
    pending_[l] = beyond ? pending_[l] + 1 : 0;
    if (pending_[l] < config_.min_samples) continue;
    contact_[l] = !contact_[l];
    events.push_back({sample - (config_.min_samples - 1), static_cast<int>(l),
                      contact_[l] ? GaitEventType::kTouchdown : GaitEventType::kLiftoff});
    pending_[l] = 0;
  }
  return events;
}

std::vector<GaitEvent> detectGaitEvents(const std::vector<std::array<double, model::kNumLegs>>& vertical_force,
                                        const GaitEventConfig& config) {
  GaitEventDetector detector(config);
  std::vector<GaitEvent> all;
  for (const auto& f : vertical_force) {
    const std::vector<GaitEvent> e = detector.update(f);
    all.insert(all.end(), e.begin(), e.end());
  }
  // with min_samples > 1 a later-dated event of one leg can be confirmed before an earlier one
  // of the other
  std::stable_sort(all.begin(), all.end(), [](const GaitEvent& a, const GaitEvent& b) {
    return a.sample != b.sample ? a.sample < b.sample : a.leg < b.leg;
  });
  return all;
}

}  // namespace cassie_irl::analysis
