#include "cassie_irl/hw/cassie_packets.h"

#include <cassert>
#include <cstring>

namespace cassie_irl::hw {
namespace {

// ------------------------------------------------------------------ wire sizes of the parts
// (C sizes: float32 for double, 4 for int, 2 for short, 1 for char and bool; no padding)
constexpr std::size_t kF = 4, kI32 = 4, kU16 = 2, kU8 = 1, kBool = 1;
constexpr std::size_t kTargetPcBytes = 6 * kI32 + 21 * kI32 + kF + kI32 + kF;
constexpr std::size_t kBatteryBytes = kBool + kF + 12 * kF + kF + 4 * kF;
constexpr std::size_t kRadioBytes = 2 * kBool + 16 * kF;
constexpr std::size_t kVectorNavBytes = kBool + kU16 + kF + kF + 3 * kF + 3 * kF + 3 * kF + 4 * kF;
constexpr std::size_t kPelvisBytes =
    kTargetPcBytes + kBatteryBytes + kRadioBytes + kVectorNavBytes + kU8 + kU16 + 3 * kBool + kF;
constexpr std::size_t kDriveBytes = kU16 + 7 * kF;
constexpr std::size_t kJointBytes = 2 * kF;
constexpr std::size_t kLegBytes = 5 * kDriveBytes + 3 * kJointBytes + kU8 + kU16 + kBool;
constexpr std::size_t kOutBytes = kPelvisBytes + 2 * kLegBytes + kBool + 4 * kU16;
constexpr std::size_t kUserInBytes = 10 * kF + 9 * kU16;

// the totals and the published offsets follow from the parts
static_assert(kOutBytes == kCassieOutBytes, "cassie_out_t packs to 697 bytes");
static_assert(kUserInBytes == kCassieUserInBytes, "cassie_user_in_t packs to 58 bytes");
static_assert(kTargetPcBytes == offsets::kBattery, "battery follows targetPc at 120");
static_assert(offsets::kBattery + kBatteryBytes == offsets::kRadio, "radio at 193");
static_assert(offsets::kRadio + 2 * kBool == offsets::kRadioChannel, "radio channels at 195");
static_assert(offsets::kRadio + kRadioBytes == offsets::kVectorNav, "vectorNav at 259");
static_assert(offsets::kVectorNav + kBool + kU16 + 2 * kF + 3 * kF == offsets::kAngularVelocity,
              "angularVelocity at 282");
static_assert(offsets::kAngularVelocity + 3 * kF == offsets::kLinearAcceleration, "linearAcceleration at 294");
static_assert(offsets::kLinearAcceleration + 3 * kF == offsets::kOrientation, "orientation at 306");
static_assert(kPelvisBytes == offsets::kLeftLeg, "leftLeg at 332");
static_assert(kDriveBytes == offsets::kDriveBytes, "a drive is 30 bytes");
static_assert(offsets::kLeftLeg + offsets::kLegJoints == 482, "joint encoders at 482");
static_assert(offsets::kLeftLeg + kLegBytes == offsets::kRightLeg, "rightLeg at 510");
static_assert(offsets::kRightLeg + kLegBytes == offsets::kIsCalibrated, "isCalibrated at 688");
static_assert(offsets::kIsCalibrated + kBool == offsets::kMessages, "messages at 689");

// explicit little-endian writes and reads at a cursor
class Writer {
 public:
  explicit Writer(std::uint8_t* bytes) : p_(bytes) {}
  void u8(std::uint8_t v) { p_[pos_++] = v; }
  void boolean(bool v) { u8(v ? 1 : 0); }
  void u16(std::uint16_t v) {
    u8(static_cast<std::uint8_t>(v & 0xFF));
    u8(static_cast<std::uint8_t>(v >> 8));
  }
  void i16(std::int16_t v) { u16(static_cast<std::uint16_t>(v)); }
  void u32(std::uint32_t v) {
    for (int k = 0; k < 4; ++k) u8(static_cast<std::uint8_t>((v >> (8 * k)) & 0xFF));
  }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void f32(double v) {  // a double of the C struct travels as float32
    const float f = static_cast<float>(v);
    std::uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    u32(bits);
  }
  template <std::size_t N>
  void f32(const std::array<double, N>& a) {
    for (double v : a) f32(v);
  }
  std::size_t pos() const { return pos_; }

