// Cassie's UDP packets: the codec against the published layout, the sequence-number rules, and
// the mapping between the project's state and the packets (with an encoder calibration).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <variant>
#include <vector>

#include "cassie_irl/common/errors.h"
#include "cassie_irl/hw/cassie_out_mapping.h"
#include "cassie_irl/hw/cassie_packets.h"
#include "cassie_irl/sim/cassie_sim.h"
#include "cassie_irl/sim/sim_config.h"

using namespace cassie_irl;
using namespace cassie_irl::hw;

namespace {

// every field of a packet struct, in declaration order, with its wire size: lets one test fill
// each field with a random value and compare each one, and check that the list covers the 697
// bytes (a field the codec forgot, or the test forgot, shows up)
using FieldPtr =
    std::variant<double*, std::int32_t*, std::uint32_t*, std::uint16_t*, std::int16_t*, std::uint8_t*, bool*>;
struct Field {
  std::string name;
  FieldPtr ptr;
};

template <typename T, std::size_t N>
void addAll(std::vector<Field>& f, const std::string& name, std::array<T, N>& a) {
  for (std::size_t i = 0; i < N; ++i) f.push_back({name + "[" + std::to_string(i) + "]", &a[i]});
}

void addDrive(std::vector<Field>& f, const std::string& n, DriveOut& d) {
  f.push_back({n + ".status_word", &d.status_word});
  f.push_back({n + ".position", &d.position});
  f.push_back({n + ".velocity", &d.velocity});
  f.push_back({n + ".torque", &d.torque});
  f.push_back({n + ".drive_temperature", &d.drive_temperature});
  f.push_back({n + ".dc_link_voltage", &d.dc_link_voltage});
  f.push_back({n + ".torque_limit", &d.torque_limit});
  f.push_back({n + ".gear_ratio", &d.gear_ratio});
}

std::vector<Field> fieldsOf(CassieOut& o) {
  std::vector<Field> f;
  TargetPcOut& t = o.pelvis.target_pc;
  addAll(f, "ether_cat_status", t.ether_cat_status);
  addAll(f, "ether_cat_notifications", t.ether_cat_notifications);
  f.push_back({"task_execution_time", &t.task_execution_time});
  f.push_back({"overload_counter", &t.overload_counter});
  f.push_back({"cpu_temperature", &t.cpu_temperature});
  BatteryOut& b = o.pelvis.battery;
  f.push_back({"battery.data_good", &b.data_good});
  f.push_back({"battery.state_of_charge", &b.state_of_charge});
  addAll(f, "battery.voltage", b.voltage);
  f.push_back({"battery.current", &b.current});
  addAll(f, "battery.temperature", b.temperature);
  RadioOut& r = o.pelvis.radio;
  f.push_back({"radio.receiver_signal_good", &r.receiver_signal_good});
  f.push_back({"radio.receiver_medulla_signal_good", &r.receiver_medulla_signal_good});
  addAll(f, "radio.channel", r.channel);
  VectorNavOut& v = o.pelvis.vector_nav;
  f.push_back({"vn.data_good", &v.data_good});
  f.push_back({"vn.vpe_status", &v.vpe_status});
  f.push_back({"vn.pressure", &v.pressure});
  f.push_back({"vn.temperature", &v.temperature});
  addAll(f, "vn.magnetic_field", v.magnetic_field);
  addAll(f, "vn.angular_velocity", v.angular_velocity);
  addAll(f, "vn.linear_acceleration", v.linear_acceleration);
  addAll(f, "vn.orientation", v.orientation);
  PelvisOut& p = o.pelvis;
  f.push_back({"pelvis.medulla_counter", &p.medulla_counter});
  f.push_back({"pelvis.medulla_cpu_load", &p.medulla_cpu_load});
  f.push_back({"pelvis.bleeder_state", &p.bleeder_state});
  f.push_back({"pelvis.left_reed_switch_state", &p.left_reed_switch_state});
  f.push_back({"pelvis.right_reed_switch_state", &p.right_reed_switch_state});
  f.push_back({"pelvis.vtm_temperature", &p.vtm_temperature});
  for (std::size_t leg = 0; leg < 2; ++leg) {
    LegOut& l = o.legs[leg];
    const std::string n = leg == 0 ? "left" : "right";
    for (std::size_t d = 0; d < 5; ++d) addDrive(f, n + ".drive" + std::to_string(d), l.drives[d]);
    f.push_back({n + ".shin.position", &l.shin_joint.position});
    f.push_back({n + ".shin.velocity", &l.shin_joint.velocity});
    f.push_back({n + ".tarsus.position", &l.tarsus_joint.position});
    f.push_back({n + ".tarsus.velocity", &l.tarsus_joint.velocity});
    f.push_back({n + ".foot.position", &l.foot_joint.position});
    f.push_back({n + ".foot.velocity", &l.foot_joint.velocity});
    f.push_back({n + ".medulla_counter", &l.medulla_counter});
    f.push_back({n + ".medulla_cpu_load", &l.medulla_cpu_load});
    f.push_back({n + ".reed_switch_state", &l.reed_switch_state});
  }
  f.push_back({"is_calibrated", &o.is_calibrated});
  addAll(f, "messages", o.messages);
  return f;
}

std::vector<Field> fieldsOf(CassieUserIn& in) {
  std::vector<Field> f;
  addAll(f, "torque", in.torque);
  addAll(f, "telemetry", in.telemetry);
  return f;
}

std::size_t wireBytes(const std::vector<Field>& fields) {
  std::size_t n = 0;
  for (const Field& f : fields) {
    n += std::visit(
        [](auto* p) -> std::size_t {
          using T = std::remove_pointer_t<decltype(p)>;
          if constexpr (std::is_same_v<T, double>) return 4;  // float32 on the wire
          return sizeof(T);
        },
        f.ptr);
  }
  return n;
}

void randomise(std::vector<Field>& fields, std::mt19937_64& rng) {
  std::uniform_real_distribution<float> real(-1000.0f, 1000.0f);
  for (Field& f : fields) {
    std::visit(
        [&](auto* p) {
          using T = std::remove_pointer_t<decltype(p)>;
          if constexpr (std::is_same_v<T, double>) {
            *p = static_cast<double>(real(rng));  // float-representable: survives float32
          } else if constexpr (std::is_same_v<T, bool>) {
            *p = (rng() & 1) != 0;
          } else {
            *p = static_cast<T>(rng());
          }
        },
        f.ptr);
  }
}

void expectFieldsEqual(std::vector<Field>& a, std::vector<Field>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    std::visit(
        [&](auto* pa) {
          using P = decltype(pa);
          EXPECT_EQ(*pa, *std::get<P>(b[i].ptr)) << a[i].name;
        },
        a[i].ptr);
  }
}

