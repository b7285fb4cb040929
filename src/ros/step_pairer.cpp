#include "cassie_irl/ros/step_pairer.h"

#include "cassie_irl/ros/conversions.h"

namespace cassie_irl::graph {
namespace {

constexpr std::size_t kKeep = 64;  // (episode, step) entries kept while waiting for a partner

template <typename Map>
void prune(Map& m) {
  while (m.size() > kKeep) m.erase(m.begin());
}

}  // namespace

StepPairer::StepPairer(std::string who, std::function<void(const Step&)> on_step)
    : who_(std::move(who)), on_step_(std::move(on_step)) {}

void StepPairer::onState(const CassieState::ConstPtr& msg) {
  sim::SensorSnapshot s;
  std::string error;
  if (!readStateMsg(*msg, s, &error)) {
    ROS_WARN_STREAM_THROTTLE(1.0, who_ << ": rejected state (" << error << "), " << ++rejected_ << " so far");
    return;
  }
  states_[{msg->episode, msg->step}] = {s, msg->header.stamp};
  prune(states_);
  if (msg->step > 0) completeIfReady(msg->episode, msg->step - 1);
}

void StepPairer::onTarget(const PDTarget::ConstPtr& msg) {
  if (msg->mode == PDTarget::MODE_DAMPING) return;
  sim::MotorCommand t;
  std::string error;
  if (!readPdTargetMsg(*msg, t, &error)) {
    ROS_WARN_STREAM_THROTTLE(1.0, who_ << ": rejected PD target (" << error << "), " << ++rejected_ << " so far");
    return;
  }
  targets_[{msg->episode, msg->step}] = t.q;
  prune(targets_);
  completeIfReady(msg->episode, msg->step);
}

void StepPairer::completeIfReady(std::uint64_t episode, std::uint64_t step) {
  const auto s = states_.find({episode, step});
  const auto t = targets_.find({episode, step});
  const auto next = states_.find({episode, step + 1});
  if (s == states_.end() || t == targets_.end() || next == states_.end()) return;
  on_step_(Step{episode, step, s->second.first, t->second, next->second.first, next->second.second});
  // each step is handed on once; state k + 1 stays: it is state k of the next step
  states_.erase(s);
  targets_.erase(t);
}

}  // namespace cassie_irl::graph
