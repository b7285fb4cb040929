// Demonstration bags -> transitions of the imitation MDP: the reader reproduces the MDP's own
// observations and actions, and refuses bags it cannot trust.
#include <gtest/gtest.h>
#include <rosbag/bag.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/env/imitation.h"
#include "cassie_irl/ros/bag_structure.h"
#include "cassie_irl/ros/conversions.h"
#include "cassie_irl/ros/demonstrations.h"
#include "cassie_irl/ros/wire_layout.h"
#include "wire_bytes.h"

using namespace cassie_irl;

namespace {

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

struct Recorded {
  std::vector<std::vector<double>> obs, actions;
};

// runs the imitation MDP from phase 0 with small random residuals and writes what the graph
// would record: a state per step and the PD target answering it
Recorded recordEpisode(int steps, std::uint64_t episode, rosbag::Bag& bag, bool drop_one_state = false,
                       bool short_target = false, bool huge_velocity = false) {
  env::ImitationEnvConfig c = env::loadImitationEnvConfig("config/imitation.yaml");
  c.random_phase = false;
  env::ImitationEnv e(c);
  std::vector<double> obs(env::kObsDim);
  e.reset(obs.data());
  std::mt19937 rng(episode);
  std::normal_distribution<double> g(0.0, 0.3);
  Recorded rec;
  for (int k = 0; k <= steps; ++k) {
    graph::StateMeta meta;
    meta.stamp = ::ros::Time(1.0 + 0.03 * k + 100.0 * episode);
    meta.episode = episode;
    meta.step = static_cast<std::uint64_t>(k);
    CassieState state;
    graph::createStateMsg(e.sim().sensors(), meta, state);
    if (huge_velocity && k == 2) state.joint_velocity[3] = 1e39;  // finite, but no float holds it
    if (!(drop_one_state && k == 2)) bag.write("/cassie/state", meta.stamp, state);
    if (k == steps) break;
    std::vector<double> a(env::kActDim);
    for (double& v : a) v = std::clamp(g(rng), -1.0, 1.0);
    env::Action da{};
    for (int m = 0; m < env::kActDim; ++m) da[m] = c.action_scale * a[m];
    PDTarget target;
    std_msgs::Header h;
    h.stamp = meta.stamp;
    graph::createPdTargetMsg(gait::referenceCommand(e.nextReference(), da.data()), h, episode, meta.step,
                             PDTarget::MODE_CONTROL, target);
    if (short_target && k == 1) target.position.pop_back();
    bag.write("/cassie/pd_target", meta.stamp, target);
    rec.obs.push_back(obs);
    rec.actions.push_back(a);
    e.step(da, obs.data());
  }
  return rec;
}

}  // namespace

TEST(Demonstrations, ReaderReproducesTheMdpTransitions) {
  const std::string path = "/tmp/cassie_irl_test_demo.bag";
  Recorded r0, r1;
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    r0 = recordEpisode(8, 0, bag);
    r1 = recordEpisode(6, 1, bag);
  }
  graph::DemonstrationStats stats;
  const rl::ReplayBuffer demo = graph::readDemonstrations(path, {}, &stats);
  EXPECT_EQ(stats.episodes, 2);
  EXPECT_EQ(stats.transitions, 14);
  ASSERT_EQ(demo.size(), 14);
  // transitions come in (episode, step) order
  for (int k = 0; k < 8; ++k) {
    for (int i = 0; i < env::kObsDim; ++i)
      EXPECT_NEAR(demo.obs(k)[i], r0.obs[k][i], 1e-5) << "step " << k << " obs " << i;
    for (int m = 0; m < env::kActDim; ++m) EXPECT_NEAR(demo.action(k)[m], r0.actions[k][m], 1e-5);
    if (k + 1 < 8) {
      for (int i = 0; i < env::kObsDim; ++i) EXPECT_NEAR(demo.nextObs(k)[i], r0.obs[k + 1][i], 1e-5);
    }
  }
  for (int m = 0; m < env::kActDim; ++m) EXPECT_NEAR(demo.action(8)[m], r1.actions[0][m], 1e-5);
}

