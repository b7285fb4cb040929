#include "cassie_irl/ros/step_pairer.h"

#include "cassie_irl/ros/conversions.h"

namespace cassie_irl::graph {

bool readStreamState(const CassieState& msg, env::StreamState& s, std::string* error) {
  if (!readStateMsg(msg, s.snapshot, error)) return false;
  s.episode = msg.episode;
  s.step = msg.step;
  s.done = msg.done;
  s.done_reason = msg.done_reason;
  s.stamp_ns = msg.header.stamp.toNSec();
  return true;
}

bool readStreamTarget(const PDTarget& msg, env::StreamTarget& t, std::string* error) {
  if (!readPdTargetMsg(msg, t.command, error)) return false;
  t.episode = msg.episode;
  t.step = msg.step;
  return true;
}

StepStream::StepStream(std::string who, std::function<void(const env::ControlStep&)> on_step)
    : who_(std::move(who)), pairer_(std::move(on_step)) {}

void StepStream::onState(const wire::CheckedPtr<CassieState>& checked) {
  env::StreamState s;
  std::string error = checked->problem;
  if (!error.empty() || !readStreamState(checked->msg, s, &error)) {
    ROS_WARN_STREAM_THROTTLE(1.0, who_ << ": rejected state (" << error << "), " << ++rejected_ << " so far");
    return;
  }
  const std::uint64_t restarts = pairer_.stats().restarts;
  pairer_.addState(s);
  if (pairer_.stats().restarts != restarts) {
    ROS_WARN_STREAM(who_ << ": episode " << s.episode
                         << " step 0 after later states: the stream started over "
                            "(a restarted bridge or a replayed bag); the steps held so far are dropped");
  }
}

void StepStream::onTarget(const wire::CheckedPtr<PDTarget>& checked) {
  env::StreamTarget t;
  std::string error = checked->problem;
  if (error.empty() && checked->msg.mode == PDTarget::MODE_DAMPING) return;
  if (!error.empty() || !readStreamTarget(checked->msg, t, &error)) {
    ROS_WARN_STREAM_THROTTLE(1.0, who_ << ": rejected PD target (" << error << "), " << ++rejected_ << " so far");
    return;
  }
  pairer_.addTarget(t);
}

}  // namespace cassie_irl::graph
