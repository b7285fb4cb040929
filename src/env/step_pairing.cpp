#include "cassie_irl/env/step_pairing.h"

namespace cassie_irl::env {

StepPairer::StepPairer(OnStep on_step, std::size_t keep) : on_step_(std::move(on_step)), keep_(keep) {}

template <typename Container>
void StepPairer::prune(Container& c) {
  if (keep_ == 0) return;
  while (c.size() > keep_) c.erase(c.begin());
}

void StepPairer::startOver() {
  states_.clear();
  targets_.clear();
  handed_on_.clear();
  ++stats_.restarts;
}

void StepPairer::addState(const StreamState& s) {
  const Key key{s.episode, s.step};
  // the source started over: nothing held belongs to what comes now
  if (any_state_ && s.step == 0 && key < newest_state_) {
    startOver();
    newest_state_ = key;
  }
  if (!any_state_ || newest_state_ < key) newest_state_ = key;
  any_state_ = true;

  const auto held = states_.find(key);
  if (held != states_.end()) {
    held->second = s;  // the last copy wins
  } else if (handed_on_.count(key)) {
    ++stats_.duplicates;  // its step is done
    return;
  } else {
    states_.emplace(key, s);
    ++stats_.states;
  }
  // no step starts from an episode's last state
  if (s.done) {
    if (targets_.erase(key)) ++stats_.answered_done;
  }
  if (s.step > 0) completeIfReady({s.episode, s.step - 1});
  if (!s.done) completeIfReady(key);
  prune(states_);
}

void StepPairer::addTarget(const StreamTarget& t) {
  const Key key{t.episode, t.step};
  const auto held = targets_.find(key);
  if (held != targets_.end()) {
    held->second = t.command;  // the last copy wins
  } else if (handed_on_.count(key)) {
    ++stats_.duplicates;
    return;
  } else {
    ++stats_.targets;
    const auto s = states_.find(key);
    if (s != states_.end() && s->second.done) {
      ++stats_.answered_done;
      return;
    }
    targets_.emplace(key, t.command);
  }
  completeIfReady(key);
  prune(targets_);
}

void StepPairer::completeIfReady(const Key& k) {
  const auto s = states_.find(k);
  const auto t = targets_.find(k);
  const Key after{k.first, k.second + 1};
  const auto next = states_.find(after);
  if (s == states_.end() || t == targets_.end() || next == states_.end()) return;
  ControlStep step;
  step.episode = k.first;
  step.step = k.second;
  step.state = s->second.snapshot;
  step.next_state = next->second.snapshot;
  step.target = t->second;
  step.stamp_ns = s->second.stamp_ns;
  step.next_stamp_ns = next->second.stamp_ns;
  step.next_done = next->second.done;
  step.next_done_reason = next->second.done_reason;
  targets_.erase(t);
  handed_on_.insert(k);
  prune(handed_on_);
  ++stats_.steps;
  // a state is let go once its own step and the one before it (none before step 0) are handed
  // on; an episode's last state stays (until pruned), to recognise the target answering it
  auto release = [this](const Key& j) {
    const auto it = states_.find(j);
    if (it == states_.end() || it->second.done) return;
    const bool before_done = j.second == 0 || handed_on_.count({j.first, j.second - 1});
    if (handed_on_.count(j) && before_done) states_.erase(it);
  };
  release(k);
  release(after);
  on_step_(step);
}

std::vector<StepPairer::Key> StepPairer::targetsWithoutState() const {
  std::vector<Key> out;
  for (const auto& [key, target] : targets_) {
    if (!states_.count(key)) out.push_back(key);
  }
  return out;
}

}  // namespace cassie_irl::env