TEST(Demonstrations, BadBagsAreRefusedWithTheReason) {
  auto expectError = [](const std::string& path, const std::string& fragment) {
    try {
      graph::readDemonstrations(path, {});
      FAIL() << "expected an error containing '" << fragment << "'";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expectError("/nonexistent/demo.bag", "cannot be read");
  expectError("/tmp", "is a folder, not a bag file");
  const std::string path = "/tmp/cassie_irl_test_bad_demo.bag";
  {  // states only
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    env::ImitationEnvConfig c = env::loadImitationEnvConfig("config/imitation.yaml");
    env::ImitationEnv e(c);
    std::vector<double> obs(env::kObsDim);
    e.reset(obs.data());
    graph::StateMeta meta;
    meta.stamp = ::ros::Time(1.0);
    CassieState state;
    graph::createStateMsg(e.sim().sensors(), meta, state);
    bag.write("/cassie/state", meta.stamp, state);
  }
  expectError(path, "no messages on /cassie/pd_target");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    recordEpisode(4, 0, bag, /*drop_one_state=*/true);
  }
  expectError(path, "answers no recorded state");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    recordEpisode(4, 0, bag, false, /*short_target=*/true);
  }
  expectError(path, "PD target of episode 0 step 1");
}

TEST(Demonstrations, AValueTooLargeForAFloatIsRefusedNamingTheStep) {
  const std::string path = "/tmp/cassie_irl_test_huge_demo.bag";
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    recordEpisode(4, 0, bag, false, false, /*huge_velocity=*/true);
  }
  try {
    graph::readDemonstrations(path, {});
    FAIL() << "a value of 1e39 was accepted (it becomes inf in the float transitions)";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find("episode 0 step 1"), std::string::npos) << m;  // the next observation of step 1
    EXPECT_NE(m.find("too large for the float"), std::string::npos) << m;
  }
}

TEST(Demonstrations, GarbledAndTruncatedBagsAreRefusedWithTheBagAndTheFix) {
  const std::string good = "/tmp/cassie_irl_test_garble_src.bag";
  {
    rosbag::Bag bag(good, rosbag::bagmode::Write);
    recordEpisode(6, 0, bag);
  }
  const std::string bytes = fileBytes(good);
  ASSERT_GT(bytes.size(), 4096u);
  const std::string path = "/tmp/cassie_irl_test_garbled.bag";
  // a few garbled bytes anywhere after the bag's header: either the damage is harmless, or the
  // reader refuses the bag with a ConfigError naming it and `rosbag check` (never a bare
  // std::bad_alloc or "Buffer Overrun")
  std::mt19937 rng(7);
  int refused = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::string garbled = bytes;
    const std::size_t at = std::uniform_int_distribution<std::size_t>(4096, bytes.size() - 8)(rng);
    for (std::size_t i = 0; i < 4; ++i) garbled[at + i] = static_cast<char>(0xff);
    std::ofstream(path, std::ios::binary) << garbled;
    try {
      graph::readDemonstrations(path, {});
    } catch (const ConfigError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(path), std::string::npos) << m;
      ++refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "garbled at byte " << at << ": " << e.what() << " (not a ConfigError naming the bag)";
    }
  }
  EXPECT_GT(refused, 0);
  // every garble of an array length deserialises into a huge allocation or an overrun: the
  // message then names the damaged message and the fix
  {
    std::string garbled = bytes;
    for (std::size_t at = 4096; at + 8 < garbled.size(); at += 97) garbled[at] = static_cast<char>(0x7f);
    std::ofstream(path, std::ios::binary) << garbled;
    try {
      graph::readDemonstrations(path, {});
      ADD_FAILURE() << "a bag garbled every 97 bytes was accepted";
    } catch (const ConfigError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(path), std::string::npos) << m;
      EXPECT_TRUE(m.find("rosbag check") != std::string::npos || m.find("rosbag reindex") != std::string::npos ||
                  m.find("episode") != std::string::npos)
          << m;
    }
  }
  // a bag whose recording was cut off (no index at its end)
  std::ofstream(path, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  try {
    graph::readDemonstrations(path, {});
    FAIL() << "half a bag was accepted";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find("rosbag reindex " + path), std::string::npos) << m;
  }
}

namespace {
// where `needle` first (or last) occurs in `bytes`: a field of a record header
std::size_t find(const std::string& bytes, const std::string& needle, bool last = false) {
  const std::size_t at = last ? bytes.rfind(needle) : bytes.find(needle);
  EXPECT_NE(at, std::string::npos) << "no '" << needle << "' in the bag";
  return at;
}
std::string withU32(std::string bytes, std::size_t at, std::uint32_t value) {
  std::memcpy(bytes.data() + at, &value, 4);
  return bytes;
}
}  // namespace

