// The one pairer of states and PD targets into control steps (env/step_pairing.h): each rule in a
// test that fails on a pairer without it, and the bag reader (ros/demonstrations.h) giving the
// steps the pairer gives on the same recorded sequence.
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/env/step_pairing.h"
#include "cassie_irl/ros/conversions.h"
#include "cassie_irl/ros/demonstrations.h"
#include "cassie_irl/ros/step_pairer.h"
#include "cassie_irl/ros/wire_checked.h"
#include "wire_bytes.h"

using namespace cassie_irl;
using Key = env::StepPairer::Key;

namespace {

// a state whose snapshot says which (episode, step) and which copy (`tag`) it is
env::StreamState state(std::uint64_t episode, std::uint64_t step, bool done = false, double tag = 0.0) {
  env::StreamState s;
  s.episode = episode;
  s.step = step;
  s.snapshot.step = step;
  s.snapshot.time = 1000.0 * static_cast<double>(episode) + static_cast<double>(step) + tag;
  s.snapshot.q[0] = tag;
  s.done = done;
  s.done_reason = done ? CassieState::DONE_FELL : CassieState::DONE_NONE;
  s.stamp_ns = 1'700'000'000'123'456'789ULL + 30'000'000ULL * (100 * episode + step);  // wall time, to the ns
  return s;
}

env::StreamTarget target(std::uint64_t episode, std::uint64_t step, double tag = 0.0) {
  env::StreamTarget t;
  t.episode = episode;
  t.step = step;
  sim::MotorArray q{};
  q[0] = 1000.0 * static_cast<double>(episode) + static_cast<double>(step) + tag;
  q[1] = tag;
  t.command = sim::MotorCommand::withDefaultGains(q);
  return t;
}

struct Collector {
  std::vector<env::ControlStep> steps;
  env::StepPairer pairer;
  explicit Collector(std::size_t keep = env::StepPairer::kDefaultKeep)
      : pairer([this](const env::ControlStep& k) { steps.push_back(k); }, keep) {}
  std::vector<Key> keys() const {
    std::vector<Key> out;
    for (const env::ControlStep& k : steps) out.emplace_back(k.episode, k.step);
    return out;
  }
};

// states 0..n of an episode, each followed by the target answering it (none for the last)
void playEpisode(env::StepPairer& p, std::uint64_t episode, std::uint64_t n, bool last_done = true) {
  for (std::uint64_t k = 0; k <= n; ++k) {
    p.addState(state(episode, k, last_done && k == n));
    if (k < n) p.addTarget(target(episode, k));
  }
}

}  // namespace

TEST(StepPairing, InOrderStreamGivesEachStepOnceWithStateTargetAndNextState) {
  Collector c;
  playEpisode(c.pairer, 3, 5);
  ASSERT_EQ(c.steps.size(), 5u);
  for (std::uint64_t k = 0; k < 5; ++k) {
    const env::ControlStep& s = c.steps[k];
    EXPECT_EQ(s.episode, 3u);
    EXPECT_EQ(s.step, k);
    EXPECT_EQ(s.state.time, 3000.0 + k);
    EXPECT_EQ(s.next_state.time, 3000.0 + k + 1);
    EXPECT_EQ(s.target.q[0], 3000.0 + k);
    EXPECT_EQ(s.stamp_ns, state(3, k).stamp_ns);
    EXPECT_EQ(s.next_stamp_ns, state(3, k + 1).stamp_ns);
    EXPECT_EQ(s.next_done, k == 4) << "step " << k;
    EXPECT_EQ(s.next_done_reason, k == 4 ? CassieState::DONE_FELL : CassieState::DONE_NONE);
  }
  EXPECT_EQ(c.pairer.stats().steps, 5u);
  // the stamp survives the way back to ROS exactly (a wall-clock stamp does not fit a double's ns)
  EXPECT_EQ(graph::rosTime(c.steps[0].next_stamp_ns).toNSec(), state(3, 1).stamp_ns);
}