 private:
  std::uint8_t* p_;
  std::size_t pos_ = 0;
};

class Reader {
 public:
  explicit Reader(const std::uint8_t* bytes) : p_(bytes) {}
  std::uint8_t u8() { return p_[pos_++]; }
  bool boolean() { return u8() != 0; }
  std::uint16_t u16() {
    const std::uint16_t lo = u8();
    const std::uint16_t hi = u8();
    return static_cast<std::uint16_t>(lo | (hi << 8));
  }
  std::int16_t i16() { return static_cast<std::int16_t>(u16()); }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v |= static_cast<std::uint32_t>(u8()) << (8 * k);
    return v;
  }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  double f32() {
    const std::uint32_t bits = u32();
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
  }
  template <std::size_t N>
  void f32(std::array<double, N>& a) {
    for (double& v : a) v = f32();
  }
  std::size_t pos() const { return pos_; }

 private:
  const std::uint8_t* p_;
  std::size_t pos_ = 0;
};

void packDrive(Writer& w, const DriveOut& d) {
  w.u16(d.status_word);
  w.f32(d.position);
  w.f32(d.velocity);
  w.f32(d.torque);
  w.f32(d.drive_temperature);
  w.f32(d.dc_link_voltage);
  w.f32(d.torque_limit);
  w.f32(d.gear_ratio);
}

void unpackDrive(Reader& r, DriveOut& d) {
  d.status_word = r.u16();
  d.position = r.f32();
  d.velocity = r.f32();
  d.torque = r.f32();
  d.drive_temperature = r.f32();
  d.dc_link_voltage = r.f32();
  d.torque_limit = r.f32();
  d.gear_ratio = r.f32();
}

void packLeg(Writer& w, const LegOut& leg) {
  for (const DriveOut& d : leg.drives) packDrive(w, d);
  for (const JointOut* j : {&leg.shin_joint, &leg.tarsus_joint, &leg.foot_joint}) {
    w.f32(j->position);
    w.f32(j->velocity);
  }
  w.u8(leg.medulla_counter);
  w.u16(leg.medulla_cpu_load);
  w.boolean(leg.reed_switch_state);
}

void unpackLeg(Reader& r, LegOut& leg) {
  for (DriveOut& d : leg.drives) unpackDrive(r, d);
  for (JointOut* j : {&leg.shin_joint, &leg.tarsus_joint, &leg.foot_joint}) {
    j->position = r.f32();
    j->velocity = r.f32();
  }
  leg.medulla_counter = r.u8();
  leg.medulla_cpu_load = r.u16();
  leg.reed_switch_state = r.boolean();
}

}  // namespace

void packCassieOut(const CassieOut& in, std::uint8_t* bytes) noexcept {
  Writer w(bytes);
  const PelvisOut& p = in.pelvis;
  const TargetPcOut& t = p.target_pc;
  for (std::int32_t v : t.ether_cat_status) w.i32(v);
  for (std::int32_t v : t.ether_cat_notifications) w.i32(v);
  w.f32(t.task_execution_time);
  w.u32(t.overload_counter);
  w.f32(t.cpu_temperature);
  assert(w.pos() == offsets::kBattery);
  const BatteryOut& b = p.battery;
  w.boolean(b.data_good);
  w.f32(b.state_of_charge);
  w.f32(b.voltage);
  w.f32(b.current);
  w.f32(b.temperature);
  assert(w.pos() == offsets::kRadio);
  w.boolean(p.radio.receiver_signal_good);
  w.boolean(p.radio.receiver_medulla_signal_good);
  w.f32(p.radio.channel);
  assert(w.pos() == offsets::kVectorNav);
  const VectorNavOut& v = p.vector_nav;
  w.boolean(v.data_good);
  w.u16(v.vpe_status);
  w.f32(v.pressure);
  w.f32(v.temperature);
  w.f32(v.magnetic_field);
  w.f32(v.angular_velocity);
  w.f32(v.linear_acceleration);
  w.f32(v.orientation);
  w.u8(p.medulla_counter);
  w.u16(p.medulla_cpu_load);
  w.boolean(p.bleeder_state);
  w.boolean(p.left_reed_switch_state);
  w.boolean(p.right_reed_switch_state);
  w.f32(p.vtm_temperature);
  assert(w.pos() == offsets::kLeftLeg);
  packLeg(w, in.legs[0]);
  assert(w.pos() == offsets::kRightLeg);
  packLeg(w, in.legs[1]);
  assert(w.pos() == offsets::kIsCalibrated);
  w.boolean(in.is_calibrated);
  for (std::int16_t m : in.messages) w.i16(m);
  assert(w.pos() == kCassieOutBytes);
}