// rosbag_storage reads lengths and offsets of a bag unchecked: each damage below made it read out
// of bounds (the fuzz harness demonstration_bag under ASan). The check names it instead, and the
// reader refuses the bag with the check's reason and the fix.
TEST(Demonstrations, TheBagCheckNamesDamageRosbagWouldReadPast) {
  const std::string good = "/tmp/cassie_irl_test_structure_src.bag";
  {
    rosbag::Bag bag(good, rosbag::bagmode::Write);
    recordEpisode(6, 0, bag);
  }
  const std::string bytes = fileBytes(good);
  EXPECT_EQ(graph::bagStructureProblem(good), "");
  // record headers' fields sort by name: an index record is conn, count, op=4, ver, then its data
  // length and entries (sec, nsec, offset); a message is conn, op=2, time, then its data length
  const std::size_t index_op = find(bytes, std::string("op=\x04", 4));
  const std::size_t first_entry = index_op + 4 + 4 + 8 + 4;
  const std::size_t message_op = find(bytes, std::string("op=\x02", 4));
  const std::size_t message_length = message_op + 4 + 4 + 5 + 8;
  const std::size_t index_conn = find(bytes.substr(0, index_op), "conn=", true) + 5;
  const std::size_t connection_op = find(bytes, std::string("op=\x07", 4), true);
  struct Damage {
    std::string what, bytes, expected;
  };
  const std::vector<Damage> damages = {
      {"an index entry's offset past its chunk", withU32(bytes, first_entry + 8, 0xfffffff0u),
       "starts past the chunk's end"},
      {"a message's length past its chunk", withU32(bytes, message_length, 0x7fffffffu), "run past the chunk's end"},
      {"a header field longer than its header", withU32(bytes, connection_op - 4, 5000), "runs past the header's end"},
      {"an index for a connection the bag does not list", withU32(bytes, index_conn, 99), "does not list"},
      {"the index position past the file's end", withU32(bytes, find(bytes, "index_pos=") + 10, 0x7fffffffu),
       "past the file's end"},
  };
  const std::string path = "/tmp/cassie_irl_test_structure.bag";
  for (const Damage& d : damages) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << d.bytes;
    const std::string why = graph::bagStructureProblem(path);
    EXPECT_NE(why.find(d.expected), std::string::npos) << d.what << ": '" << why << "'";
    try {
      graph::readDemonstrations(path, {});
      ADD_FAILURE() << d.what << ": the bag was read";
    } catch (const ConfigError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("is damaged: " + why), std::string::npos) << m;
      EXPECT_NE(m.find("rosbag check " + path), std::string::npos) << m;
    }
  }
  // compressed bags are checked through their decompressed chunks; a garbled lz4 stream is refused
  for (const auto compression : {rosbag::compression::LZ4, rosbag::compression::BZ2}) {
    {
      rosbag::Bag bag(path, rosbag::bagmode::Write);
      bag.setCompression(compression);
      recordEpisode(6, 0, bag);
    }
    EXPECT_EQ(graph::bagStructureProblem(path), "") << "compression " << compression;
    EXPECT_EQ(graph::readDemonstrations(path, {}).size(), 6u);
  }
  {
    std::string packed = fileBytes(path);
    // the chunk header: compression, op (8 bytes), size (13 bytes), then the data length
    const std::size_t data = find(packed, "compression=bz2") + 15 + 8 + 13 + 4;
    for (std::size_t i = 0; i < 16; ++i) packed[data + 8 + i] = static_cast<char>(0x5a);
    std::ofstream(path, std::ios::binary | std::ios::trunc) << packed;
    EXPECT_NE(graph::bagStructureProblem(path).find("does not decompress"), std::string::npos)
        << graph::bagStructureProblem(path);
  }
  // a bag without an index passes: rosbag refuses it itself, safely, and the reader says reindex
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      << withU32(withU32(bytes, find(bytes, "index_pos=") + 10, 0), find(bytes, "index_pos=") + 14, 0);
  EXPECT_EQ(graph::bagStructureProblem(path), "");
  EXPECT_EQ(graph::bagStructureProblem("/tmp/cassie_irl_no_such.bag"), "it cannot be opened for reading");
}