TEST(StepPairing, TheTwoTopicsMayInterleaveInAnyOrder) {
  // the target before its state, and state k arriving after its target and state k + 1
  Collector c;
  c.pairer.addTarget(target(0, 0));
  c.pairer.addState(state(0, 0));
  c.pairer.addState(state(0, 1));
  EXPECT_EQ(c.keys(), (std::vector<Key>{{0, 0}}));
  c.pairer.addTarget(target(0, 2));
  c.pairer.addState(state(0, 3));
  c.pairer.addTarget(target(0, 1));  // step 1 completes: state 2 is still missing
  EXPECT_EQ(c.keys(), (std::vector<Key>{{0, 0}}));
  c.pairer.addState(state(0, 2));  // completes step 1 and step 2
  EXPECT_EQ(c.keys(), (std::vector<Key>{{0, 0}, {0, 1}, {0, 2}}));
  EXPECT_EQ(c.steps[2].next_state.time, 3.0);
  EXPECT_EQ(c.steps[2].target.q[0], 2.0);
}

TEST(StepPairing, AMissingTargetCostsItsStepAlone) {
  Collector c;
  for (std::uint64_t k = 0; k <= 6; ++k) {
    c.pairer.addState(state(0, k));
    if (k < 6 && k != 2) c.pairer.addTarget(target(0, k));
  }
  EXPECT_EQ(c.keys(), (std::vector<Key>{{0, 0}, {0, 1}, {0, 3}, {0, 4}, {0, 5}}));
}

TEST(StepPairing, AMissingStateCostsTheStepsOnEitherSide) {
  Collector c;
  for (std::uint64_t k = 0; k <= 6; ++k) {
    if (k != 3) c.pairer.addState(state(0, k));
    if (k < 6) c.pairer.addTarget(target(0, k));
  }
  // step 2 has no state 3, step 3 no state 3 itself; steps never pair across a gap in the numbers
  EXPECT_EQ(c.keys(), (std::vector<Key>{{0, 0}, {0, 1}, {0, 4}, {0, 5}}));
  EXPECT_EQ(c.pairer.targetsWithoutState(), (std::vector<Key>{{0, 3}}));
}

TEST(StepPairing, ATargetForAStateWhoseStepIsDoneMakesNoSecondStep) {
  Collector c;
  playEpisode(c.pairer, 0, 4, false);
  ASSERT_EQ(c.steps.size(), 4u);
  // a late target for state 1 (its step went on with the first one), then the state again
  c.pairer.addTarget(target(0, 1, 0.5));
  c.pairer.addState(state(0, 1, false, 0.5));
  c.pairer.addState(state(0, 4));
  EXPECT_EQ(c.steps.size(), 4u);
  EXPECT_EQ(c.steps[1].target.q[1], 0.0);  // the step carries the target that completed it
  EXPECT_EQ(c.pairer.stats().duplicates, 2u);
}

TEST(StepPairing, NoStepStartsFromAnEpisodesLastState) {
  // the policy answers the done state (sim_bridge waits for that answer before it resets); even a
  // later state numbered k + 1 in the same episode makes no step from it
  Collector c;
  playEpisode(c.pairer, 0, 3, true);
  c.pairer.addTarget(target(0, 3));
  c.pairer.addState(state(0, 4));
  EXPECT_EQ(c.keys(), (std::vector<Key>{{0, 0}, {0, 1}, {0, 2}}));
  EXPECT_EQ(c.pairer.stats().answered_done, 1u);
  // the same when the target arrives before the done state
  Collector d;
  d.pairer.addState(state(0, 0));
  d.pairer.addTarget(target(0, 0));
  d.pairer.addTarget(target(0, 1));
  d.pairer.addState(state(0, 1, true));
  d.pairer.addState(state(0, 2));
  EXPECT_EQ(d.keys(), (std::vector<Key>{{0, 0}}));
  EXPECT_EQ(d.pairer.stats().answered_done, 1u);
}

TEST(StepPairing, AnEpisodeRestartedMidWayLeavesItsLastStepIncomplete) {
  // episode 0 is reset at step 3 (reset_episode: no done state): the target answering state 3 is
  // followed by episode 1's first state, which belongs to no step of episode 0
  Collector c;
  for (std::uint64_t k = 0; k <= 3; ++k) {
    c.pairer.addState(state(0, k));
    c.pairer.addTarget(target(0, k));
  }
  playEpisode(c.pairer, 1, 3);
  EXPECT_EQ(c.keys(), (std::vector<Key>{{0, 0}, {0, 1}, {0, 2}, {1, 0}, {1, 1}, {1, 2}}));
  EXPECT_EQ(c.steps[3].state.time, 1000.0);
  EXPECT_EQ(c.pairer.stats().restarts, 0u);
}

