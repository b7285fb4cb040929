#include "cassie_irl/ros/demonstrations.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <sstream>
#include <utility>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/ros/bag_structure.h"
#include "cassie_irl/ros/conversions.h"
#include "cassie_irl/ros/step_pairer.h"
#include "cassie_irl/ros/wire_checked.h"
#include "cassie_irl/sim/sim_config.h"

namespace cassie_irl::graph {
namespace {

using Fail = std::function<void(const std::string&)>;

// the checked message, or null when the bag's connection carries another type; throws
// std::runtime_error naming the field when the bytes do not fit (reported as a damaged message)
template <class Message>
boost::shared_ptr<wire::WireChecked<Message>> instantiateChecked(const rosbag::MessageInstance& m) {
  auto checked = m.instantiate<wire::WireChecked<Message>>();
  if (checked && !checked->problem.empty()) throw std::runtime_error(checked->problem);
  return checked;
}

// one message of the bag into the pairer; fail() throws. A damaged message refuses the whole bag
// (a damping target too, though it is then skipped: the safety fallback is no demonstration)
void readMessage(const rosbag::MessageInstance& m, const DemonstrationReaderConfig& c, env::StepPairer& pairer,
                 const Fail& fail) {
  std::string error;
  if (m.getTopic() == c.state_topic) {
    const auto checked = instantiateChecked<CassieState>(m);
    if (!checked) fail("topic " + c.state_topic + " does not carry cassie_irl/CassieState");
    const CassieState* msg = &checked->msg;
    env::StreamState s;
    if (!readStreamState(*msg, s, &error)) {
      fail("state of episode " + std::to_string(msg->episode) + " step " + std::to_string(msg->step) + ": " + error);
    }
    pairer.addState(s);
  } else {
    const auto checked = instantiateChecked<PDTarget>(m);
    if (!checked) fail("topic " + c.target_topic + " does not carry cassie_irl/PDTarget");
    const PDTarget* msg = &checked->msg;
    env::StreamTarget t;
    if (!readStreamTarget(*msg, t, &error)) {
      fail("PD target of episode " + std::to_string(msg->episode) + " step " + std::to_string(msg->step) + ": " +
           error);
    }
    if (msg->mode == PDTarget::MODE_DAMPING) return;
    pairer.addTarget(t);
  }
}

// the transitions are stored as floats: a finite double beyond float's range would become inf
void requireFloat(const std::vector<double>& v, const std::string& what, const env::ControlStep& r, const Fail& fail) {
  constexpr double kMax = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!(std::abs(v[i]) <= kMax)) {
      std::ostringstream value;
      value << v[i];
      fail("the " + what + " of episode " + std::to_string(r.episode) + " step " + std::to_string(r.step) + " holds " +
           value.str() + " at index " + std::to_string(i) +
           ", which is not finite or too large for the float transitions (|x| <= 3.4e38); the recording is "
           "corrupt: record the episode again");
    }
  }
}

}  // namespace