float floatAt(const std::uint8_t* bytes) {  // little-endian float32
  const std::uint32_t bits = static_cast<std::uint32_t>(bytes[0]) | (static_cast<std::uint32_t>(bytes[1]) << 8) |
                             (static_cast<std::uint32_t>(bytes[2]) << 16) |
                             (static_cast<std::uint32_t>(bytes[3]) << 24);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

}  // namespace

TEST(CassiePacketsTest, EveryFieldOfCassieOutRoundTripsAndTheFieldsCoverThe697Bytes) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    CassieOut a, b;
    std::vector<Field> fa = fieldsOf(a), fb = fieldsOf(b);
    ASSERT_EQ(wireBytes(fa), kCassieOutBytes);
    randomise(fa, rng);
    CassieOutDatagram dg{};
    writeDatagram(PacketHeader{17, 42}, a, dg);
    PacketHeader h;
    ASSERT_TRUE(readDatagram(dg.data(), dg.size(), h, b));
    EXPECT_EQ(h.sequence, 17);
    EXPECT_EQ(h.last_received, 42);
    expectFieldsEqual(fa, fb);
  }
}

TEST(CassiePacketsTest, EveryFieldOfCassieUserInRoundTrips) {
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 20; ++trial) {
    CassieUserIn a, b;
    std::vector<Field> fa = fieldsOf(a), fb = fieldsOf(b);
    ASSERT_EQ(wireBytes(fa), kCassieUserInBytes);
    randomise(fa, rng);
    CassieUserInDatagram dg{};
    writeDatagram(PacketHeader{255, 3}, a, dg);
    PacketHeader h;
    ASSERT_TRUE(readDatagram(dg.data(), dg.size(), h, b));
    EXPECT_EQ(h.sequence, 255);
    EXPECT_EQ(h.last_received, 3);
    expectFieldsEqual(fa, fb);
  }
}

