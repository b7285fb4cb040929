#include "cassie_irl/hw/sim_robot.h"

#include <cmath>

#include "cassie_irl/common/errors.h"

namespace cassie_irl::hw {
namespace {

timespec addNs(timespec t, long ns) {
  t.tv_nsec += ns;
  while (t.tv_nsec >= 1000000000L) {
    t.tv_nsec -= 1000000000L;
    t.tv_sec += 1;
  }
  return t;
}

double diffNs(const timespec& a, const timespec& b) {  // a - b
  return static_cast<double>(a.tv_sec - b.tv_sec) * 1e9 + static_cast<double>(a.tv_nsec - b.tv_nsec);
}

}  // namespace

SimRobot::SimRobot(sim::CassieSim& sim, double physics_rate) : sim_(sim), rate_(physics_rate) {
  if (!(std::isfinite(physics_rate) && physics_rate > 0.0)) {
    throw InvalidArgument("SimRobot: the physics rate must be > 0 Hz, not " + std::to_string(physics_rate));
  }
  period_ns_ = static_cast<long>(std::llround(1e9 / physics_rate));
}

ReadStatus SimRobot::read(double) noexcept {
  timespec now;
  if (!started_) {
    clock_gettime(CLOCK_MONOTONIC, &next_);
    started_ = true;
  }
  next_ = addNs(next_, period_ns_);
  clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next_, nullptr);
  clock_gettime(CLOCK_MONOTONIC, &now);
  if (diffNs(now, next_) > 20.0 * static_cast<double>(period_ns_)) next_ = now;
  return ReadStatus::kOk;
}

void SimRobot::write() noexcept { last_status_ = sim_.stepPhysics(1, /*read_sensors=*/false); }

std::string SimRobot::describe() const { return "CassieSim " + sim_.config().model_path; }

}  // namespace cassie_irl::hw