std::vector<env::ControlStep> readRecordedSteps(const std::string& bag_path, const DemonstrationReaderConfig& c,
                                                DemonstrationStats* stats) {
  auto fail = [&](const std::string& what) { throw ConfigError("demonstration bag '" + bag_path + "': " + what); };
  if (!std::filesystem::exists(bag_path)) {
    fail("cannot be read: there is no such file; record one with launch/demonstrations.launch");
  }
  if (std::filesystem::is_directory(bag_path)) fail("is a folder, not a bag file: name the .bag file in it");
  // rosbag_storage reads a damaged bag's lengths and offsets unchecked (bag_structure.h)
  if (const std::string problem = bagStructureProblem(bag_path); !problem.empty()) {
    fail("is damaged: " + problem + "; check the file with `rosbag check " + bag_path + "`, try `rosbag reindex " +
         bag_path + "` if its recording was cut off, else record it again");
  }
  rosbag::Bag bag;
  try {
    bag.open(bag_path, rosbag::bagmode::Read);
  } catch (const rosbag::BagUnindexedException& e) {
    fail(std::string("has no index (") + e.what() + "): its recording was cut off; repair it with `rosbag reindex " +
         bag_path + "` (which keeps the original as .orig.bag) and read it again");
  } catch (const rosbag::BagException& e) {
    // a recording cut off (killed, disk full) leaves a bag without its index at the end
    fail(std::string("cannot be read (") + e.what() + "); check it with `rosbag check " + bag_path +
         "`; a bag whose recording was cut off is repaired with `rosbag reindex " + bag_path + "`");
  }
  // the one pairer, unbounded: a bag is read to its end before its steps are judged
  std::vector<env::ControlStep> steps;
  env::StepPairer pairer([&steps](const env::ControlStep& k) { steps.push_back(k); }, 0);
  // where the reading stands, for the message of a damaged bag
  long index = -1;
  std::string topic;
  try {
    rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{c.state_topic, c.target_topic}));
    for (const rosbag::MessageInstance& m : view) {
      ++index;
      topic = m.getTopic();
      readMessage(m, c, pairer, fail);
    }
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    // garbled bytes surface as a wire-layout problem (wire_layout.h: an array or string length
    // past the message's bytes), ros::serialization's "Buffer Overrun" or a rosbag::BagFormatException
    const std::string where = index < 0 ? std::string("its index")
                                        : "message " + std::to_string(index) + (topic.empty() ? "" : " on " + topic);
    fail("is damaged: " + where + " cannot be read (" + e.what() + "); check the file with `rosbag check " + bag_path +
         "`, try `rosbag reindex " + bag_path + "` if its recording was cut off, else record it again");
  }
  const env::StepPairingStats& ps = pairer.stats();
  if (ps.states == 0)
    fail("no messages on " + c.state_topic + " (record the state topic, e.g. with launch/demonstrations.launch)");
  if (ps.targets == 0) fail("no messages on " + c.target_topic + " (record the PD-target topic too)");
  const std::vector<env::StepPairer::Key> orphans = pairer.targetsWithoutState();
  if (!orphans.empty()) {
    fail("the PD target of episode " + std::to_string(orphans.front().first) + " step " +
         std::to_string(orphans.front().second) +
         " answers no recorded state (mismatched steps: was the bag cut, or recorded from two graphs?)");
  }
  // in (episode, step) order, whatever order the topics interleaved in
  std::stable_sort(steps.begin(), steps.end(), [](const env::ControlStep& x, const env::ControlStep& y) {
    return std::make_pair(x.episode, x.step) < std::make_pair(y.episode, y.step);
  });
  DemonstrationStats st;
  st.states = static_cast<long>(ps.states);
  st.targets = static_cast<long>(ps.targets);
  std::uint64_t last_episode = ~0ULL;
  for (const env::ControlStep& r : steps) {
    ++st.transitions;
    if (r.episode != last_episode) ++st.episodes, last_episode = r.episode;
  }
  if (steps.empty()) fail("holds no complete (state, target, next state) triple");
  if (stats) *stats = st;
  return steps;
}

env::StreamViewFiles streamViewFiles(const DemonstrationReaderConfig& c) {
  env::StreamViewFiles f;
  f.model = c.model_path;
  f.trajectory = c.trajectory;
  f.env_config = "";
  f.start_phase = c.start_phase;
  f.action_scale = c.action_scale;
  return f;
}

rl::ReplayBuffer readDemonstrations(const std::string& bag_path, const DemonstrationReaderConfig& c,
                                    DemonstrationStats* stats) {
  const std::vector<env::ControlStep> steps = readRecordedSteps(bag_path, c, stats);
  const Fail fail = [&](const std::string& what) {
    throw ConfigError("demonstration bag '" + bag_path + "': " + what);
  };
  const env::ImitationStreamView view_of = env::loadStreamView(streamViewFiles(c)).view;
  rl::ReplayBuffer buffer(static_cast<long>(steps.size()), env::kObsDim, env::kActDim);
  std::vector<double> obs(env::kObsDim), next(env::kObsDim), action(env::kActDim);
  for (const env::ControlStep& r : steps) {
    view_of.observation(r.state, r.step, obs.data());
    view_of.observation(r.next_state, r.step + 1, next.data());
    view_of.action(r.target.q, r.step, action.data());
    requireFloat(obs, "observation", r, fail);
    requireFloat(next, "next observation", r, fail);
    requireFloat(action, "action", r, fail);
    const bool terminal = r.next_done && r.next_done_reason != CassieState::DONE_TIME_LIMIT;
    buffer.add(obs.data(), action.data(), 0.0, next.data(), terminal);
  }
  return buffer;
}

}  // namespace cassie_irl::graph
