#include "cassie_irl/ros/graph_source.h"

#include <cassie_irl/ResetEpisode.h>

#include <algorithm>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/env/stream_view_factory.h"
#include "cassie_irl/ros/conversions.h"
#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl::graph {

GraphSource::GraphSource(::ros::NodeHandle nh, const GraphSourceConfig& config) : config_(config) {
  env::StreamViewFiles files;
  files.trajectory = "";  // the env config's, as ImitationEnv has it
  files.env_config = config.env_config;
  files.start_phase = config.start_phase;
  env::LoadedStreamView sv = env::loadStreamView(files);
  env_ = std::move(sv.env);
  lower_ = sv.lower;  // the limits ImitationEnv clamps to
  upper_ = sv.upper;
  view_ = std::make_unique<env::ImitationStreamView>(std::move(sv.view));
  sum_ = std::make_unique<env::RewardSum>(env_.reward_terms, sv.reference, sv.index, env::kObsDim, env::kActDim);
  obs_.assign(env::kObsDim, 0.0);
  final_obs_.assign(env::kObsDim, 0.0);
  rewards_.assign(1, 0.0);
  terminated_.assign(1, 0);
  truncated_.assign(1, 0);
  valid_.assign(1, 1);
  taken_.assign(env::kActDim, 0.0);
  if (config.local_acting) {
    // the group's policy node answers the bridge; this source listens to both
    target_sub_ =
        nh.subscribe(config.ns + "/pd_target", 100, &GraphSource::onTarget, this, ::ros::TransportHints().tcpNoDelay());
  } else {
    target_pub_ = nh.advertise<PDTarget>(config.ns + "/pd_target", 10);
  }
  state_sub_ =
      nh.subscribe(config.ns + "/state", 100, &GraphSource::onState, this, ::ros::TransportHints().tcpNoDelay());
  reset_client_ = nh.serviceClient<ResetEpisode>(config.ns + "/reset_episode");
}

void GraphSource::onState(const wire::CheckedPtr<CassieState>& checked) {
  Received r;
  std::string error = checked->problem;
  const CassieState* msg = &checked->msg;
  if (!error.empty() || !readStateMsg(*msg, r.snapshot, &error)) {
    ROS_WARN_STREAM_THROTTLE(1.0, "graph source: rejected state (" << error << ")");
    return;
  }
  r.episode = msg->episode;
  r.step = msg->step;
  r.done = msg->done;
  r.reason = msg->done_reason;
  r.header = msg->header;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(std::move(r));
    if (config_.local_acting && queue_.size() > config_.max_queue) {
      // the learner is slower than the group: keep the newest half, join the stream again there
      queue_.erase(queue_.begin(), queue_.begin() + static_cast<long>(queue_.size() / 2));
      gap_ = true;
      ROS_WARN_STREAM_THROTTLE(10.0, "graph source: " << config_.ns << " steps faster than the learner takes its "
                                                      << "transitions; dropped the oldest states held");
    }
  }
  cv_.notify_all();
}

void GraphSource::onTarget(const wire::CheckedPtr<PDTarget>& checked) {
  if (!checked->problem.empty()) {  // no PD target: not an answer of any step
    ROS_WARN_STREAM_THROTTLE(
        1.0, "graph source: refused a malformed PD target on " << config_.ns << ": " << checked->problem);
    return;
  }
  const PDTarget* msg = &checked->msg;
  Answer a;
  a.episode = msg->episode;
  a.step = msg->step;
  a.damping = msg->mode != PDTarget::MODE_CONTROL;
  if (!a.damping) {
    sim::MotorCommand t;
    std::string error;
    if (!readPdTargetMsg(*msg, t, &error)) {
      ROS_WARN_STREAM_THROTTLE(1.0, "graph source: rejected PD target on " << config_.ns << " (" << error << ")");
      a.damping = true;  // an answer, but no action to learn from
    } else {
      a.q = t.q;
    }
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    answers_.push_back(a);
    while (answers_.size() > config_.max_queue) answers_.pop_front();
  }
  cv_.notify_all();
}

bool GraphSource::takeAnswer(std::uint64_t episode, std::uint64_t step, Answer& out) {
  std::unique_lock<std::mutex> lock(mutex_);
  auto older = [&](const Answer& a) { return a.episode < episode || (a.episode == episode && a.step < step); };
  auto found = [&] {
    while (!answers_.empty() && older(answers_.front())) answers_.pop_front();
    return !answers_.empty() && answers_.front().episode == episode && answers_.front().step == step;
  };
  // the next state is here already, so its answer went out before it: a short wait covers the
  // two connections' different latencies
  if (!cv_.wait_for(lock, std::chrono::duration<double>(config_.target_timeout), found)) return false;
  out = answers_.front();
  answers_.pop_front();
  return true;
}

GraphSource::Received GraphSource::next() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!cv_.wait_for(lock, std::chrono::duration<double>(config_.state_timeout), [this] { return !queue_.empty(); })) {
    throw SimulationError("graph source: no state on " + config_.ns + "/state within " +
                          std::to_string(config_.state_timeout) +
                          " s; is a lockstep sim_bridge with episode/reference_trajectory running there?");
  }
  Received r = std::move(queue_.front());
  queue_.pop_front();
  return r;
}

void GraphSource::answer(const Received& s, const sim::MotorCommand& t) {
  if (config_.local_acting) return;  // the group's policy node answers
  PDTarget msg;
  createPdTargetMsg(t, s.header, s.episode, s.step, PDTarget::MODE_CONTROL, msg);
  target_pub_.publish(msg);
}

