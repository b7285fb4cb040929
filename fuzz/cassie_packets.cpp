// The robot's datagrams in (hw/cassie_packets.h, hw/cassie_out_mapping.h): what the driver does with
// every UDP datagram that reaches its port - the sequence filter, the cassie_out_t decoder, the
// mapping to the project's state - and what the simulated robot does with a cassie_user_in_t. Raw
// bytes of any length; half the inputs are well-formed datagrams whose fields the fuzzer writes.
// A reading the mapping calls finite must be finite in every field a controller uses.
#include <cmath>
#include <cstring>

#include "cassie_irl/hw/cassie_out_mapping.h"
#include "cassie_irl/hw/cassie_packets.h"
#include "fuzz_common.h"

using namespace cassie_irl;
using namespace cassie_irl::hw;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static PacketFilter out_filter(kCassieOutBytes), in_filter(kCassieUserInBytes);
  static Calibration calibration;
  FuzzedDataProvider in(data, size);
  std::vector<std::uint8_t> bytes;
  if (in.ConsumeBool()) {
    // a datagram of the right length, its payload from the input
    bytes = in.ConsumeBytes<std::uint8_t>(in.ConsumeBool() ? kCassieOutDatagramBytes : kCassieUserInDatagramBytes);
    bytes.resize(bytes.size() < kCassieUserInDatagramBytes ? kCassieUserInDatagramBytes : bytes.size(), 0);
  } else {
    bytes = in.ConsumeRemainingBytes<std::uint8_t>();
  }
  fuzz::expectDocumentedErrors("cassie_packets", [&] {
    // the driver's side
    out_filter.offer(bytes.data(), bytes.size());
    PacketHeader header;
    CassieOut out;
    if (readDatagram(bytes.data(), bytes.size(), header, out)) {
      if (bytes.size() != kCassieOutDatagramBytes)
        fuzz::finding("cassie_packets", "a datagram of the wrong length read");
      RobotMeasurement m;
      if (toRobotMeasurement(out, calibration, m)) {
        for (std::size_t j = 0; j < model::kNumJoints; ++j) {
          if (!std::isfinite(m.q[j]) || !std::isfinite(m.qd[j]))
            fuzz::finding("cassie_packets", "a non-finite joint called finite");
        }
        for (double v : m.imu_gyro) {
          if (!std::isfinite(v)) fuzz::finding("cassie_packets", "a non-finite gyro called finite");
        }
        for (double v : m.imu_orientation) {
          if (!std::isfinite(v)) fuzz::finding("cassie_packets", "a non-finite orientation called finite");
        }
      }
      // the round trip of what was read
      CassieOutDatagram again;
      writeDatagram(header, out, again);
      CassieOut back;
      PacketHeader h2;
      if (!readDatagram(again.data(), again.size(), h2, back))
        fuzz::finding("cassie_packets", "a written datagram unreadable");
    }
    // the simulated robot's side
    in_filter.offer(bytes.data(), bytes.size());
    CassieUserIn user;
    if (readDatagram(bytes.data(), bytes.size(), header, user)) {
      const MotorArray torque = torquesFromUserIn(user, calibration);
      (void)torque;
    }
  });
  return 0;
}