TEST(CassiePacketsTest, FieldsLieAtThePublishedByteOffsets) {
  CassieOut o;
  o.pelvis.vector_nav.orientation[0] = 0.70710677f;
  o.pelvis.vector_nav.angular_velocity[0] = -1.25f;
  o.pelvis.vector_nav.linear_acceleration[2] = 9.80665f;
  o.pelvis.battery.state_of_charge = 0.5f;
  o.pelvis.radio.channel[8] = 1.0f;
  o.legs[0].drives[kHipRollDrive].position = 0.123f;
  o.legs[0].drives[kHipRollDrive].status_word = 0x0637;
  o.legs[1].foot_joint.velocity = -3.5f;
  o.legs[1].tarsus_joint.position = 1.4267f;
  o.is_calibrated = true;
  o.messages[0] = -2;
  CassieOutDatagram dg{};
  writeDatagram(PacketHeader{9, 8}, o, dg);
  ASSERT_EQ(dg.size(), 699u);
  EXPECT_EQ(dg[0], 9);
  EXPECT_EQ(dg[1], 8);
  const std::uint8_t* p = dg.data() + kHeaderBytes;
  EXPECT_EQ(floatAt(p + 306), 0.70710677f);   // vectorNav.orientation[0] (w)
  EXPECT_EQ(floatAt(p + 282), -1.25f);        // vectorNav.angularVelocity[0]
  EXPECT_EQ(floatAt(p + 294 + 8), 9.80665f);  // vectorNav.linearAcceleration[2]
  EXPECT_EQ(floatAt(p + 121), 0.5f);          // battery.stateOfCharge, after dataGood
  EXPECT_EQ(floatAt(p + 195 + 8 * 4), 1.0f);  // radio.channel[8]
  EXPECT_EQ(p[332], 0x37);                    // leftLeg.hipRollDrive.statusWord, little-endian
  EXPECT_EQ(p[333], 0x06);
  EXPECT_EQ(floatAt(p + 334), 0.123f);             // leftLeg.hipRollDrive.position
  EXPECT_EQ(floatAt(p + 510 + 150 + 8), 1.4267f);  // rightLeg.tarsusJoint.position
  EXPECT_EQ(floatAt(p + 510 + 150 + 20), -3.5f);   // rightLeg.footJoint.velocity (at 680)
  EXPECT_EQ(p[688], 1);                            // isCalibrated
  EXPECT_EQ(p[689], 0xFE);                         // messages[0] = -2 as int16
  EXPECT_EQ(p[690], 0xFF);

  CassieUserIn in;
  in.torque[0] = 1.5f;
  in.torque[9] = -45.0f;
  in.telemetry[0] = 0x1234;
  CassieUserInDatagram du{};
  writeDatagram(PacketHeader{1, 2}, in, du);
  ASSERT_EQ(du.size(), 60u);
  EXPECT_EQ(floatAt(du.data() + 2), 1.5f);         // torque[0]: left hip roll
  EXPECT_EQ(floatAt(du.data() + 2 + 36), -45.0f);  // torque[9]: right foot
  EXPECT_EQ(du[2 + 40], 0x34);                     // telemetry[0]
  EXPECT_EQ(du[2 + 41], 0x12);
}

TEST(CassiePacketsTest, WrongLengthDatagramsAreDropped) {
  CassieUserInDatagram dg{};
  writeDatagram(PacketHeader{1, 0}, CassieUserIn{}, dg);
  PacketHeader h;
  CassieUserIn in;
  in.torque[0] = 7.0;
  EXPECT_FALSE(readDatagram(dg.data(), dg.size() - 1, h, in));
  EXPECT_FALSE(readDatagram(dg.data(), dg.size() + 1, h, in));
  EXPECT_EQ(in.torque[0], 7.0);  // untouched
  CassieOut out;
  EXPECT_FALSE(readDatagram(dg.data(), dg.size(), h, out));  // a user packet is not a state packet

  PacketFilter filter(kCassieUserInBytes);
  std::array<std::uint8_t, 100> junk{};
  EXPECT_EQ(filter.offer(junk.data(), 59), PacketFilter::Verdict::kWrongLength);
  EXPECT_EQ(filter.offer(junk.data(), 61), PacketFilter::Verdict::kWrongLength);
  EXPECT_EQ(filter.offer(junk.data(), 0), PacketFilter::Verdict::kWrongLength);
  EXPECT_EQ(filter.offer(dg.data(), dg.size()), PacketFilter::Verdict::kAccepted);
  EXPECT_EQ(filter.counters().wrong_length, 3u);
  EXPECT_EQ(filter.counters().accepted, 1u);
}