namespace {

// the imitation MDP's reset state as sim_bridge publishes it
CassieState resetStateMsg(const graph::StateMeta& meta) {
  env::ImitationEnv e(env::loadImitationEnvConfig("config/imitation.yaml"));
  std::vector<double> obs(env::kObsDim);
  e.reset(obs.data());
  CassieState state;
  graph::createStateMsg(e.sim().sensors(), meta, state);
  return state;
}

// where joint_position's element count sits in a serialized CassieState: after the header
// (seq, stamp, frame id) and the 24 bytes of episode, step and time
std::size_t jointPositionCountOffset(const CassieState& state) { return 12 + 4 + state.header.frame_id.size() + 24; }
}  // namespace

TEST(Demonstrations, WireLayoutWalkConsumesExactlyARealMessage) {
  // a state as sim_bridge publishes it (every array at its size, a done message) and a PD target
  graph::StateMeta meta;
  meta.episode = 3, meta.step = 7;
  CassieState state = resetStateMsg(meta);
  state.header.frame_id = "world";
  state.done_message = "pelvis below 0.4 m";
  PDTarget target;
  target.position.assign(10, 0.1), target.velocity.assign(10, 0.0), target.kp.assign(10, 100.0);
  target.kd.assign(10, 5.0), target.torque.assign(10, 0.0);
  const std::vector<std::uint8_t> s = cassie_irl::test::wireBytes(state), t = cassie_irl::test::wireBytes(target);
  EXPECT_EQ(graph::cassieStateWireProblem(s.data(), s.size()), "");
  EXPECT_EQ(graph::pdTargetWireProblem(t.data(), t.size()), "");
  // one byte short, one byte over, or the other type: refused
  EXPECT_NE(graph::cassieStateWireProblem(s.data(), s.size() - 1), "");
  std::vector<std::uint8_t> longer = s;
  longer.push_back(0);
  EXPECT_NE(graph::cassieStateWireProblem(longer.data(), longer.size()).find("left over"), std::string::npos);
  EXPECT_NE(graph::pdTargetWireProblem(s.data(), s.size()), "");
  EXPECT_NE(graph::cassieStateWireProblem(t.data(), t.size()), "");
  // a joint_position count garbled to a billion names the field and the bytes it lacks
  std::vector<std::uint8_t> garbled = s;
  const std::uint32_t billion = 1000000000u;
  std::memcpy(garbled.data() + jointPositionCountOffset(state), &billion, 4);
  const std::string why = graph::cassieStateWireProblem(garbled.data(), garbled.size());
  EXPECT_NE(why.find("joint_position"), std::string::npos) << why;
  EXPECT_NE(why.find("1000000000 elements"), std::string::npos) << why;
}

TEST(Demonstrations, AGarbledArrayLengthIsRefusedWithoutAllocatingIt) {
  // demonstration_bag's finding (its input: test/data/fuzz_findings/, replayed by every
  // scripts/fuzz.sh run): a CassieState in a bag whose array length prefix is garbled made roscpp
  // resize the array to the stated length (8.5 GB) before it checked the bytes were there. The
  // same damage to a real recording: joint_position's count set to 1e9 in the bag's bytes.
  graph::StateMeta meta;
  meta.stamp = ::ros::Time(1.0);
  const CassieState state = resetStateMsg(meta);
  const std::string good = "/tmp/cassie_irl_test_length_src.bag";
  {
    rosbag::Bag bag(good, rosbag::bagmode::Write);
    bag.write("/cassie/state", meta.stamp, state);
  }
  const std::string bytes = fileBytes(good);
  // the message's own bytes in the bag, and its joint_position count in them
  const std::vector<std::uint8_t> message = cassie_irl::test::wireBytes(state);
  const std::size_t at = bytes.find(std::string(message.begin(), message.end()));
  ASSERT_NE(at, std::string::npos);
  const std::size_t count_at = at + jointPositionCountOffset(state);
  std::uint32_t count = 0;
  std::memcpy(&count, &bytes[count_at], 4);
  ASSERT_EQ(count, state.joint_position.size());
  std::string garbled = bytes;
  const std::uint32_t billion = 1000000000u;
  std::memcpy(&garbled[count_at], &billion, 4);
  const std::string path = "/tmp/cassie_irl_test_garbled_length.bag";
  std::ofstream(path, std::ios::binary) << garbled;
  try {
    graph::readDemonstrations(path, {});
    FAIL() << "the damaged bag was accepted";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find("length prefix says 1000000000 elements"), std::string::npos) << m;
    EXPECT_NE(m.find("rosbag check"), std::string::npos) << m;
  }
}