TEST(StepPairing, ASourceStartingOverPairsOnlyItsOwnMessages) {
  // a bridge respawned mid-episode numbers episodes from 0 again: the old run's target for
  // (0, 2) and its steps handed on must neither complete nor block the new run's steps
  Collector c;
  c.pairer.addState(state(0, 0, false, 0.25));
  c.pairer.addTarget(target(0, 0, 0.25));
  c.pairer.addState(state(0, 1, false, 0.25));
  c.pairer.addTarget(target(0, 1, 0.25));
  c.pairer.addState(state(0, 2, false, 0.25));
  c.pairer.addTarget(target(0, 2, 0.25));  // the old run ends here
  ASSERT_EQ(c.steps.size(), 2u);
  // the new run; its state 3 overtakes its target for state 2
  c.pairer.addState(state(0, 0));
  c.pairer.addTarget(target(0, 0));
  c.pairer.addState(state(0, 1));
  c.pairer.addTarget(target(0, 1));
  c.pairer.addState(state(0, 2));
  c.pairer.addState(state(0, 3));
  c.pairer.addTarget(target(0, 2));
  ASSERT_EQ(c.keys(), (std::vector<Key>{{0, 0}, {0, 1}, {0, 0}, {0, 1}, {0, 2}}));
  for (std::size_t i = 2; i < c.steps.size(); ++i) {
    EXPECT_EQ(c.steps[i].state.q[0], 0.0) << "step " << c.steps[i].step << " holds a state of the old run";
    EXPECT_EQ(c.steps[i].target.q[1], 0.0) << "step " << c.steps[i].step << " holds a target of the old run";
  }
  EXPECT_EQ(c.pairer.stats().restarts, 1u);
}

TEST(StepPairing, DuplicatedMessagesGiveEachStepOnce) {
  Collector c;
  for (std::uint64_t k = 0; k <= 5; ++k) {
    c.pairer.addState(state(0, k));
    c.pairer.addState(state(0, k));
    if (k < 5) {
      c.pairer.addTarget(target(0, k));
      c.pairer.addTarget(target(0, k));
    }
  }
  EXPECT_EQ(c.keys(), (std::vector<Key>{{0, 0}, {0, 1}, {0, 2}, {0, 3}, {0, 4}}));
  // a copy of a held message replaces it (the last wins): the target for state 6 sent twice
  c.pairer.addTarget(target(0, 5, 0.5));
  c.pairer.addTarget(target(0, 5, 0.75));
  c.pairer.addState(state(0, 6));
  ASSERT_EQ(c.steps.size(), 6u);
  EXPECT_EQ(c.steps[5].target.q[1], 0.75);
  // copies arriving late, after their steps were handed on
  c.pairer.addState(state(0, 2));
  c.pairer.addTarget(target(0, 2));
  c.pairer.addState(state(0, 3));
  EXPECT_EQ(c.steps.size(), 6u);
  EXPECT_EQ(c.pairer.stats().states, 7u);
  EXPECT_EQ(c.pairer.stats().targets, 6u);
}

TEST(StepPairing, MemoryIsBoundedAndPairingGoesOnAfterALongGap) {
  Collector c(8);
  // 100 states whose targets are lost, then a target for a state long gone
  for (std::uint64_t k = 0; k < 100; ++k) c.pairer.addState(state(0, k));
  c.pairer.addTarget(target(0, 3));
  c.pairer.addState(state(0, 4));  // a late copy of a pruned state: held again, but state 3 is gone
  EXPECT_TRUE(c.steps.empty());
  c.pairer.addTarget(target(0, 98));
  EXPECT_EQ(c.keys(), (std::vector<Key>{{0, 98}}));
  // unbounded: everything is kept for the end of a bag
  Collector u(0);
  for (std::uint64_t k = 0; k < 100; ++k) u.pairer.addState(state(0, k));
  u.pairer.addTarget(target(0, 3));
  EXPECT_EQ(u.keys(), (std::vector<Key>{{0, 3}}));
}