TEST(CassiePacketsTest, SequenceNumbersCompareModulo256) {
  EXPECT_TRUE(sequenceNewer(1, 0));
  EXPECT_TRUE(sequenceNewer(0, 255));  // wrap-around
  EXPECT_TRUE(sequenceNewer(5, 250));
  EXPECT_FALSE(sequenceNewer(255, 0));
  EXPECT_FALSE(sequenceNewer(7, 7));
  EXPECT_TRUE(sequenceNewer(127, 0));
  EXPECT_FALSE(sequenceNewer(128, 0));  // half way: not newer
}

TEST(CassiePacketsTest, StaleAndOutOfOrderSequencesAreDroppedAndTheNewestWins) {
  PacketFilter filter(kCassieUserInBytes);
  CassieUserInDatagram dg{};
  auto offer = [&](std::uint8_t seq) {
    writeDatagram(PacketHeader{seq, 0}, CassieUserIn{}, dg);
    return filter.offer(dg.data(), dg.size());
  };
  using V = PacketFilter::Verdict;
  EXPECT_EQ(offer(10), V::kAccepted);
  EXPECT_EQ(offer(11), V::kAccepted);
  EXPECT_EQ(offer(9), V::kStale);   // out of order
  EXPECT_EQ(offer(11), V::kStale);  // repeated
  EXPECT_EQ(offer(13), V::kAccepted);
  EXPECT_EQ(filter.counters().skipped, 1u);  // 12 never came
  EXPECT_EQ(offer(12), V::kStale);           // arrived after 13
  EXPECT_EQ(filter.lastSequence(), 13);
  EXPECT_EQ(filter.counters().stale, 3u);
  // wrap-around 255 -> 0
  filter.reset();
  EXPECT_EQ(offer(254), V::kAccepted);
  EXPECT_EQ(offer(255), V::kAccepted);
  EXPECT_EQ(offer(0), V::kAccepted);
  EXPECT_EQ(offer(1), V::kAccepted);
  EXPECT_EQ(offer(255), V::kStale);
  EXPECT_EQ(filter.lastSequence(), 1);
}

TEST(CassiePacketsTest, ASenderThatRestartsIsFollowedAfterAFewStalePackets) {
  PacketFilter filter(kCassieUserInBytes, 4);
  CassieUserInDatagram dg{};
  auto offer = [&](std::uint8_t seq) {
    writeDatagram(PacketHeader{seq, 0}, CassieUserIn{}, dg);
    return filter.offer(dg.data(), dg.size());
  };
  using V = PacketFilter::Verdict;
  EXPECT_EQ(offer(100), V::kAccepted);
  // the controller restarts at 0: "older" than 100 for the next 28 numbers
  EXPECT_EQ(offer(0), V::kStale);
  EXPECT_EQ(offer(1), V::kStale);
  EXPECT_EQ(offer(2), V::kStale);
  EXPECT_EQ(offer(3), V::kAccepted);  // the fourth stale in a row: resync
  EXPECT_EQ(offer(4), V::kAccepted);
  EXPECT_EQ(filter.counters().resyncs, 1u);
}

// ------------------------------------------------------------------ mapping