GraphSource::Received GraphSource::restart(const Received& last) {
  ResetEpisode srv;
  sim::ResetOptions options;  // the current terrain and seed, off the gantry
  options.on_gantry = false;
  createResetEpisodeRequest(options, srv.request);
  // the bridge handles the request between two steps; the call returns once it has
  if (!reset_client_.call(srv) || !srv.response.success) {
    throw SimulationError("graph source: " + config_.ns + "/reset_episode failed: " + srv.response.message);
  }
  const std::uint64_t episode = srv.response.episode;
  // answer the state the bridge is waiting on; skip anything before the new episode's first state
  answer(last, gait::referenceCommand(view_->aim(last.step)));
  for (;;) {
    Received r = next();
    if (r.episode >= episode && r.step == 0) return r;
    answer(r, gait::referenceCommand(view_->aim(r.step)));
  }
}

void GraphSource::reset() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.clear();
    gap_ = false;
  }
  Received r = next();
  if (r.step != 0 || r.done) r = restart(r);
  current_ = r;
  view_->observation(current_.snapshot, current_.step, obs_.data());
}

bool GraphSource::stateWaiting() {
  std::lock_guard<std::mutex> lock(mutex_);
  return !queue_.empty();
}

void GraphSource::forget() {
  std::lock_guard<std::mutex> lock(mutex_);
  queue_.clear();
  gap_ = false;
}

bool GraphSource::rejoin() {
  Received r;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (queue_.empty()) return false;
    r = std::move(queue_.back());  // the newest: the one the bridge waits on
    queue_.clear();
    gap_ = false;
  }
  if (r.step != 0 || r.done) r = restart(r);
  current_ = r;
  view_->observation(current_.snapshot, current_.step, obs_.data());
  return true;
}

void GraphSource::step(const std::vector<double>& actions) {
  if (actions.size() != static_cast<std::size_t>(env::kActDim)) {
    throw InvalidArgument("graph source: " + std::to_string(actions.size()) + " action values for one environment of " +
                          std::to_string(env::kActDim));
  }
  send(actions.data());
  receive();
}

void GraphSource::send(const double* actions) {
  if (config_.local_acting) return;  // the group's policy node acts
  double delta[env::kActDim];
  for (int k = 0; k < env::kActDim; ++k) {
    if (!std::isfinite(actions[k])) throw InvalidArgument("graph source: the action holds a non-finite value");
    delta[k] = env_.action_scale * actions[k];
  }
  const sim::MotorCommand command = gait::referenceCommand(view_->aim(current_.step), delta, &lower_, &upper_);
  answer(current_, command);
  view_->action(command.q, current_.step, applied_);  // as ImitationEnv's rewards see it
}

void GraphSource::cutShort(const Received& n, bool valid) {
  std::copy(obs_.begin(), obs_.end(), final_obs_.begin());
  rewards_[0] = 0.0;
  terminated_[0] = 0;
  truncated_[0] = 1;
  valid_[0] = valid;
  current_ = n;
  view_->observation(current_.snapshot, current_.step, obs_.data());
}

void GraphSource::receive() {
  const double* applied = applied_;
  Received n = next();
  bool gap = false;
  if (config_.local_acting) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::swap(gap, gap_);
  }
  if (gap) {
    // states were dropped: the stream goes on from here, the transition that led here is unknown
    cutShort(n, false);
    return;
  }
  while (n.episode == current_.episode && n.step != current_.step + 1) n = next();  // left over: skip
  valid_[0] = 1;
  if (config_.local_acting && n.episode == current_.episode) {
    // the action the group's policy took: the target that answered the current state
    Answer a;
    if (!takeAnswer(current_.episode, current_.step, a) || a.damping) {
      valid_[0] = 0;
    } else {
      view_->action(a.q, current_.step, applied_);
      for (int k = 0; k < env::kActDim; ++k) taken_[static_cast<std::size_t>(k)] = std::clamp(applied_[k], -1.0, 1.0);
    }
  }
  if (n.episode != current_.episode) {
    // someone else reset the bridge (a reset_episode call): the episode ends here, cut short
    ROS_WARN_STREAM_THROTTLE(5.0, "graph source: the bridge started episode "
                                      << n.episode << " unasked; the current episode counts as truncated");
    cutShort(n, !config_.local_acting);  // local acting: the answer of a cut episode is not kept
    return;
  }
  terms_ = view_->reward(n.snapshot, current_.step);
  last_rewards_ = sum_->evaluate(obs_.data(), applied, n.snapshot, view_->aimIndex(current_.step), terms_.total);
  rewards_[0] = last_rewards_.total;
  const bool fell = n.done && n.reason != CassieState::DONE_TIME_LIMIT;
  const bool low = terms_.total < env_.min_reward;
  terminated_[0] = fell || low;
  truncated_[0] = !terminated_[0] && n.done && n.reason == CassieState::DONE_TIME_LIMIT;
  view_->observation(n.snapshot, n.step, final_obs_.data());
  if (terminated_[0] || truncated_[0]) {
    if (n.done) {
      // the bridge resets by itself after the answer to its last state
      answer(n, gait::referenceCommand(view_->aim(n.step)));
      Received first = next();
      while (first.step != 0) first = next();
      current_ = first;
    } else {
      current_ = restart(n);  // r_I below min_reward: the bridge does not know that rule
    }
  } else {
    current_ = n;
  }
  view_->observation(current_.snapshot, current_.step, obs_.data());
}

}  // namespace cassie_irl::graph
