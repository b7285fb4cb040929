#include "cassie_irl/ros/demonstrations.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <map>
#include <utility>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/model/mujoco_model.h"
#include "cassie_irl/ros/conversions.h"
#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl::graph {
namespace {

struct RecordedState {
  sim::SensorSnapshot snapshot;
  bool done = false;
  std::uint8_t reason = CassieState::DONE_NONE;
  double stamp = 0.0;
};

}  // namespace

std::vector<RecordedStep> readRecordedSteps(const std::string& bag_path, const DemonstrationReaderConfig& c,
                                            DemonstrationStats* stats) {
  auto fail = [&](const std::string& what) { throw ConfigError("demonstration bag '" + bag_path + "': " + what); };
  rosbag::Bag bag;
  try {
    bag.open(bag_path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    fail(std::string("cannot be read (") + e.what() + "); record one with launch/demonstrations.launch");
  }
  using Key = std::pair<std::uint64_t, std::uint64_t>;  // (episode, step)
  std::map<Key, RecordedState> states;
  std::map<Key, sim::PdTarget> targets;
  rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{c.state_topic, c.target_topic}));
  for (const rosbag::MessageInstance& m : view) {
    std::string error;
    if (m.getTopic() == c.state_topic) {
      const auto msg = m.instantiate<CassieState>();
      if (!msg) fail("topic " + c.state_topic + " does not carry cassie_irl/CassieState");
      RecordedState r;
      if (!readStateMsg(*msg, r.snapshot, &error)) {
        fail("state of episode " + std::to_string(msg->episode) + " step " + std::to_string(msg->step) + ": " + error);
      }
      r.done = msg->done;
      r.reason = msg->done_reason;
      r.stamp = msg->header.stamp.toSec();
      states[{msg->episode, msg->step}] = r;
    } else {
      const auto msg = m.instantiate<PDTarget>();
      if (!msg) fail("topic " + c.target_topic + " does not carry cassie_irl/PDTarget");
      sim::PdTarget t;
      if (!readPdTargetMsg(*msg, t, &error)) {
        fail("PD target of episode " + std::to_string(msg->episode) + " step " + std::to_string(msg->step) + ": " + error);
      }
      if (msg->mode == PDTarget::MODE_DAMPING) continue;  // the safety fallback is no demonstration
      targets[{msg->episode, msg->step}] = t;
    }
  }
  if (states.empty()) fail("no messages on " + c.state_topic + " (record the state topic, e.g. with launch/demonstrations.launch)");
  if (targets.empty()) fail("no messages on " + c.target_topic + " (record the PD-target topic too)");

  std::vector<RecordedStep> steps;
  steps.reserve(targets.size());
  DemonstrationStats st;
  st.states = static_cast<long>(states.size());
  st.targets = static_cast<long>(targets.size());
  std::uint64_t last_episode = ~0ULL;
  for (const auto& [key, target] : targets) {
    const auto s = states.find(key);
    if (s == states.end()) {
      fail("the PD target of episode " + std::to_string(key.first) + " step " + std::to_string(key.second) +
           " answers no recorded state (mismatched steps: was the bag cut, or recorded from two graphs?)");
    }
    if (s->second.done) continue;  // nothing is applied after an episode's last state
    const auto after = states.find({key.first, key.second + 1});
    if (after == states.end()) continue;  // the bag ends before the next state
    RecordedStep r;
    r.episode = key.first;
    r.step = key.second;
    r.state = s->second.snapshot;
    r.next_state = after->second.snapshot;
    r.target = target;
    r.stamp = s->second.stamp;
    r.next_done = after->second.done;
    r.next_done_reason = after->second.reason;
    steps.push_back(r);
    ++st.transitions;
    if (key.first != last_episode) ++st.episodes, last_episode = key.first;
  }
  if (steps.empty()) fail("holds no complete (state, target, next state) triple");
  if (stats) *stats = st;
  return steps;
}

rl::ReplayBuffer readDemonstrations(const std::string& bag_path, const DemonstrationReaderConfig& c,
                                    DemonstrationStats* stats) {
  const std::vector<RecordedStep> steps = readRecordedSteps(bag_path, c, stats);
  const model::LoadedModel lm = model::loadMjcf(sim::resolvePath(c.model_path));
  const env::ImitationStreamView view_of(
      std::make_shared<const gait::ReferenceTrajectory>(gait::ReferenceTrajectory::load(sim::resolvePath(c.trajectory))),
      model::CassieIndex::resolve(lm.model.get(), false), c.action_scale, c.start_phase);
  rl::ReplayBuffer buffer(static_cast<long>(steps.size()), env::kObsDim, env::kActDim);
  std::vector<double> obs(env::kObsDim), next(env::kObsDim), action(env::kActDim);
  for (const RecordedStep& r : steps) {
    view_of.observation(r.state, r.step, obs.data());
    view_of.observation(r.next_state, r.step + 1, next.data());
    view_of.action(r.target.q, r.step, action.data());
    const bool terminal = r.next_done && r.next_done_reason != CassieState::DONE_TIME_LIMIT;
    buffer.add(obs.data(), action.data(), 0.0, next.data(), terminal);
  }
  return buffer;
}

}  // namespace cassie_irl::graph
