// Touchdown and lift-off of each foot, detected from the vertical ground force with hysteresis:
// a foot in the air touches down when its force rises to touchdown_force, and a foot on the
// ground lifts off when its force falls to liftoff_force. The gap between the two thresholds
// keeps a force that hovers near one threshold (impact ringing, heel-toe roll, noise) from
// producing a burst of events; min_samples additionally asks that the new state hold for that
// many consecutive samples before it counts (the event is dated to the first of them).
//
// The first sample only sets the initial state (in contact when its force is at least the
// midpoint of the thresholds); it produces no event.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "cassie_irl/model/cassie_layout.h"

namespace cassie_irl::analysis {

struct GaitEventConfig {
  double touchdown_force = 50.0;  // N: rising to this starts contact (~15% of Cassie's weight)
  double liftoff_force = 20.0;    // N: falling to this ends contact
  int min_samples = 1;            // consecutive samples a new state must hold
  // throws ConfigError naming the value when the thresholds are not 0 <= liftoff < touchdown
  // or min_samples < 1
  void validate() const;
};

enum class GaitEventType { kTouchdown, kLiftoff };

struct GaitEvent {
  std::int64_t sample = 0;  // index of the first sample in the new state (0-based)
  int leg = 0;              // 0 left, 1 right (model::Leg)
  GaitEventType type = GaitEventType::kTouchdown;
};

// "touchdown" / "liftoff"
std::string toString(GaitEventType type);

// one sample at a time (a live stream); events come out when they are confirmed, i.e.
// min_samples - 1 samples after the sample they are dated to
class GaitEventDetector {
 public:
  explicit GaitEventDetector(const GaitEventConfig& config = {});  // validates the config

  // the vertical force of each foot [left, right] (N) at the next sample; returns the events it
  // confirms (0, 1 or 2). Throws InvalidArgument on a non-finite force.
  std::vector<GaitEvent> update(const std::array<double, model::kNumLegs>& vertical_force);
  // contact state of each foot as of the last confirmed event (false before the first sample)
  const std::array<bool, model::kNumLegs>& inContact() const { return contact_; }
  std::int64_t samples() const { return next_sample_; }
  void reset();

 private:
  GaitEventConfig config_;
  std::array<bool, model::kNumLegs> contact_{};
  std::array<int, model::kNumLegs> pending_{};  // consecutive samples beyond the threshold
  std::int64_t next_sample_ = 0;
};

// the events of a whole sequence of per-foot vertical forces, sorted by sample then leg
std::vector<GaitEvent> detectGaitEvents(const std::vector<std::array<double, model::kNumLegs>>& vertical_force,
                                        const GaitEventConfig& config = {});

}  // namespace cassie_irl::analysis
