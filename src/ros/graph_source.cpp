#include "cassie_irl/ros/graph_source.h"

#include <cassie_irl/ResetEpisode.h>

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
  target_pub_ = nh.advertise<PDTarget>(config.ns + "/pd_target", 10);
  state_sub_ =
      nh.subscribe(config.ns + "/state", 100, &GraphSource::onState, this, ::ros::TransportHints().tcpNoDelay());
  reset_client_ = nh.serviceClient<ResetEpisode>(config.ns + "/reset_episode");
}

void GraphSource::onState(const CassieState::ConstPtr& msg) {
  Received r;
  std::string error;
  if (!readStateMsg(*msg, r.snapshot, &error)) {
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
  }
  cv_.notify_one();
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
}

bool GraphSource::rejoin() {
  Received r;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (queue_.empty()) return false;
    r = std::move(queue_.back());  // the newest: the one the bridge waits on
    queue_.clear();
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
  double delta[env::kActDim];
  for (int k = 0; k < env::kActDim; ++k) {
    if (!std::isfinite(actions[k])) throw InvalidArgument("graph source: the action holds a non-finite value");
    delta[k] = env_.action_scale * actions[k];
  }
  const sim::MotorCommand command = gait::referenceCommand(view_->aim(current_.step), delta, &lower_, &upper_);
  answer(current_, command);
  view_->action(command.q, current_.step, applied_);  // as ImitationEnv's rewards see it
}

void GraphSource::receive() {
  const double* applied = applied_;
  Received n = next();
  while (n.episode == current_.episode && n.step != current_.step + 1) n = next();  // left over: skip
  if (n.episode != current_.episode) {
    // someone else reset the bridge (a reset_episode call): the episode ends here, cut short
    ROS_WARN_STREAM_THROTTLE(5.0, "graph source: the bridge started episode "
                                      << n.episode << " unasked; the current episode counts as truncated");
    std::copy(obs_.begin(), obs_.end(), final_obs_.begin());
    rewards_[0] = 0.0;
    terminated_[0] = 0;
    truncated_[0] = 1;
    current_ = n;
    view_->observation(current_.snapshot, current_.step, obs_.data());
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