namespace {

sim::CassieSim makeSim() {
  sim::SimConfig c = sim::loadSimConfig(sim::resolvePackagePath("config/sim.yaml"));
  return sim::CassieSim(c);
}

// a state with non-zero velocities and torques: on the gantry under the standing target
const sim::SensorSnapshot& movingState(sim::CassieSim& s) {
  s.reset();
  sim::MotorCommand c = s.standingTarget();
  for (std::size_t k = 0; k < model::kNumMotors; ++k) c.q[k] += 0.1 * ((k % 3) - 1.0);
  s.setTarget(c);
  for (int i = 0; i < 3; ++i) s.stepControl();
  return s.sensors();
}

void expectNear(double a, double b, const std::string& what) {
  EXPECT_NEAR(a, b, 1e-6 * std::max(1.0, std::abs(b))) << what;
}

}  // namespace

TEST(CassieOutMappingTest, SimStateThroughThePacketGivesBackJointsTorquesAndImu) {
  sim::CassieSim s = makeSim();
  const sim::SensorSnapshot& snap = movingState(s);
  double largest_qd = 0.0, largest_tau = 0.0;
  for (double v : snap.qd) largest_qd = std::max(largest_qd, std::abs(v));
  for (double v : snap.motor_torque) largest_tau = std::max(largest_tau, std::abs(v));
  ASSERT_GT(largest_qd, 0.01);  // the test means something only if the state moves
  ASSERT_GT(largest_tau, 1.0);

  CassieOut out;
  fillCassieOut(snap, SimulatedRobotStatus{}, Calibration{}, out);
  CassieOutDatagram dg{};
  writeDatagram(PacketHeader{}, out, dg);
  CassieOut back;
  PacketHeader h;
  ASSERT_TRUE(readDatagram(dg.data(), dg.size(), h, back));
  RobotMeasurement m;
  ASSERT_TRUE(toRobotMeasurement(back, Calibration{}, m));
  for (std::size_t j = 0; j < model::kNumJoints; ++j) {
    expectNear(m.q[j], snap.q[j], "q " + std::string(model::kJointNames[j]));
    expectNear(m.qd[j], snap.qd[j], "qd " + std::string(model::kJointNames[j]));
  }
  for (std::size_t k = 0; k < model::kNumMotors; ++k) expectNear(m.motor_torque[k], snap.motor_torque[k], "torque");
  for (int i = 0; i < 4; ++i) expectNear(m.imu_orientation[i], snap.imu_orientation[i], "orientation");
  for (int i = 0; i < 3; ++i) {
    expectNear(m.imu_gyro[i], snap.imu_gyro[i], "gyro");
    expectNear(m.imu_accelerometer[i], snap.imu_accelerometer[i], "accelerometer");
  }
  expectNear(m.foot_joint_encoder[1], snap.q[13], "right foot joint encoder");
  EXPECT_TRUE(m.motors_enabled);
  EXPECT_TRUE(m.calibrated);
  EXPECT_TRUE(m.imu_data_good);
  EXPECT_NEAR(m.battery_charge, 1.0, 1e-6);
  // the drives report the project's gears and limits
  EXPECT_EQ(back.legs[0].drives[kKneeDrive].gear_ratio, 16.0);
  EXPECT_NEAR(back.legs[1].drives[kFootDrive].torque_limit, 45.0, 1e-4);

  SimulatedRobotStatus sto;
  sto.motors_enabled = false;
  sto.calibrated = false;
  fillCassieOut(snap, sto, Calibration{}, out);
  ASSERT_TRUE(toRobotMeasurement(out, Calibration{}, m));
  EXPECT_FALSE(m.motors_enabled);
  EXPECT_FALSE(m.calibrated);
  EXPECT_EQ(out.pelvis.radio.channel[kRadioSaChannel], -1.0);
}