// ---------------------------------------------------------------- the bag reader and the pairer
namespace {

struct Message {
  bool is_state;
  env::StreamState s;
  env::StreamTarget t;
  std::uint8_t mode = PDTarget::MODE_CONTROL;
};

// what a graph records: two episodes (the first falls, the policy answers its done state), a lost
// target, a damping target (the safety fallback), a target overtaking its state, a duplicate
std::vector<Message> recordedSequence() {
  std::vector<Message> m;
  auto st = [&](env::StreamState s) { m.push_back({true, std::move(s), {}}); };
  auto tg = [&](env::StreamTarget t, std::uint8_t mode = PDTarget::MODE_CONTROL) {
    m.push_back({false, {}, std::move(t), mode});
  };
  for (std::uint64_t k = 0; k <= 6; ++k) {
    st(state(0, k, k == 6));
    if (k == 2) continue;  // lost
    tg(target(0, k));      // k == 6: the answer to the done state
    if (k == 4) {
      // the safety fallback after the policy's answer: skipped, so it does not replace it
      env::StreamTarget damping = target(0, k);
      damping.command = sim::MotorCommand::damping();
      tg(damping, PDTarget::MODE_DAMPING);
    }
  }
  for (std::uint64_t k = 0; k <= 4; ++k) {
    if (k == 1) {
      tg(target(1, 1));  // recorded before its state
      st(state(1, 1));
      continue;
    }
    st(state(1, k));
    if (k == 3) st(state(1, k));
    if (k < 4) tg(target(1, k));
  }
  return m;
}

}  // namespace

TEST(StepPairing, TheBagReaderGivesThePairersStepsOnARecordedSequence) {
  const std::vector<Message> sequence = recordedSequence();
  const std::string path = "/tmp/cassie_irl_test_step_pairing.bag";
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    for (std::size_t i = 0; i < sequence.size(); ++i) {
      const Message& m = sequence[i];
      const ::ros::Time at(10.0 + 0.001 * static_cast<double>(i));  // record order is bag order
      if (m.is_state) {
        graph::StateMeta meta;
        meta.stamp = graph::rosTime(m.s.stamp_ns);
        meta.episode = m.s.episode;
        meta.step = m.s.step;
        meta.done = m.s.done;
        meta.done_reason = m.s.done_reason;
        CassieState msg;
        graph::createStateMsg(m.s.snapshot, meta, msg);
        bag.write("/cassie/state", at, msg);
      } else {
        std_msgs::Header h;
        PDTarget msg;
        graph::createPdTargetMsg(m.t.command, h, m.t.episode, m.t.step, m.mode, msg);
        bag.write("/cassie/pd_target", at, msg);
      }
    }
  }
  // the bag read back, as the pairer gets it, message by message
  Collector c;
  {
    rosbag::Bag bag(path, rosbag::bagmode::Read);
    for (const rosbag::MessageInstance& mi : rosbag::View(bag)) {
      std::string error;
      if (const auto s = mi.instantiate<CassieState>()) {
        env::StreamState in;
        ASSERT_TRUE(graph::readStreamState(*s, in, &error)) << error;
        c.pairer.addState(in);
      } else if (const auto t = mi.instantiate<PDTarget>()) {
        if (t->mode == PDTarget::MODE_DAMPING) continue;
        env::StreamTarget in;
        ASSERT_TRUE(graph::readStreamTarget(*t, in, &error)) << error;
        c.pairer.addTarget(in);
      }
    }
  }
  const std::vector<Key> expected{{0, 0}, {0, 1}, {0, 3}, {0, 4}, {0, 5}, {1, 0}, {1, 1}, {1, 2}, {1, 3}};
  EXPECT_EQ(c.keys(), expected);

  graph::DemonstrationStats stats;
  const std::vector<env::ControlStep> read = graph::readRecordedSteps(path, {}, &stats);
  ASSERT_EQ(read.size(), expected.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    const env::ControlStep& a = read[i];
    const env::ControlStep& b = c.steps[i];
    EXPECT_EQ(std::make_pair(a.episode, a.step), expected[i]);
    EXPECT_EQ(a.state.time, b.state.time) << "step " << i;
    EXPECT_EQ(a.next_state.time, b.next_state.time) << "step " << i;
    EXPECT_EQ(a.target.q, b.target.q) << "step " << i;
    EXPECT_EQ(a.stamp_ns, b.stamp_ns) << "step " << i;
    EXPECT_EQ(a.next_done, b.next_done) << "step " << i;
  }
  // the damping target for state 4 did not replace the policy's
  EXPECT_EQ(read[3].target.q[0], 4.0);
  EXPECT_EQ(read[3].target.kp, sim::MotorCommand::withDefaultGains({}).kp);
  EXPECT_TRUE(read[4].next_done);
  EXPECT_EQ(stats.transitions, 9);
  EXPECT_EQ(stats.episodes, 2);
  EXPECT_EQ(stats.states, 12);   // 7 + 5, the duplicate once
  EXPECT_EQ(stats.targets, 10);  // 6 (state 2's lost, the damping one skipped) + 4
}

