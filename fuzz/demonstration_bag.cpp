// The demonstration bag reader (ros/demonstrations.h readDemonstrations). Two kinds of input, by
// the first byte:
//   even: a bag written here from the rest of the input: a few CassieState / PDTarget messages of
//         episodes 0-1, steps 0-4 (and any), in any order, with random field values and sizes,
//         some on a topic of the other type;
//   odd:  the rest of the input is the bag file itself (damaged, truncated, garbled bags).
// Set CASSIE_IRL_FUZZ_WRITE_BAG=PATH to have the harness write a valid seed bag there and exit
// (CASSIE_IRL_FUZZ_BAG_LZ4=1: with lz4 chunks).
#include <rosbag/bag.h>

#include <cstdlib>

#include "cassie_irl/ros/demonstrations.h"
#include "ros_fill.h"

using namespace cassie_irl;

namespace {
const graph::DemonstrationReaderConfig kConfig;

void writeBag(FuzzedDataProvider& in, const std::string& path) {
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  // uncompressed, bz2 or lz4 chunks (the bag check decompresses the latter two as rosbag does)
  const int compression = in.ConsumeIntegralInRange<int>(0, 2);
  bag.setCompression(compression == 0   ? rosbag::compression::Uncompressed
                     : compression == 1 ? rosbag::compression::BZ2
                                        : rosbag::compression::LZ4);
  const int n = in.ConsumeIntegralInRange<int>(0, 12);
  for (int i = 0; i < n; ++i) {
    const ros::Time stamp(1.0 + 0.03 * i);
    const bool state = in.ConsumeBool();
    const bool wrong_topic = in.ConsumeIntegralInRange<int>(0, 15) == 0;
    const std::string topic = state != wrong_topic ? kConfig.state_topic : kConfig.target_topic;
    const std::uint64_t episode = in.ConsumeIntegralInRange<std::uint64_t>(0, 1);
    const std::uint64_t step = in.ConsumeIntegralInRange<int>(0, 31) == 0
                                   ? in.ConsumeIntegral<std::uint64_t>()
                                   : in.ConsumeIntegralInRange<std::uint64_t>(0, 4);
    if (state) {
      CassieState m;
      fuzz::fillState(in, m);
      m.episode = episode, m.step = step;
      if (m.imu_orientation.w == 0 && m.imu_orientation.x == 0) m.imu_orientation.w = 1;
      bag.write(topic, stamp, m);
    } else {
      PDTarget m;
      fuzz::fillTarget(in, m);
      m.episode = episode, m.step = step;
      bag.write(topic, stamp, m);
    }
  }
  bag.close();
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* out = std::getenv("CASSIE_IRL_FUZZ_WRITE_BAG")) {
    // a clean episode: states 0..3 and the targets answering 0..2, all ordinary values
    std::vector<std::uint8_t> bytes(4096, 0x80);
    FuzzedDataProvider in(bytes.data(), bytes.size());
    fuzz::awkwardOdds() = 1 << 30;
    rosbag::Bag bag(out, rosbag::bagmode::Write);
    if (std::getenv("CASSIE_IRL_FUZZ_BAG_LZ4")) bag.setCompression(rosbag::compression::LZ4);
    for (std::uint64_t k = 0; k < 4; ++k) {
      CassieState s;
      fuzz::fillState(in, s);
      s.episode = 0, s.step = k, s.done = false;
      s.joint_position.assign(model::kNumJoints, 0.1), s.joint_velocity.assign(model::kNumJoints, 0.0);
      s.motor_torque.assign(model::kNumMotors, 0.0), s.foot_touch.assign(2, 1.0);
      s.foot_wrench.resize(2), s.foot_position.resize(2);
      s.imu_orientation = geometry_msgs::Quaternion();
      s.imu_orientation.w = 1, s.pelvis_pose.orientation = s.imu_orientation;
      bag.write(kConfig.state_topic, ros::Time(1.0 + 0.06 * k), s);
      if (k == 3) break;
      PDTarget t;
      t.episode = 0, t.step = k, t.mode = PDTarget::MODE_CONTROL;
      t.position.assign(model::kNumMotors, 0.0), t.velocity.assign(model::kNumMotors, 0.0);
      t.kp.assign(model::kNumMotors, 100.0), t.kd.assign(model::kNumMotors, 5.0),
          t.torque.assign(model::kNumMotors, 0.0);
      bag.write(kConfig.target_topic, ros::Time(1.03 + 0.06 * k), t);
    }
    bag.close();
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fuzz::InputFile file("demonstrations.bag");
  if (size < 1) return 0;
  if (data[0] % 2 == 1) {
    file.write(data + 1, size - 1);
  } else {
    FuzzedDataProvider in(data + 1, size - 1);
    fuzz::awkwardOdds() = in.ConsumeBool() ? 4 : 1 << 14;
    writeBag(in, file.path());
  }
  fuzz::expectDocumentedErrors("demonstration_bag", [&] {
    graph::DemonstrationStats stats;
    const rl::ReplayBuffer b = graph::readDemonstrations(file.path(), kConfig, &stats);
    if (b.size() != stats.transitions || b.size() < 1)
      fuzz::finding("demonstration_bag", "the stats disagree with the buffer");
  });
  return 0;
}
