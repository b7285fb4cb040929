// The wire format of Agility Robotics' Cassie low-level UDP interface: the robot's state packet
// (cassie_out_t, 697 bytes) and the user's torque packet (cassie_user_in_t, 58 bytes), each sent
// after a 2-byte header.
//
// Facts (the published headers of osudrl/cassie-mujoco-sim: include/cassie_out_t.h,
// include/cassie_user_in_t.h, include/udp.h, src/udp.c):
// - Fields are packed in declaration order with no padding; every double travels as float32,
//   int and unsigned int as 4 bytes, (unsigned) short as 2, unsigned char and bool as 1; the
//   byte order is the host's, i.e. little-endian on the robot's Target PC and on x86/ARM hosts.
//   This codec writes little-endian explicitly, so it also works on a big-endian host.
// - Each datagram = header[0] the sender's 8-bit sequence number (incremented per packet sent),
//   header[1] the last sequence number it received from the other side, then the payload.
// - A receiver drops datagrams of the wrong length and keeps the newest one.
//
// The structs below hold the same fields under the project's snake_case names (the published
// name in the comment where it differs in more than case); doubles stay double in memory.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace cassie_irl::hw {

// ------------------------------------------------------------------ sizes of the wire format
constexpr std::size_t kHeaderBytes = 2;
constexpr std::size_t kCassieOutBytes = 697;                                     // payload of the robot's state packet
constexpr std::size_t kCassieUserInBytes = 58;                                   // payload of the user's torque packet
constexpr std::size_t kCassieOutDatagramBytes = kHeaderBytes + kCassieOutBytes;  // 699
constexpr std::size_t kCassieUserInDatagramBytes = kHeaderBytes + kCassieUserInBytes;  // 60

// published payload offsets of a few fields (the golden offsets the tests check)
namespace offsets {
constexpr std::size_t kTargetPc = 0;
constexpr std::size_t kBattery = 120;
constexpr std::size_t kRadio = 193;
constexpr std::size_t kRadioChannel = 195;
constexpr std::size_t kVectorNav = 259;
constexpr std::size_t kAngularVelocity = 282;
constexpr std::size_t kLinearAcceleration = 294;
constexpr std::size_t kOrientation = 306;
constexpr std::size_t kLeftLeg = 332;
constexpr std::size_t kRightLeg = 510;
constexpr std::size_t kDriveBytes = 30;  // one elmo_out_t
constexpr std::size_t kLegJoints = 150;  // shin, tarsus, foot joint encoders, from the leg's start
constexpr std::size_t kIsCalibrated = 688;
constexpr std::size_t kMessages = 689;
}  // namespace offsets

// ------------------------------------------------------------------ cassie_out_t
struct TargetPcOut {
  std::array<std::int32_t, 6> ether_cat_status{};
  std::array<std::int32_t, 21> ether_cat_notifications{};
  double task_execution_time = 0.0;  // s
  std::uint32_t overload_counter = 0;
  double cpu_temperature = 0.0;  // deg C
};

struct BatteryOut {
  bool data_good = false;
  double state_of_charge = 0.0;         // 0..1
  std::array<double, 12> voltage{};     // per cell (V)
  double current = 0.0;                 // A
  std::array<double, 4> temperature{};  // deg C
};

struct RadioOut {
  bool receiver_signal_good = false;          // radioReceiverSignalGood
  bool receiver_medulla_signal_good = false;  // receiverMedullaSignalGood
  std::array<double, 16> channel{};           // -1..1; channel[8] is the SA switch (STO)
};

struct VectorNavOut {
  bool data_good = false;
  std::uint16_t vpe_status = 0;
  double pressure = 0.0;     // kPa
  double temperature = 0.0;  // deg C
  std::array<double, 3> magnetic_field{};
  std::array<double, 3> angular_velocity{};       // rad/s, IMU frame
  std::array<double, 3> linear_acceleration{};    // m/s^2, IMU frame (see cassie_out_mapping.h)
  std::array<double, 4> orientation{1, 0, 0, 0};  // quaternion w, x, y, z
};

struct PelvisOut {
  TargetPcOut target_pc;
  BatteryOut battery;
  RadioOut radio;
  VectorNavOut vector_nav;
  std::uint8_t medulla_counter = 0;
  std::uint16_t medulla_cpu_load = 0;
  bool bleeder_state = false;
  bool left_reed_switch_state = false;
  bool right_reed_switch_state = false;
  double vtm_temperature = 0.0;
};

// one motor drive (elmo_out_t); position/velocity/torque are joint side (after the gear)
struct DriveOut {
  std::uint16_t status_word = 0;
  double position = 0.0;  // rad
  double velocity = 0.0;  // rad/s
  double torque = 0.0;    // N m
  double drive_temperature = 0.0;
  double dc_link_voltage = 0.0;
  double torque_limit = 0.0;
  double gear_ratio = 0.0;
};