TEST(CassieOutMappingTest, CalibrationOffsetAndSignAreAppliedAndInverted) {
  sim::CassieSim s = makeSim();
  const sim::SensorSnapshot& snap = movingState(s);
  Calibration cal;
  cal.joints[3] = {0.3, -1.0};   // left knee: reversed and offset
  cal.joints[5] = {-0.7, 1.0};   // left tarsus: offset
  cal.joints[13] = {1.1, -1.0};  // right foot (drive and foot joint encoder)
  CassieOut out;
  fillCassieOut(snap, SimulatedRobotStatus{}, cal, out);
  // the robot's encoders read other numbers ...
  EXPECT_NEAR(out.legs[0].drives[kKneeDrive].position, 0.3 - snap.q[3], 1e-12);
  EXPECT_NEAR(out.legs[0].drives[kKneeDrive].torque, -snap.motor_torque[3], 1e-12);
  EXPECT_NEAR(out.legs[0].tarsus_joint.position, snap.q[5] - 0.7, 1e-12);
  EXPECT_NEAR(out.legs[1].drives[kFootDrive].velocity, -snap.qd[13], 1e-12);
  // ... which the identity would take at face value
  RobotMeasurement raw;
  ASSERT_TRUE(toRobotMeasurement(out, Calibration{}, raw));
  EXPECT_GT(std::abs(raw.q[3] - snap.q[3]), 0.1);
  // and the same table undoes
  RobotMeasurement m;
  ASSERT_TRUE(toRobotMeasurement(out, cal, m));
  for (std::size_t j = 0; j < model::kNumJoints; ++j) {
    EXPECT_NEAR(m.q[j], snap.q[j], 1e-12) << model::kJointNames[j];
    EXPECT_NEAR(m.qd[j], snap.qd[j], 1e-12) << model::kJointNames[j];
  }
  for (std::size_t k = 0; k < model::kNumMotors; ++k) EXPECT_NEAR(m.motor_torque[k], snap.motor_torque[k], 1e-12);
  EXPECT_NEAR(m.foot_joint_encoder[1], snap.q[13], 1e-12);
  // commands: project torque -> drive convention -> project torque
  MotorArray tau{};
  for (std::size_t k = 0; k < tau.size(); ++k) tau[k] = 1.0 + k;
  CassieUserIn in;
  torquesToUserIn(tau, cal, in);
  EXPECT_EQ(in.torque[3], -4.0);   // left knee reversed
  EXPECT_EQ(in.torque[9], -10.0);  // right foot reversed
  EXPECT_EQ(in.torque[0], 1.0);
  const MotorArray back = torquesFromUserIn(in, cal);
  for (std::size_t k = 0; k < tau.size(); ++k) EXPECT_EQ(back[k], tau[k]);
}

TEST(CassieOutMappingTest, NonFiniteStateIsReported) {
  CassieOut out;
  RobotMeasurement m;
  EXPECT_TRUE(toRobotMeasurement(out, Calibration{}, m));
  out.legs[1].tarsus_joint.velocity = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(toRobotMeasurement(out, Calibration{}, m));
  EXPECT_FALSE(m.finite);
  out = CassieOut{};
  out.pelvis.vector_nav.orientation[2] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(toRobotMeasurement(out, Calibration{}, m));
  out = CassieOut{};
  out.pelvis.radio.channel[kRadioSaChannel] = std::numeric_limits<double>::quiet_NaN();
  toRobotMeasurement(out, Calibration{}, m);
  EXPECT_FALSE(m.motors_enabled);  // a NaN SA switch does not enable the motors
}

TEST(CassieOutMappingTest, CalibrationFileIsReadAndCheckedByName) {
  const Calibration identity = loadCalibration(sim::resolvePackagePath("config/hardware/calibration.yaml"));
  EXPECT_TRUE(identity.isIdentity());
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("cassie_cal_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& text) {
    const std::string path = (dir / "cal.yaml").string();
    std::ofstream(path) << text;
    return path;
  };
  const Calibration c = loadCalibration(write("joints:\n  right_knee: {offset: 0.25, sign: -1}\n"));
  EXPECT_EQ(c.joints[10].offset, 0.25);
  EXPECT_EQ(c.joints[10].sign, -1.0);
  EXPECT_EQ(c.joints[0].sign, 1.0);
  EXPECT_THROW(loadCalibration(write("joints:\n  right_kne: {offset: 0.25}\n")), ConfigError);
  EXPECT_THROW(loadCalibration(write("joints:\n  right_knee: {sign: 2}\n")), ConfigError);
  EXPECT_THROW(loadCalibration(write("joints:\n  right_knee: {offset: 9}\n")), ConfigError);
  EXPECT_THROW(loadCalibration(write("joints:\n  right_knee: {ofset: 0.1}\n")), ConfigError);
  EXPECT_THROW(loadCalibration((dir / "missing.yaml").string()), ConfigError);
  std::filesystem::remove_all(dir);
}