namespace {
// `m`'s wire bytes read as roscpp's subscription reads them, into the checked type
template <class M>
graph::wire::CheckedPtr<M> received(const std::vector<std::uint8_t>& bytes) {
  auto out = boost::make_shared<graph::wire::WireChecked<M>>();
  std::vector<std::uint8_t> copy = bytes;
  ::ros::serialization::IStream in(copy.data(), static_cast<std::uint32_t>(copy.size()));
  ::ros::serialization::deserialize(in, *out);
  return out;
}
}  // namespace

// reward_net and feature_attribution take their states and targets through the wire check: a
// message whose first array's length prefix says 5e7 elements (400 MB that roscpp would allocate)
// is dropped and counted, and the steps around it pair as before
TEST(StepPairing, TheScoringNodesStreamDropsGarbledMessagesAndGoesOn) {
  ::ros::Time::init();  // the throttled warning reads the clock
  std::vector<env::ControlStep> steps;
  graph::StepStream stream("test", [&](const env::ControlStep& k) { steps.push_back(k); });
  auto stateMsg = [](std::uint64_t step) {
    graph::StateMeta meta;
    meta.stamp = ::ros::Time(1.0 + 0.03 * static_cast<double>(step));
    meta.step = step;
    CassieState msg;
    graph::createStateMsg(state(0, step).snapshot, meta, msg);
    return msg;
  };
  auto stateBytes = [&](std::uint64_t step) { return cassie_irl::test::wireBytes(stateMsg(step)); };
  auto targetBytes = [](std::uint64_t step) {
    std_msgs::Header h;
    PDTarget msg;
    graph::createPdTargetMsg(target(0, step).command, h, 0, step, PDTarget::MODE_CONTROL, msg);
    return cassie_irl::test::wireBytes(msg);
  };
  // the garbled copies: cut after the first array's length prefix, which says 5e7
  auto garbled = [](std::vector<std::uint8_t> bytes, std::size_t prefix_at) {
    const std::uint32_t huge = 50'000'000u;
    std::memcpy(bytes.data() + prefix_at, &huge, 4);
    bytes.resize(prefix_at + 4);
    return bytes;
  };
  // a state: header (seq, stamp, frame id), episode, step, episode_time; a target: header (an
  // empty frame id), episode, step
  const std::size_t state_prefix = 12 + 4 + stateMsg(0).header.frame_id.size() + 24;
  const auto bad_state = received<CassieState>(garbled(stateBytes(0), state_prefix));
  const auto bad_target = received<PDTarget>(garbled(targetBytes(0), 16 + 16));
  EXPECT_NE(bad_state->problem.find("50000000 elements"), std::string::npos) << bad_state->problem;
  EXPECT_NE(bad_target->problem.find("50000000 elements"), std::string::npos) << bad_target->problem;
  stream.onState(received<CassieState>(stateBytes(0)));
  stream.onState(bad_state);
  stream.onTarget(bad_target);
  stream.onTarget(received<PDTarget>(targetBytes(0)));
  stream.onState(received<CassieState>(stateBytes(1)));
  EXPECT_EQ(stream.rejected(), 2u);
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_EQ(steps[0].step, 0u);
}