void unpackCassieOut(const std::uint8_t* bytes, CassieOut& out) noexcept {
  Reader r(bytes);
  PelvisOut& p = out.pelvis;
  TargetPcOut& t = p.target_pc;
  for (std::int32_t& v : t.ether_cat_status) v = r.i32();
  for (std::int32_t& v : t.ether_cat_notifications) v = r.i32();
  t.task_execution_time = r.f32();
  t.overload_counter = r.u32();
  t.cpu_temperature = r.f32();
  BatteryOut& b = p.battery;
  b.data_good = r.boolean();
  b.state_of_charge = r.f32();
  r.f32(b.voltage);
  b.current = r.f32();
  r.f32(b.temperature);
  p.radio.receiver_signal_good = r.boolean();
  p.radio.receiver_medulla_signal_good = r.boolean();
  r.f32(p.radio.channel);
  VectorNavOut& v = p.vector_nav;
  v.data_good = r.boolean();
  v.vpe_status = r.u16();
  v.pressure = r.f32();
  v.temperature = r.f32();
  r.f32(v.magnetic_field);
  r.f32(v.angular_velocity);
  r.f32(v.linear_acceleration);
  r.f32(v.orientation);
  p.medulla_counter = r.u8();
  p.medulla_cpu_load = r.u16();
  p.bleeder_state = r.boolean();
  p.left_reed_switch_state = r.boolean();
  p.right_reed_switch_state = r.boolean();
  p.vtm_temperature = r.f32();
  unpackLeg(r, out.legs[0]);
  unpackLeg(r, out.legs[1]);
  out.is_calibrated = r.boolean();
  for (std::int16_t& m : out.messages) m = r.i16();
  assert(r.pos() == kCassieOutBytes);
}

void packCassieUserIn(const CassieUserIn& in, std::uint8_t* bytes) noexcept {
  Writer w(bytes);
  w.f32(in.torque);
  for (std::int16_t t : in.telemetry) w.i16(t);
  assert(w.pos() == kCassieUserInBytes);
}

void unpackCassieUserIn(const std::uint8_t* bytes, CassieUserIn& out) noexcept {
  Reader r(bytes);
  r.f32(out.torque);
  for (std::int16_t& t : out.telemetry) t = r.i16();
  assert(r.pos() == kCassieUserInBytes);
}

void writeDatagram(const PacketHeader& header, const CassieOut& payload, CassieOutDatagram& out) noexcept {
  out[0] = header.sequence;
  out[1] = header.last_received;
  packCassieOut(payload, out.data() + kHeaderBytes);
}

void writeDatagram(const PacketHeader& header, const CassieUserIn& payload, CassieUserInDatagram& out) noexcept {
  out[0] = header.sequence;
  out[1] = header.last_received;
  packCassieUserIn(payload, out.data() + kHeaderBytes);
}

bool readDatagram(const std::uint8_t* data, std::size_t len, PacketHeader& header, CassieOut& payload) noexcept {
  if (data == nullptr || len != kCassieOutDatagramBytes) return false;
  header.sequence = data[0];
  header.last_received = data[1];
  unpackCassieOut(data + kHeaderBytes, payload);
  return true;
}

bool readDatagram(const std::uint8_t* data, std::size_t len, PacketHeader& header, CassieUserIn& payload) noexcept {
  if (data == nullptr || len != kCassieUserInDatagramBytes) return false;
  header.sequence = data[0];
  header.last_received = data[1];
  unpackCassieUserIn(data + kHeaderBytes, payload);
  return true;
}

PacketFilter::Verdict PacketFilter::offer(const std::uint8_t* data, std::size_t len) noexcept {
  if (data == nullptr || len != datagram_bytes_) {
    ++counters_.wrong_length;
    return Verdict::kWrongLength;
  }
  const std::uint8_t seq = data[0];
  if (have_last_ && !sequenceNewer(seq, last_)) {
    // older or repeated: the newer one we already hold wins, unless the sender restarted
    if (++stale_run_ < resync_after_) {
      ++counters_.stale;
      return Verdict::kStale;
    }
    ++counters_.resyncs;
    have_last_ = false;
  }
  if (have_last_) counters_.skipped += static_cast<std::uint8_t>(seq - last_ - 1);
  have_last_ = true;
  last_ = seq;
  stale_run_ = 0;
  ++counters_.accepted;
  return Verdict::kAccepted;
}

}  // namespace cassie_irl::hw