// a joint encoder (cassie_joint_out_t)
struct JointOut {
  double position = 0.0;
  double velocity = 0.0;
};

// drive indices within a leg, the published order (= model::kMotorNames within a leg)
enum LegDrive : std::size_t { kHipRollDrive = 0, kHipYawDrive, kHipPitchDrive, kKneeDrive, kFootDrive };

struct LegOut {
  std::array<DriveOut, 5> drives;  // hipRollDrive, hipYawDrive, hipPitchDrive, kneeDrive, footDrive
  JointOut shin_joint;
  JointOut tarsus_joint;
  JointOut foot_joint;
  std::uint8_t medulla_counter = 0;
  std::uint16_t medulla_cpu_load = 0;
  bool reed_switch_state = false;
};

struct CassieOut {
  PelvisOut pelvis;
  std::array<LegOut, 2> legs;  // leftLeg, rightLeg (index model::Leg)
  bool is_calibrated = false;
  std::array<std::int16_t, 4> messages{};  // diagnostic codes, 0 = none
};

// ------------------------------------------------------------------ cassie_user_in_t
struct CassieUserIn {
  std::array<double, 10> torque{};  // N m joint side, model::kMotorNames order
  std::array<std::int16_t, 9> telemetry{};
};

// ------------------------------------------------------------------ payload codec
// Write exactly kCassieOutBytes / kCassieUserInBytes bytes at `bytes`; read the same number.
// Never throw; no checks beyond the fixed size (the caller checks the datagram length).
void packCassieOut(const CassieOut& in, std::uint8_t* bytes) noexcept;
void unpackCassieOut(const std::uint8_t* bytes, CassieOut& out) noexcept;
void packCassieUserIn(const CassieUserIn& in, std::uint8_t* bytes) noexcept;
void unpackCassieUserIn(const std::uint8_t* bytes, CassieUserIn& out) noexcept;

// ------------------------------------------------------------------ header and sequence numbers
struct PacketHeader {
  std::uint8_t sequence = 0;       // the sender's sequence number of this datagram
  std::uint8_t last_received = 0;  // the last sequence number the sender received
};

// true when sequence a was sent after b, modulo 256: the signed 8-bit difference a - b is in
// [1, 127] (255 -> 0 is newer; a difference of exactly 128 counts as older)
constexpr bool sequenceNewer(std::uint8_t a, std::uint8_t b) {
  const std::uint8_t diff = static_cast<std::uint8_t>(a - b);
  return diff != 0 && diff < 128;
}

using CassieOutDatagram = std::array<std::uint8_t, kCassieOutDatagramBytes>;
using CassieUserInDatagram = std::array<std::uint8_t, kCassieUserInDatagramBytes>;

void writeDatagram(const PacketHeader& header, const CassieOut& payload, CassieOutDatagram& out) noexcept;
void writeDatagram(const PacketHeader& header, const CassieUserIn& payload, CassieUserInDatagram& out) noexcept;
// false (and the outputs untouched) when len is not the datagram's length
bool readDatagram(const std::uint8_t* data, std::size_t len, PacketHeader& header, CassieOut& payload) noexcept;
bool readDatagram(const std::uint8_t* data, std::size_t len, PacketHeader& header, CassieUserIn& payload) noexcept;

// the receiving side of one stream of datagrams of a fixed payload length: drops wrong-length
// datagrams and stale or repeated sequence numbers (counting each), and accepts the rest, so
// that of a burst the newest wins. A sender that restarts begins at an arbitrary sequence
// number; after `resync_after` consecutive stale datagrams the filter accepts the next one and
// follows the new numbering (counted as a resync), so a restart costs a few packets, not up to
// 128. reset() forgets the last sequence number (after a timeout the next datagram is accepted).
class PacketFilter {
 public:
  enum class Verdict { kAccepted, kWrongLength, kStale };
  struct Counters {
    std::uint64_t accepted = 0;
    std::uint64_t wrong_length = 0;
    std::uint64_t stale = 0;  // out of order or repeated
    std::uint64_t resyncs = 0;
    std::uint64_t skipped = 0;  // sequence numbers jumped over between accepted datagrams (loss)
  };

  explicit PacketFilter(std::size_t payload_bytes, int resync_after = 8)
      : datagram_bytes_(kHeaderBytes + payload_bytes), resync_after_(resync_after) {}

  Verdict offer(const std::uint8_t* data, std::size_t len) noexcept;
  void reset() noexcept {
    have_last_ = false;
    stale_run_ = 0;
  }
  bool hasLast() const { return have_last_; }
  std::uint8_t lastSequence() const { return last_; }
  const Counters& counters() const { return counters_; }
  std::size_t datagramBytes() const { return datagram_bytes_; }

 private:
  std::size_t datagram_bytes_;
  int resync_after_;
  bool have_last_ = false;
  std::uint8_t last_ = 0;
  int stale_run_ = 0;
  Counters counters_;
};

}  // namespace cassie_irl::hw
